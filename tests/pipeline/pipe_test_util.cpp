#include "pipe_test_util.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "identity.hpp"
#include "util.hpp"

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


std::string fake_run(slurry::pipe::Db& db, const std::string& campaign, const slurry::pipe::FlatSpec& given,
                     const FakeStats& stats, double core_s_per_d, const std::string& state) {
  using namespace slurry::pipe;
  if (!db.campaign_info(campaign)) db.upsert_campaign(campaign, "/nonexistent/" + campaign + ".yaml", "name: " + campaign + "\n", "/nonexistent");
  const FlatSpec full = resolve(given);
  RunRow r;
  r.campaign = campaign;
  r.solver_version = "test-1.0";
  r.id = run_id(full, r.solver_version);
  r.spec = to_yaml(full);
  r.canonical = canonical_text(full);
  for (auto& [k, v] : given) r.params += fmt::format("{}\"{}\": \"{}\"", r.params.empty() ? "{" : ", ", k, json_escape(v));
  r.params += r.params.empty() ? "{}" : "}";
  r.dir = "/nonexistent/" + campaign + "/" + r.id;
  r.idx = static_cast<long long>(db.runs(campaign).size());
  if (!db.insert_run(r))  // ids are global: the same resolved spec in another campaign is the same run
    throw std::runtime_error("fake_run: run " + r.id + " exists already (choose another seed)");
  db.set_state(r.id, state, "");
  std::vector<StatRow> rows;
  for (auto& [o, me] : stats) {
    StatRow s;
    s.run_id = r.id;
    s.observable = o;
    s.mean = me.first;
    s.err = me.second;
    s.n_eff = 100.0 + static_cast<double>(rows.size());
    s.n_samples = 1000;
    if (state == "not_steady") s.flags = "not_steady,short_window";
    rows.push_back(s);
  }
  db.store_statistics(rows);
  CostRow c;
  c.run_id = r.id;
  c.simulated = 50;
  c.core_seconds = core_s_per_d * c.simulated;
  c.attempts = 1;
  db.store_cost(c);
  return r.id;
}
}  // namespace pipetest
