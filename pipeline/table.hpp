// A table of strings with stable column names, printed as aligned text, CSV, JSON or Markdown.
#pragma once
#include <string>
#include <vector>

namespace slurry::pipe {

// Columns a string takes on a terminal (UTF-8 code points; no wide characters are used).
std::size_t display_width(const std::string& s);

struct Table {
  std::vector<std::string> columns;
  std::vector<std::vector<std::string>> rows;
  void add(std::vector<std::string> row) { rows.push_back(std::move(row)); }
  std::string render(const std::string& format) const;  // table | csv | json | md
  int col(const std::string& name) const;              // -1 if absent
};

}  // namespace slurry::pipe
