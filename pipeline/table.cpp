#include "table.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "util.hpp"

namespace slurry::pipe {

namespace {
bool is_number(const std::string& s) {
  if (s.empty()) return false;
  try {
    std::size_t pos = 0;
    double v = std::stod(s, &pos);
    return pos == s.size() && std::isfinite(v);
  } catch (...) {
    return false;
  }
}
std::string csv_cell(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}
}  // namespace

std::size_t display_width(const std::string& s) {
  std::size_t n = 0;
  for (unsigned char c : s) n += (c & 0xC0) != 0x80;  // count UTF-8 lead bytes, not continuation bytes
  return n;
}

int Table::col(const std::string& name) const {
  auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::string Table::render(const std::string& format) const {
  std::ostringstream o;
  auto cell = [&](const std::vector<std::string>& r, std::size_t i) -> std::string {
    return i < r.size() ? r[i] : "";
  };
  if (format == "csv") {
    for (std::size_t i = 0; i < columns.size(); ++i) o << (i ? "," : "") << csv_cell(columns[i]);
    o << "\n";
    for (auto& r : rows) {
      for (std::size_t i = 0; i < columns.size(); ++i) o << (i ? "," : "") << csv_cell(cell(r, i));
      o << "\n";
    }
  } else if (format == "json") {
    o << "[\n";
    for (std::size_t j = 0; j < rows.size(); ++j) {
      o << "  {";
      for (std::size_t i = 0; i < columns.size(); ++i) {
        std::string v = cell(rows[j], i);
        o << (i ? ", " : "") << "\"" << json_escape(columns[i]) << "\": ";
        if (v.empty()) o << "null";
        else if (is_number(v)) o << v;
        else o << "\"" << json_escape(v) << "\"";
      }
      o << "}" << (j + 1 < rows.size() ? "," : "") << "\n";
    }
    o << "]\n";
  } else if (format == "md") {
    o << "|";
    for (auto& c : columns) o << " " << c << " |";
    o << "\n|";
    for (std::size_t i = 0; i < columns.size(); ++i) o << "---|";
    o << "\n";
    for (auto& r : rows) {
      o << "|";
      for (std::size_t i = 0; i < columns.size(); ++i) {
        std::string v = cell(r, i);
        std::string esc;
        for (char ch : v) esc += ch == '|' ? std::string("\\|") : std::string(1, ch);
        o << " " << esc << " |";
      }
      o << "\n";
    }
  } else if (format == "table") {
    std::vector<std::size_t> w(columns.size());
    for (std::size_t i = 0; i < columns.size(); ++i) {
      w[i] = display_width(columns[i]);
      for (auto& r : rows) w[i] = std::max(w[i], display_width(cell(r, i)));
    }
    // Padded by display width (a '±' is one column but two bytes); no trailing blanks.
    auto line = [&](auto&& text_of) {
      std::string l;
      for (std::size_t i = 0; i < columns.size(); ++i) {
        std::string c = text_of(i);
        l += (i ? "  " : "") + c + std::string(w[i] - display_width(c), ' ');
      }
      o << l.substr(0, l.find_last_not_of(' ') + 1) << "\n";
    };
    line([&](std::size_t i) { return columns[i]; });
    for (auto& r : rows) line([&](std::size_t i) { return cell(r, i); });
  } else {
    throw UsageError("unknown format '" + format + "' (table, csv, json, md)");
  }
  return o.str();
}

}  // namespace slurry::pipe
