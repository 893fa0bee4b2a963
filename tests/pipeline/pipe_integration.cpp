// End-to-end: the campaign executable driving fake_slurry.py (and the real slurry where built):
// idempotent submit, two concurrent managers, SIGKILL of the manager or of a solver and resume,
// diverged runs, --until-error extension.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include <fmt/format.h>

#include "cost_rates.hpp"
#include "database.hpp"
#include "pipe_test_util.hpp"
#include "series.hpp"
#include "util.hpp"

using namespace slurry::pipe;
using pipetest::sh;
namespace fs = std::filesystem;

namespace {

std::string spec_text(const std::string& name, const std::string& sweep, double duration, double restart_every,
                      const std::string& extra_base = "") {
  return fmt::format(
      "name: {}\nbase:\n  run: {{duration: {}, sample_every: 0.02, restart_every: {}, progress_every: 0.2}}\n{}"
      "sweep:\n{}",
      name, duration, restart_every, extra_base, sweep);
}

struct Campaign {
  pipetest::TempDir dir;
  std::string name, solver, env;
  explicit Campaign(const std::string& n, const std::string& text, std::string solver_ = FAKE_SLURRY,
                    std::string env_ = "FAKE_SLURRY_SLEEP=0.002")
      : dir(n), name(n), solver(std::move(solver_)), env(std::move(env_)) {
    pipetest::write(dir.path + "/spec.yaml", text);
  }
  std::string cmd(const std::string& args) const {
    return fmt::format("cd {} && {} {} {} 2>>{}/campaign.log", dir.path, env, pipetest::campaign_cmd(solver), args, dir.path);
  }
  int run(const std::string& args) const { return sh(cmd(args)); }
  std::string db() const { return dir.path + "/runs/" + name + "/campaign.db"; }
  // Starts `campaign submit` in the background; returns the manager's pid.
  pid_t spawn(const std::string& args) const {
    pid_t pid = fork();
    if (pid == 0) {
      std::string c = fmt::format("cd {} && exec env {} {} {} 2>>{}/campaign.log", dir.path, env, pipetest::campaign_cmd(solver), args, dir.path);
      execl("/bin/sh", "sh", "-c", c.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    return pid;
  }
};

template <class F>
bool wait_for(F cond, double seconds) {
  auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    if (cond()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

int count_lines_starting(const std::string& path, const std::string& prefix) {
  std::ifstream f(path);
  std::string l;
  int n = 0;
  while (std::getline(f, l)) n += l.rfind(prefix, 0) == 0;
  return n;
}

// Every run done; no run started from scratch twice; attempts after the first used `resume`.
void expect_complete_without_restart_from_scratch(const Campaign& c, std::size_t n_runs, bool fake = true) {
  // The fake solver's series are long enough to be steady; a short real run may be flagged not_steady.
  Db db(c.db());
  auto runs = db.runs(c.name);
  ASSERT_EQ(runs.size(), n_runs);
  for (auto& r : runs) {
    if (fake) EXPECT_EQ(r.state, "done") << r.id << ": " << r.reason;
    else EXPECT_TRUE(r.state == "done" || r.state == "not_steady") << r.id << ": " << r.state << " " << r.reason;
    auto at = db.attempts(r.id);
    ASSERT_FALSE(at.empty());
    EXPECT_EQ(at[0].command, "run");
    for (std::size_t i = 1; i < at.size(); ++i) EXPECT_EQ(at[i].command, "resume") << r.id << " attempt " << i + 1;
    if (fake) EXPECT_EQ(count_lines_starting(r.dir + "/invocations.log", "run "), 1) << r.id;
    // The time series continues without gaps or repeats.
    Series s = read_series(r.dir + "/series.csv");
    auto* t = s.col("t");
    ASSERT_TRUE(t && !t->empty());
    for (std::size_t i = 1; i < t->size(); ++i) ASSERT_GT((*t)[i], (*t)[i - 1]) << r.id << " row " << i;
  }
}

}  // namespace

TEST(Pipeline, SubmitRunsEverythingAndIsIdempotent) {
  Campaign c("idem", spec_text("idem", "  numerics.lambda_over_d: [1.5, inf]\n  run.seed: [1, 2]\n", 5, 1));
  ASSERT_EQ(c.run("submit spec.yaml -j 2 --progress-every 0"), 0);
  expect_complete_without_restart_from_scratch(c, 4);
  ASSERT_EQ(c.run("submit spec.yaml -j 2 --progress-every 0"), 0);  // nothing to do
  ASSERT_EQ(c.run("submit spec.yaml --dry-run > dry.txt"), 0);
  std::string dry = read_file(c.dir.path + "/dry.txt");
  EXPECT_EQ(dry.find(" new "), std::string::npos) << dry;
  EXPECT_NE(dry.find(" done "), std::string::npos) << dry;
  Db db(c.db());
  for (auto& r : db.runs("idem")) EXPECT_EQ(db.attempts(r.id).size(), 1u);
  EXPECT_EQ(c.run("status idem > status.txt"), 0);
  ASSERT_EQ(c.run("results idem --format csv > results.csv"), 0);
  std::string head = read_file(c.dir.path + "/results.csv").substr(0, 2000);
  for (auto col : {"run,status,numerics.lambda_over_d,run.seed,us,us_err,us_seen,us_seen_err,upx,upx_err,upyz,upyz_err,ux,ux_err,uyz",
                   "window_start", "n_eff", "core_seconds"})
    EXPECT_NE(head.find(col), std::string::npos) << col << "\n" << head;
  ASSERT_EQ(c.run("results idem --where 'numerics.lambda_over_d=inf and run.seed=2' --format csv > one.csv"), 0);
  EXPECT_EQ(count_lines_starting(c.dir.path + "/one.csv", ""), 2);
  EXPECT_EQ(c.run("results idem --where 'lambda=1'"), kUsage);
  EXPECT_EQ(c.run("compare idem --format csv > compare.csv"), 0);
  EXPECT_NE(read_file(c.dir.path + "/compare.csv").find("uniform_mapping_a3"), std::string::npos);
  EXPECT_EQ(c.run("cost idem > cost.md"), 0);
  EXPECT_NE(read_file(c.dir.path + "/cost.md").find("pareto"), std::string::npos);
}

// submit --where runs only the selected runs; the others stay pending, planned "held", and a
// submit without it runs them. A filter that selects nothing, or names no key, is refused.
TEST(Pipeline, SubmitWhereRunsOnlyTheSelectedRuns) {
  Campaign c("sel", spec_text("sel", "  numerics.lambda_over_d: [1.5, inf]\n  run.seed: [1, 2]\n", 5, 1));
  ASSERT_EQ(c.run("submit spec.yaml --where 'run.seed=2' --progress-every 0"), 0);
  {
    Db db(c.db());
    int done = 0;
    for (auto& r : db.runs("sel")) {
      auto spec = YAML::Load(r.spec);
      const bool selected = spec["run"]["seed"].as<int>() == 2;
      EXPECT_EQ(r.state, selected ? "done" : "pending") << r.id;
      done += r.state == "done";
    }
    EXPECT_EQ(done, 2);
  }
  ASSERT_EQ(c.run("submit spec.yaml --dry-run --where 'numerics.lambda_over_d=inf' > dry.txt"), 0);
  const std::string dry = read_file(c.dir.path + "/dry.txt");
  EXPECT_NE(dry.find(" held "), std::string::npos) << dry;
  EXPECT_EQ(c.run("submit spec.yaml --where 'run.seed=7'"), kUsage);
  EXPECT_EQ(c.run("submit spec.yaml --where 'seed=2'"), kUsage);
  ASSERT_EQ(c.run("submit spec.yaml --progress-every 0"), 0);
  expect_complete_without_restart_from_scratch(c, 4);
}

// Rows of a dry-run table (idx run action <swept keys> predicted_core_s threads note), split at
// blanks, the header first.
std::vector<std::vector<std::string>> dry_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream words(line);
    std::vector<std::string> row;
    for (std::string w; words >> w;) row.push_back(w);
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

// The dry run predicts a run's core-seconds for the threads it will get: the 1-thread model times
// T / S(T) (schemas/cost_rates.hpp) in its stepping term (the set-up term, 400 particles x 50 us
// with the fake solver, is not scaled: the lower bound leaves it room), and the threads column
// says how many: run.threads, or with run.threads: 0 the CPUs over --jobs (at least 1).
TEST(Pipeline, DryRunPredictsCoreSecondsForTheRunsThreads) {
  std::map<int, double> predicted;
  for (int threads : {1, 2}) {
    const std::string name = fmt::format("thr{}", threads);
    Campaign c(name, spec_text(name, fmt::format("  run.threads: [{}]\n", threads), 5, 1));
    ASSERT_EQ(c.run("submit spec.yaml --dry-run > dry.txt"), 0);
    const auto rows = dry_rows(read_file(c.dir.path + "/dry.txt"));
    ASSERT_EQ(rows.size(), 2u);
    ASSERT_EQ(rows[0], (std::vector<std::string>{"idx", "run", "action", "run.threads", "predicted_core_s", "threads", "note"}));
    EXPECT_EQ(rows[1][5], std::to_string(threads));
    predicted[threads] = std::stod(rows[1][4]);
  }
  const double ratio = predicted[2] / predicted[1], factor = slurry::cost_rates::thread_cost_factor(2);
  EXPECT_GT(ratio, 0.95 * factor) << predicted[1] << " " << predicted[2];
  EXPECT_LE(ratio, factor + 1e-9) << predicted[1] << " " << predicted[2];
  // run.threads: 0 (the default) with more jobs than CPUs: 1 thread per run
  Campaign c("thr0", spec_text("thr0", "  run.seed: [1]\n", 5, 1));
  ASSERT_EQ(c.run("submit spec.yaml --dry-run -j 1024 > dry.txt"), 0);
  const auto rows = dry_rows(read_file(c.dir.path + "/dry.txt"));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1][5], "1");
  EXPECT_NEAR(std::stod(rows[1][4]), predicted[1], 0.01 * predicted[1]);
}

// A stirred tank is predicted with its own rates (schemas/cost_rates.hpp: walls, Smagorinsky, impeller and
// wall contacts; the box's rates predicted the paper's tank 44% low on 1 thread): the same cells, particles
// and steps (the fake solver's info) cost the tank's cell, particle and set-up rates, not the box's. The
// dry run prints 3 significant digits: 0.5%.
TEST(Pipeline, DryRunPredictsATankWithTheTanksRates) {
  std::map<std::string, double> predicted;
  const std::map<std::string, std::string> bases = {
      {"periodic_settling", "  scene: periodic_settling\n"},
      {"stirred_tank", "  scene: stirred_tank\n  tank.solids_fraction: 0.1\n"},
      {"liquid_tank", "  scene: stirred_tank\n"}};  // the liquid alone: no particles (fake_slurry.py)
  for (const auto& [name, base] : bases) {
    Campaign c("cost_" + name, spec_text("cost_" + name, "  run.seed: [1]\n", 5, 1, base + "  run.threads: 1\n"));
    ASSERT_EQ(c.run("submit spec.yaml --dry-run > dry.txt"), 0) << read_file(c.dir.path + "/campaign.log");
    const auto rows = dry_rows(read_file(c.dir.path + "/dry.txt"));
    ASSERT_EQ(rows.size(), 2u);
    predicted[name] = std::stod(rows[1][4]);
  }
  namespace r = slurry::cost_rates;
  const double steps = 5 / 0.02 * 10, cells = 24 * 12 * 12, parts = 400;  // fake_slurry.py's info at the defaults
  const double box = steps * (cells * r::kPerCell + parts * r::kPerParticle) + parts * 50e-6;
  const double tank = steps * (cells * r::kTankPerCell + parts * (r::kPerParticle + r::kTankExtraPerParticle)) +
                      parts * r::kTankStartPerParticle;
  const double liquid_tank = steps * cells * r::kTankLiquidPerCell;
  EXPECT_NEAR(predicted["periodic_settling"] / box, 1.0, 0.005);
  EXPECT_NEAR(predicted["stirred_tank"] / tank, 1.0, 0.005);
  EXPECT_NEAR(predicted["liquid_tank"] / liquid_tank, 1.0, 0.005);
}

// Calibration on finished runs compares them with the threads they ran on, not with those this
// call's --jobs would give: runs finished at 1 thread (-j 1024), then a new run planned at
// -j 1 (all the CPUs) is predicted at T / S(T) times its prediction at -j 1024. If the finished
// runs were re-predicted at T threads, the calibration would cancel the factor (ratio 1).
TEST(Pipeline, CalibrationUsesTheThreadsFinishedRunsRanOn) {
  const unsigned cpus = std::thread::hardware_concurrency();
  if (cpus < 2) GTEST_SKIP() << "needs 2 CPUs or more (has " << cpus << ")";
  Campaign c("calib", spec_text("calib", "  run.seed: [1, 2]\n", 5, 1));
  ASSERT_EQ(c.run("submit spec.yaml -j 1024 --progress-every 0"), 0);
  pipetest::write(c.dir.path + "/spec.yaml", spec_text("calib", "  run.seed: [1, 2, 3]\n", 5, 1));
  std::map<std::string, std::vector<std::string>> row_at;  // the new run's row, per --jobs
  for (std::string jobs : {"1024", "1"}) {
    ASSERT_EQ(c.run("submit spec.yaml --dry-run -j " + jobs + " > dry.txt"), 0);
    for (const auto& r : dry_rows(read_file(c.dir.path + "/dry.txt"))) {
      if (r.size() > 5 && r[2] == "done") EXPECT_EQ(r[5], "1") << "a finished run shows the threads it ran on";
      if (r.size() > 5 && r[2] == "new") row_at[jobs] = r;
    }
    ASSERT_EQ(row_at.count(jobs), 1u) << read_file(c.dir.path + "/dry.txt");
  }
  EXPECT_EQ(row_at["1024"][5], "1");
  EXPECT_EQ(row_at["1"][5], std::to_string(cpus));
  const double ratio = std::stod(row_at["1"][4]) / std::stod(row_at["1024"][4]);
  const double factor = slurry::cost_rates::thread_cost_factor(cpus);
  EXPECT_GT(ratio, 0.9 * factor) << "(1 would mean the calibration cancelled the thread factor)";
  EXPECT_LE(ratio, factor * 1.01);
}

TEST(Pipeline, ChangedSpecIsANewRunNotAnOverwrite) {
  Campaign c("change", spec_text("change", "  run.seed: [1]\n", 3, 1));
  ASSERT_EQ(c.run("submit spec.yaml --progress-every 0"), 0);
  pipetest::write(c.dir.path + "/spec.yaml", spec_text("change", "  run.seed: [1]\n", 4, 1));
  ASSERT_EQ(c.run("submit spec.yaml --progress-every 0"), 0);
  Db db(c.db());
  EXPECT_EQ(db.runs("change").size(), 2u);  // both kept, each with its own directory
}

TEST(Pipeline, InvalidSpecIsRefusedWithExitCode2) {
  Campaign c("bad", "name: bad\nsweep:\n  numerics.d_over_dxx: [1]\n");
  EXPECT_EQ(c.run("submit spec.yaml"), kBadSpec);
  EXPECT_NE(read_file(c.dir.path + "/campaign.log").find("spec.yaml:3:"), std::string::npos);
  EXPECT_EQ(c.run("status nosuchcampaign"), kUsage);
}

TEST(Pipeline, TwoConcurrentManagersRunEachRunExactlyOnce) {
  Campaign c("twins", spec_text("twins", "  run.seed: [1, 2, 3, 4, 5, 6]\n", 3, 1), FAKE_SLURRY, "FAKE_SLURRY_SLEEP=0.003");
  std::string a = c.cmd("submit spec.yaml -j 2 --progress-every 0"), b = a;
  int rc = sh(fmt::format("cd {} && ( ( {} ; echo $? > rc1 ) & ( {} ; echo $? > rc2 ) & wait )", c.dir.path, a, b));
  ASSERT_EQ(rc, 0);
  EXPECT_EQ(trim(read_file(c.dir.path + "/rc1")), "0");
  EXPECT_EQ(trim(read_file(c.dir.path + "/rc2")), "0");
  expect_complete_without_restart_from_scratch(c, 6);
  Db db(c.db());
  std::set<long long> managers;
  for (auto& r : db.runs("twins")) {
    auto at = db.attempts(r.id);
    EXPECT_EQ(at.size(), 1u) << r.id;
    for (auto& x : at) managers.insert(x.manager_pid);
    EXPECT_EQ(count_lines_starting(r.dir + "/invocations.log", ""), 1) << r.id;
  }
  EXPECT_GE(managers.size(), 1u);
}

TEST(Pipeline, SigkillOfTheManagerLosesNothingAndRunsResume) {
  // 4 runs of ~2 s each, 2 at a time; kill the manager while the first two are mid-run.
  Campaign c("kill", spec_text("kill", "  run.seed: [1, 2, 3, 4]\n", 10, 1), FAKE_SLURRY, "FAKE_SLURRY_SLEEP=0.004");
  pid_t m = c.spawn("submit spec.yaml -j 2 --progress-every 0");
  std::vector<std::string> in_flight;
  bool mid = wait_for(
      [&] {
        if (!fs::exists(c.db())) return false;
        try {
          Db db(c.db());
          in_flight.clear();
          for (auto& r : db.runs("kill")) {
            if (r.state != "running") continue;
            auto p = read_progress(r.dir + "/progress.json");
            if (!p || p->step < 1000 || restart_files(r.dir).empty()) return false;
            in_flight.push_back(r.id);
          }
          return in_flight.size() == 2;
        } catch (...) {
          return false;
        }
      },
      30);
  ASSERT_TRUE(mid);
  ::kill(m, SIGKILL);
  waitpid(m, nullptr, 0);
  {
    Db db(c.db());
    for (auto& id : in_flight) EXPECT_EQ(db.run(id)->state, "running");  // stale lease left behind
  }
  EXPECT_EQ(c.run("status kill > status.txt"), kRunsFailed);  // any command finds the orphans
  std::map<std::string, double> orphan_wall;  // what the orphaned solvers had run, stopped by the recovery
  {
    Db db(c.db());
    for (auto& id : in_flight) {
      EXPECT_EQ(db.run(id)->state, "interrupted");
      auto p = read_progress(db.run(id)->dir + "/progress.json");
      ASSERT_TRUE(p) << id;
      orphan_wall[id] = p->wall_s;
    }
  }
  ASSERT_EQ(c.run("submit spec.yaml -j 2 --progress-every 0"), 0);
  expect_complete_without_restart_from_scratch(c, 4);
  Db db(c.db());
  for (auto& id : in_flight) {
    auto at = db.attempts(id);
    ASSERT_EQ(at.size(), 2u) << id;
    EXPECT_EQ(at[0].outcome, "interrupted");
    EXPECT_EQ(at[1].command, "resume");
    EXPECT_EQ(count_lines_starting(db.run(id)->dir + "/invocations.log", "resume "), 1);
    // The orphaned attempt's process was never reaped, so its cost is only in the solver's cumulative
    // figures: the run's cost is those (the orphan's time included, the steps counted once), not the
    // second attempt's alone.
    auto p = read_progress(db.run(id)->dir + "/progress.json");
    auto cost = db.cost(id);
    ASSERT_TRUE(p && cost) << id;
    EXPECT_GT(orphan_wall[id], 0.0) << id;
    EXPECT_GT(p->wall_s, orphan_wall[id]) << id;
    EXPECT_DOUBLE_EQ(cost->wall_s, p->wall_s) << id;
    EXPECT_DOUBLE_EQ(cost->core_seconds, p->core_seconds) << id;
    EXPECT_DOUBLE_EQ(cost->cell_updates, p->cell_updates) << id;
  }
}

TEST(Pipeline, SigkillOfASolverIsResumedFromItsNewestRestart) {
  Campaign c("ksolver", spec_text("ksolver", "  run.seed: [1]\n", 6, 1), FAKE_SLURRY, "FAKE_SLURRY_SLEEP=0.005");
  pid_t m = c.spawn("submit spec.yaml --progress-every 0");
  long long solver = 0;
  ASSERT_TRUE(wait_for(
      [&] {
        try {
          Db db(c.db());
          auto runs = db.runs("ksolver");
          if (runs.empty() || runs[0].state != "running" || restart_files(runs[0].dir).size() < 2) return false;
          solver = runs[0].solver_pid;
          return solver > 0;
        } catch (...) {
          return false;
        }
      },
      30));
  ::kill(static_cast<pid_t>(solver), SIGKILL);
  int st = 0;
  waitpid(m, &st, 0);
  EXPECT_EQ(WEXITSTATUS(st), kRunsFailed);  // the run is interrupted, not done
  {
    Db db(c.db());
    auto r = db.runs("ksolver")[0];
    EXPECT_EQ(r.state, "interrupted");
    EXPECT_NE(r.reason.find("signal 9"), std::string::npos) << r.reason;
  }
  EXPECT_EQ(c.run("status ksolver > /dev/null"), kRunsFailed);
  ASSERT_EQ(c.run("resume ksolver --progress-every 0"), 0);
  expect_complete_without_restart_from_scratch(c, 1);
  EXPECT_EQ(c.run("status ksolver > /dev/null"), 0);
}

TEST(Pipeline, CancelStopsRunsAndALaterSubmitTakesThemUp) {
  Campaign c("cancel", spec_text("cancel", "  run.seed: [1, 2]\n", 6, 1), FAKE_SLURRY, "FAKE_SLURRY_SLEEP=0.005");
  pid_t m = c.spawn("submit spec.yaml -j 1 --progress-every 0");
  ASSERT_TRUE(wait_for(
      [&] {
        try {
          Db db(c.db());
          for (auto& r : db.runs("cancel"))
            if (r.state == "running" && restart_files(r.dir).size() >= 1) return true;
        } catch (...) {
        }
        return false;
      },
      30));
  EXPECT_EQ(c.run("cancel cancel"), 0);
  int st = 0;
  waitpid(m, &st, 0);
  EXPECT_EQ(WEXITSTATUS(st), kRunsFailed);
  {
    Db db(c.db());
    for (auto& r : db.runs("cancel")) EXPECT_EQ(r.state, "cancelled") << r.id;
  }
  ASSERT_EQ(c.run("submit spec.yaml --progress-every 0"), 0);
  expect_complete_without_restart_from_scratch(c, 2);
}

TEST(Pipeline, DivergedRunShowsItsCauseAndIsNotRetriedBlindly) {
  Campaign c("div", spec_text("div", "  suspension.re_inf: [1.85, 45]\n", 3, 1));
  EXPECT_EQ(c.run("submit spec.yaml --progress-every 0"), kRunsFailed);
  Db db(c.db());
  std::string div_id;
  for (auto& r : db.runs("div"))
    if (r.state == "diverged") div_id = r.id;
  ASSERT_FALSE(div_id.empty());
  EXPECT_NE(db.run(div_id)->reason.find("speed_guard"), std::string::npos) << db.run(div_id)->reason;
  EXPECT_EQ(c.run("status div > status.txt"), kRunsFailed);
  EXPECT_NE(read_file(c.dir.path + "/status.txt").find("speed_guard"), std::string::npos);
  ASSERT_EQ(c.run("show " + div_id.substr(0, 8) + " > show.txt"), 0);
  EXPECT_NE(read_file(c.dir.path + "/show.txt").find("diverged"), std::string::npos);
  EXPECT_EQ(c.run("logs " + div_id + " > logs.txt"), 0);
  EXPECT_NE(read_file(c.dir.path + "/logs.txt").find("speed_guard"), std::string::npos);
  EXPECT_EQ(c.run("submit spec.yaml --progress-every 0"), kRunsFailed);
  EXPECT_EQ(c.run("retry div --failed --progress-every 0"), kRunsFailed);
  EXPECT_EQ(db.attempts(div_id).size(), 1u);  // never retried blindly
  EXPECT_EQ(c.run("retry div --diverged --progress-every 0"), kRunsFailed);
  EXPECT_EQ(db.attempts(div_id).size(), 2u);
}

TEST(Pipeline, UntilErrorExtendsByResumingWithALongerDuration) {
  Campaign c("extend", spec_text("extend", "  run.seed: [1]\n", 4, 1));
  ASSERT_EQ(c.run("submit spec.yaml --progress-every 0"), 0);
  ASSERT_EQ(c.run("submit spec.yaml --until-error 0.2% --progress-every 0"), 0);
  Db db(c.db());
  auto r = db.runs("extend")[0];
  EXPECT_EQ(r.state, "done");
  ASSERT_TRUE(r.duration_override.has_value());
  EXPECT_GT(*r.duration_override, 4.0);
  auto at = db.attempts(r.id);
  ASSERT_GE(at.size(), 2u);
  EXPECT_EQ(at[1].command, "resume");
  EXPECT_NE(at[1].argv.find("--set run.duration="), std::string::npos) << at[1].argv;
  EXPECT_GT(db.cost(r.id)->simulated, 4.0);
  expect_complete_without_restart_from_scratch(c, 1);
}

TEST(Pipeline, RealSlurryKillAndResume) {
#ifndef REAL_SLURRY
  GTEST_SKIP() << "slurry target not configured";
#else
  if (!fs::exists(REAL_SLURRY)) GTEST_SKIP() << REAL_SLURRY << " not built";
  Campaign c("real", spec_text("real", "  numerics.lambda_over_d: [1.5]\n", 4, 0.5, "  suspension: {d_over_nx: 0.125}\n"),
            REAL_SLURRY, "OMP_NUM_THREADS=1");
  pid_t m = c.spawn("submit spec.yaml --progress-every 0");
  std::string dir;
  ASSERT_TRUE(wait_for(
      [&] {
        try {
          Db db(c.db());
          auto runs = db.runs("real");
          if (!runs.empty() && runs[0].state == "failed") return true;  // reported below
          if (runs.empty() || runs[0].state != "running" || restart_files(runs[0].dir).empty()) return false;
          dir = runs[0].dir;
          return true;
        } catch (...) {
          return false;
        }
      },
      120));
  {
    Db db(c.db());
    auto r = db.runs("real")[0];
    ASSERT_NE(r.state, "failed") << r.reason;
  }
  ::kill(m, SIGKILL);
  waitpid(m, nullptr, 0);
  ASSERT_EQ(c.run("submit spec.yaml --progress-every 0"), 0) << read_file(c.dir.path + "/campaign.log");
  expect_complete_without_restart_from_scratch(c, 1, false);
  Db db(c.db());
  auto at = db.attempts(db.runs("real")[0].id);
  ASSERT_EQ(at.size(), 2u);
  EXPECT_EQ(at[1].command, "resume");
#endif
}
