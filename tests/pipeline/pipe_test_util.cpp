#include "pipe_test_util.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace pipetest {

TempDir::TempDir(const std::string& tag) {
  auto base = std::filesystem::temp_directory_path() / ("pipetest_" + tag + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  path = base.string();
}
TempDir::~TempDir() {
  if (!std::getenv("PIPETEST_KEEP")) std::filesystem::remove_all(path);
}

int sh(const std::string& cmd) {
  int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::string campaign_cmd(const std::string& solver) {
  return std::string(CAMPAIGN_EXE) + " --solver " + solver;
}

}  // namespace pipetest
