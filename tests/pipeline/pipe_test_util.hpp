// Helpers for the pipeline tests: temporary directories, running shell commands.
#pragma once
#include <string>

namespace pipetest {
// A fresh directory under the build's temp area, removed at exit of the object.
struct TempDir {
  std::string path;
  explicit TempDir(const std::string& tag);
  ~TempDir();
};
// Runs a shell command; returns its exit status (or -1).
int sh(const std::string& cmd);
void write(const std::string& path, const std::string& text);
std::string campaign_cmd(const std::string& solver);  // "CAMPAIGN_EXE --solver SOLVER"
}  // namespace pipetest
