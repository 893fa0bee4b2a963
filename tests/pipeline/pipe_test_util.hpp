// Helpers for the pipeline tests: temporary directories, running shell commands.
#pragma once
#include <map>
#include <string>
#include <utility>

#include "database.hpp"
#include "run_schema.hpp"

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

// A run recorded as a manager would leave it, without running anything: campaign `campaign`
// (created with a one-line spec if new), the resolved spec of `given` (its keys are the run's
// params), state `state`, one statistics row per observable (mean, err; n_eff 100 + the row's
// index) and a cost of `core_s_per_d` core-seconds per d/u_inf over 50 d/u_inf. Returns the id.
using FakeStats = std::map<std::string, std::pair<double, double>>;  // observable -> mean, err
std::string fake_run(slurry::pipe::Db& db, const std::string& campaign, const slurry::pipe::FlatSpec& given,
                     const FakeStats& stats, double core_s_per_d = 1.0, const std::string& state = "done");
}  // namespace pipetest
