#include "manager.hpp"

#include "cost_rates.hpp"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "identity.hpp"
#include "queries.hpp"
#include "util.hpp"

namespace fs = std::filesystem;

namespace slurry::pipe {

namespace {

std::atomic<int> g_stop{0};
void on_signal(int) { g_stop = 1; }

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// Runs a command and captures its stdout (stderr discarded), or with `stderr_instead` its stderr
// (stdout discarded). Returns the exit code.
int capture(const std::vector<std::string>& argv, std::string& out, bool stderr_instead = false) {
  std::string cmd;
  for (auto& a : argv) cmd += shell_quote(a) + " ";
  cmd += stderr_instead ? "2>&1 >/dev/null" : "2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  int st = ::pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

std::string params_json(const std::map<std::string, std::string>& p) {
  std::string o = "{";
  for (auto& [k, v] : p) o += fmt::format("{}\"{}\": \"{}\"", o.size() > 1 ? ", " : "", json_escape(k), json_escape(v));
  return o + "}";
}

std::string argv_text(const std::vector<std::string>& a) {
  std::string o;
  for (auto& x : a) o += (o.empty() ? "" : " ") + x;
  return o;
}

std::string last_line(const std::string& text) {
  auto lines = split(trim(text), '\n');
  return lines.empty() ? "" : trim(lines.back());
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
  ::sigaction(SIGHUP, &sa, nullptr);
}
bool stop_requested() { return g_stop != 0; }

std::string find_solver(const std::string& option, const std::string& argv0) {
  auto ok = [](const fs::path& p) { return !p.empty() && fs::exists(p) && ::access(p.c_str(), X_OK) == 0; };
  if (!option.empty()) {
    if (!ok(option)) throw UsageError("--solver " + option + ": not an executable file");
    return fs::absolute(option).string();
  }
  if (const char* e = std::getenv("SLURRY_BIN"); e && *e) {
    if (!ok(e)) throw UsageError(std::string("$SLURRY_BIN=") + e + ": not an executable file");
    return fs::absolute(e).string();
  }
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec) self = fs::absolute(argv0);
  for (fs::path c : {self.parent_path() / ".." / "solver" / "slurry", self.parent_path() / "slurry"})
    if (ok(c)) return fs::weakly_canonical(c).string();
  if (const char* path = std::getenv("PATH"))
    for (auto& d : split(path, ':'))
      if (ok(fs::path(d) / "slurry")) return (fs::path(d) / "slurry").string();
  return "";
}

// `slurry info` for one run spec: exit code, its JSON (stdout) and its message (stderr). Memoised per
// process: the refusal check and the cost prediction of a submit ask about the same specs.
struct SolverInfo { int rc; std::string json, message; };
const SolverInfo& solver_info(const std::string& solver, const FlatSpec& spec) {
  static std::map<std::string, SolverInfo> cache;
  const std::string yaml = to_yaml(spec);
  const std::string key = solver + '\n' + yaml;
  if (auto it = cache.find(key); it != cache.end()) return it->second;
  const std::string tmp = fmt::format("/tmp/campaign-info-{}-{}.yaml", ::getpid(), cache.size());
  write_file_atomic(tmp, yaml);
  SolverInfo r;
  r.rc = capture({solver, "info", tmp}, r.json);
  if (r.rc != 0) capture({solver, "info", tmp}, r.message, true);  // only a refusal needs its message
  fs::remove(tmp);
  return cache.emplace(key, std::move(r)).first->second;
}

void check_runs_with_solver(const std::string& solver, const std::vector<RunPlan>& runs,
                            const std::vector<std::string>& swept_keys) {
  if (solver.empty()) return;
  std::string refused;
  for (const auto& r : runs) {
    const SolverInfo& info = solver_info(solver, r.spec);
    const int rc = info.rc;
    const std::string& msg = info.message;
    if (rc != 2) continue;
    std::string keys;
    for (const auto& k : swept_keys) keys += fmt::format("{}{}={}", keys.empty() ? "" : ", ", k, r.spec.at(k));
    const auto pos = msg.find("bad spec: ");
    refused += fmt::format("\n  run {} ({}): {}", r.idx, keys, trim(pos == std::string::npos ? msg : msg.substr(pos + 10)));
  }
  if (!refused.empty()) throw SpecError("the solver refuses these runs; fix the base or the sweep:" + refused);
}

std::string solver_version(const std::string& solver) {
  std::string out;
  if (!solver.empty() && capture({solver, "--version"}, out) == 0 && !trim(out).empty())
    return trim(split(trim(out), '\n').front());
  return std::string("slurry-") + SLURRY_PIPELINE_VERSION;
}

CampaignPaths paths_for(const CampaignSpec& c) {
  CampaignPaths p;
  p.root = fs::absolute(c.root).lexically_normal().string();
  p.db = (fs::path(p.root) / "campaign.db").string();
  return p;
}

const std::vector<std::string>& observables() {
  static const std::vector<std::string> o{"us", "us_seen", "ux", "uy", "uz", "uyz", "upx", "upy", "upz", "upyz"};
  return o;
}

const std::vector<std::string>& tank_observables() {
  static const std::vector<std::string> o{"power_number", "suspended_fraction", "cloud_height", "mean_height",
                                          "floor_fraction", "kinetic_energy"};
  return o;
}

std::vector<StatRow> analyse_run(const std::string& run_id, const std::string& dir, double min_n_eff) {
  Series s = read_series((fs::path(dir) / "series.csv").string());
  std::vector<StatRow> out;
  if (s.rows() == 0) return out;
  // a tank's series (schemas/run_dir.md): its own observables over revolutions, the window found
  // on the power number (the suspension's observables drift while the bed erodes: their flags say so)
  const bool tank = s.col("power_number") != nullptr;
  std::size_t start = 0;
  for (const char* k : {"us", "ux", "upx", "power_number"})
    if (auto* c = s.col(k)) start = std::max(start, detect_start(*c));
  const std::vector<double>* t = s.col(tank ? "revolutions" : "t");
  for (auto& o : tank ? tank_observables() : observables()) {
    auto* c = s.col(o);
    if (!c) continue;
    SeriesStats st = window_stats(*c, start, min_n_eff);
    StatRow r;
    r.run_id = run_id;
    r.observable = o;
    r.mean = st.mean;
    r.err = st.err;
    r.err_batch = st.err_batch;
    r.tau_int = st.tau_int;
    r.window_index = static_cast<long long>(st.start);
    r.window_start = t && st.start < t->size() ? (*t)[st.start] : NAN;
    r.n_samples = static_cast<long long>(st.n);
    r.n_eff = st.n_eff;
    r.flags = st.flags_text();
    out.push_back(r);
  }
  return out;
}

Manager::Manager(const CampaignSpec& spec, SubmitOptions opts, std::unique_ptr<Executor> exec)
    : spec_(spec), opts_(std::move(opts)), exec_(std::move(exec)), host_(hostname()), pid_(::getpid()) {
  if (!exec_) exec_ = std::make_unique<LocalExecutor>(opts_.jobs);
  if (!opts_.until_error) opts_.until_error = spec_.until_error;
  paths_ = paths_for(spec_);
  if (!opts_.db_path.empty()) paths_.db = fs::absolute(opts_.db_path).string();
  fs::create_directories(paths_.root);
  db_ = std::make_unique<Db>(paths_.db);
}

// Cost model of `campaign submit --dry-run`, in core-seconds (CPU time, what the database records):
//   total_steps * (cells * kCostPerCell + particles * (kCostPerParticle + kCostPerStencilCell * W^3))
//     + particles * kCostStartPerParticle
// with W = floor(2 lambda) + 2 the stencil's cells per side (lambda in lattice units; none for uniform
// mapping). The three rates (schemas/cost_rates.hpp, shared with `slurry bench --scaling`) are fitted
// to finished runs on the 2-core development machine. kCostPerCell is all the per-cell work of a
// step (lattice step, bare velocity, coupling fields, diagnostics). When a kernel changes, rerun the
// bench and the quick.yaml check of docs/campaigns.md and keep the rates that predict finished runs
// (2026-12-16, spatially sorted particles: refitted to the core-seconds of the 17 finished runs of
// base_case.yaml and quick.yaml; again that evening, after the faster wide stencils, to the 15 runs
// of base_case.yaml: docs/campaigns.md). kCostStartPerParticle: packing and set-up
// (CPU time of a 0.02 d/u_inf base-case run / particles). The stepping term is for 1 thread; a run
// given T threads costs cost_rates::thread_cost_factor(T) times as much (parallel efficiency, chosen
// from measurements at T = 2). Calibrated below against finished runs. A stirred tank has its own cell,
// particle and set-up rates (cost_rates::kTank*: walls, Smagorinsky, impeller and wall contacts).
namespace {
constexpr double kCostPerCell = cost_rates::kPerCell;
constexpr double kCostPerParticle = cost_rates::kPerParticle;
constexpr double kCostPerStencilCell = cost_rates::kPerStencilCell;
constexpr double kCostStartPerParticle = 50e-6; // s per particle, once per run
}  // namespace

unsigned Manager::threads_for(const PlannedRun& p) const {
  if (executor_threads(p)) return exec_->threads_per_run();
  return static_cast<unsigned>(std::max(1.0, num(p.plan.spec, "run.threads")));
}

namespace {
// The threads a finished run's last attempt ran on: the `--set run.threads=N` the manager gave it
// (run.threads: 0), else `fallback` (the spec's own count).
unsigned threads_of_attempt(const std::vector<AttemptRow>& attempts, unsigned fallback) {
  if (attempts.empty()) return fallback;
  const std::string& argv = attempts.back().argv;
  const auto at = argv.rfind("run.threads=");
  if (at == std::string::npos) return fallback;
  const long n = std::strtol(argv.c_str() + at + std::string("run.threads=").size(), nullptr, 10);
  return n >= 1 ? static_cast<unsigned>(n) : fallback;
}
}  // namespace

double Manager::predict(const PlannedRun& p, unsigned threads) {
  if (opts_.solver.empty()) return -1;
  const SolverInfo& info = solver_info(opts_.solver, p.plan.spec);
  if (info.rc != 0) return -1;
  try {
    YAML::Node n = parse_json(info.json);
    double steps = n["total_steps"].as<double>(), cells = n["n_cells"].as<double>(),
           parts = n["particles"].as<double>(0.0);
    double stencil = 0;
    if (n["lambda_lattice"] && n["lambda_lattice"].as<std::string>() != "inf") {
      const double w = std::floor(2.0 * n["lambda_lattice"].as<double>()) + 2.0;
      stencil = w * w * w;
    }
    const double markers = n["markers_per_sphere"] ? n["markers_per_sphere"].as<double>() : 0.0;  // resolved runs
    const bool tank = n["scene"] && n["scene"].as<std::string>() == "stirred_tank";  // its own rates (cost_rates.hpp)
    const double per_cell = tank ? (parts > 0 ? cost_rates::kTankPerCell : cost_rates::kTankLiquidPerCell) : kCostPerCell;
    const double per_particle = kCostPerParticle + (tank ? cost_rates::kTankExtraPerParticle : 0.0);
    const double one_thread = steps * (cells * per_cell + parts * (per_particle + kCostPerStencilCell * stencil +
                                                                  cost_rates::kPerMarker * markers));
    return one_thread * cost_rates::thread_cost_factor(threads) +
           parts * (tank ? cost_rates::kTankStartPerParticle : kCostStartPerParticle);
  } catch (...) {
    return -1;
  }
}

namespace {
bool actionable(const std::string& action) {  // the plan's actions that run the solver
  return action == "new" || action == "resume" || action == "rerun" || action == "retry" || action == "retry-resume" ||
         action == "extend";
}
}  // namespace

std::vector<PlannedRun> Manager::plan() {
  auto orphans = db_->recover_orphans();
  for (auto& o : orphans) spdlog::warn("run {}: orphaned by a dead manager, now interrupted (resumable)", o);
  refresh();  // jobs of a batch system that ended since the last look
  auto runs = expand(spec_);
  planned_.clear();
  db_->transaction([&] {
    db_->upsert_campaign(spec_.name, spec_.path, spec_.text, paths_.root);
    for (auto& r : runs) {
      PlannedRun p;
      p.plan = r;
      p.id = run_id(r.spec, opts_.solver_version);
      p.dir = (fs::path(paths_.root) / p.id).string();
      RunRow row;
      row.id = p.id;
      row.campaign = spec_.name;
      row.idx = static_cast<long long>(r.idx);
      row.spec = to_yaml(r.spec);
      row.canonical = canonical_text(r.spec);
      row.params = params_json(r.params);
      row.solver_version = opts_.solver_version;
      row.dir = p.dir;
      db_->insert_run(row);
      planned_.push_back(p);
    }
  });
  double actual = 0, predicted = 0;
  for (auto& p : planned_) {
    auto row = db_->run(p.id);
    const std::string st = row ? row->state : "pending";
    p.state = st;
    p.threads = threads_for(p);
    if (auto it = std::find_if(active_.begin(), active_.end(), [&](const Active& a) { return a.run_id == p.id; });
        it != active_.end()) {  // its job has not ended yet (a cancelled one may still be stopping)
      p.action = "running";
      p.note = fmt::format("{} job {} ({})", exec_->name(), it->job_id, row ? row->job_state : "");
      continue;
    }
    bool has_restart = !restart_files(p.dir).empty();
    const bool finished = st == "done" || st == "not_steady";
    // a finished run is predicted on the threads it ran on, so that the calibration below compares
    // like with like whatever --jobs this call has
    if (finished) p.threads = threads_of_attempt(db_->attempts(p.id), p.threads);
    if (opts_.dry_run) p.predicted_core_s = predict(p, p.threads);
    if (finished) {
      p.action = "done";
      if (opts_.until_error) {
        for (auto& s : db_->statistics(p.id))
          if (is_key_observable(s.observable) && (s.err > *opts_.until_error * std::abs(s.mean) || st == "not_steady"))
            p.action = "extend";
      }
      if (auto c = db_->cost(p.id); c && p.predicted_core_s > 0) actual += c->core_seconds, predicted += p.predicted_core_s;
      if (st == "not_steady" && p.action == "done") p.note = "not steady (extend with --until-error)";
    } else if (st == "pending" || st == "cancelled") {
      p.action = has_restart ? "resume" : "new";
    } else if (st == "interrupted") {
      p.action = has_restart ? "resume" : "rerun";
      p.note = row->reason;
    } else if (st == "failed") {
      p.action = opts_.retry_failed ? (has_restart ? "retry-resume" : "retry") : "skip";
      p.note = "failed: " + row->reason;
    } else if (st == "diverged") {
      p.action = opts_.retry_diverged ? (has_restart ? "retry-resume" : "retry") : "skip";
      p.note = "diverged: " + row->reason + (opts_.retry_diverged ? "" : " (not retried; use retry --diverged)");
    } else if (st == "running") {
      p.action = "running";
      p.note = row->job_id.empty() ? fmt::format("held by pid {} on {}", row->lease_pid, row->lease_host)
                                   : fmt::format("{} job {} ({})", row->executor, row->job_id, row->job_state);
    }
  }
  if (!trim(opts_.where).empty()) hold_unselected();
  if (predicted > 0 && actual > 0)  // calibrate the cost model on this campaign's finished runs
    for (auto& p : planned_)
      if (p.predicted_core_s > 0) p.predicted_core_s *= actual / predicted;
  return planned_;
}

// submit --where: a table of the planned runs (id and every resolved spec key) filtered like the
// rows of `campaign results`; the runs left out that would have run are held.
void Manager::hold_unselected() {
  Table t;
  t.columns = {"id"};
  for (auto& [k, v] : planned_.front().plan.spec) t.columns.push_back(k);
  for (auto& p : planned_) {
    std::vector<std::string> row{p.id};
    for (auto& c : t.columns)
      if (c != "id") row.push_back(p.plan.spec.count(c) ? p.plan.spec.at(c) : "");
    t.add(row);
  }
  const Table kept = filter_rows(t, opts_.where);
  if (kept.rows.empty())
    throw UsageError(fmt::format("--where '{}' selects none of the campaign's {} run(s)", opts_.where, planned_.size()));
  std::set<std::string> ids;
  for (auto& r : kept.rows) ids.insert(r[0]);
  for (auto& p : planned_)
    if (!ids.count(p.id) && actionable(p.action)) p.action = "held", p.note = "not selected by --where";
}

std::optional<double> Manager::extended_duration(const std::string& id, const StatRow& s, double t_end, std::string& why) {
  why.clear();
  if (!opts_.until_error) return std::nullopt;
  double rel = std::abs(s.mean) > 0 ? s.err / std::abs(s.mean) : INFINITY;
  bool unsteady = s.flags.find("not_steady") != std::string::npos;
  if (rel <= *opts_.until_error && !unsteady) return std::nullopt;
  FlatSpec spec;
  for (auto& p : planned_)
    if (p.id == id) spec = p.plan.spec;
  auto row = db_->run(id);
  if (spec.empty() && row) spec = parse_run_spec_node(YAML::Load(row->spec), "run " + id);
  double base_T = num(spec, "run.duration");
  double T = row && row->duration_override ? *row->duration_override : base_T;
  if (!std::isfinite(t_end)) t_end = T;
  // The error falls as 1/sqrt(window length): the window must grow by (rel/target)^2, and hold
  // at least ~24 effective samples.
  double win = std::max(t_end - s.window_start, 1e-9);
  double factor = std::max(std::pow(rel / *opts_.until_error, 2), s.n_eff > 0 ? 24.0 / s.n_eff : 2.0);
  double newT = std::min(std::ceil(s.window_start + win * factor * 1.1), base_T * spec_.max_extend_factor);
  if (newT <= T * 1.01) {
    why = fmt::format("{} rel. error {:.2g} above target {:.2g} but run.duration {} is at its cap ({} x {})", s.observable, rel,
                      *opts_.until_error, fmt_num(T), spec_.max_extend_factor, fmt_num(base_T));
    return std::nullopt;
  }
  why = fmt::format("{} rel. error {:.2g}{} > target {:.2g}: extending run.duration {} -> {}", s.observable, rel,
                    unsteady ? " (not steady)" : "", *opts_.until_error, fmt_num(T), fmt_num(newT));
  return newT;
}

std::optional<Manager::Prepared> Manager::prepare(const PlannedRun& p, int n_extend, int n_resubmit) {
  // A run cancelled after this manager planned it stays cancelled.
  std::vector<std::string> from{"pending", "interrupted"};
  if (p.state == "cancelled") from.push_back("cancelled");
  if (opts_.retry_failed) from.push_back("failed");
  if (opts_.retry_diverged) from.push_back("diverged");
  if (p.action == "extend") from.insert(from.end(), {"done", "not_steady"});
  if (!db_->claim(p.id, from, pid_, host_)) {
    spdlog::info("run {}: taken by another manager or no longer runnable, skipped", p.id);
    return std::nullopt;
  }
  try {
    fs::create_directories(p.dir);
    const std::string input = (fs::path(p.dir) / "input.yaml").string();
    write_file_atomic(input, to_yaml(p.plan.spec));
    if (p.action == "extend") {
      std::string why;
      std::optional<double> T;
      for (auto& st : db_->statistics(p.id))
        if (is_key_observable(st.observable)) {
          auto c = db_->cost(p.id);
          T = extended_duration(p.id, st, c ? c->simulated : NAN, why);
        }
      if (!T) {
        std::string back = "done";
        for (auto& st : db_->statistics(p.id))
          if (is_key_observable(st.observable) && st.flags.find("not_steady") != std::string::npos) back = "not_steady";
        db_->release(p.id, back, why);
        spdlog::info("run {}: not extended: {}", p.id, why.empty() ? "error already below target" : why);
        return std::nullopt;
      }
      db_->set_duration_override(p.id, *T);
      spdlog::info("run {}: {}", p.id, why);
    }
    auto row = db_->run(p.id);
    auto prior = db_->attempts(p.id);
    std::vector<std::string> argv{opts_.solver};
    std::string command;
    if (!restart_files(p.dir).empty()) {
      command = "resume";
      argv.insert(argv.end(), {"resume", p.dir});
    } else {
      // No restart file: start from scratch; keep what an earlier attempt left for inspection.
      std::vector<std::string> leftovers;
      for (const char* f : {"spec.yaml", "series.csv", "progress.json", "snapshots", "restart"})
        if (fs::exists(fs::path(p.dir) / f)) leftovers.push_back(f);
      if (!leftovers.empty()) {
        fs::path keep = fs::path(p.dir) / "previous" / fmt::format("attempt_{}", prior.size());
        fs::create_directories(keep);
        for (auto& f : leftovers) fs::rename(fs::path(p.dir) / f, keep / f);
        spdlog::warn("run {}: no restart file, starting from scratch (earlier output moved to {})", p.id, keep.string());
      }
      command = "run";
      argv.insert(argv.end(), {"run", input, "--out", p.dir});
    }
    if (row && row->duration_override) argv.insert(argv.end(), {"--set", fmt::format("run.duration={}", *row->duration_override)});
    const unsigned threads = threads_for(p);
    if (executor_threads(p)) argv.insert(argv.end(), {"--set", fmt::format("run.threads={}", threads)});
    Job j;
    j.run_id = p.id;
    j.dir = p.dir;
    j.command = command;
    j.argv = argv;
    j.stderr_path = (fs::path(p.dir) / "stderr.log").string();
    j.stdout_path = (fs::path(p.dir) / "stdout.log").string();
    if (exec_->detached()) {  // for packing short runs together
      const double core_s = predict(p, threads);  // on the threads this attempt gets
      j.predicted_wall_s = core_s > 0 ? core_s / threads : -1;
    }
    {
      std::FILE* f = std::fopen(j.stderr_path.c_str(), "a");
      if (f) {
        std::fprintf(f, "=== campaign attempt %zu %s: %s\n", prior.size() + 1, now_iso().c_str(), argv_text(argv).c_str());
        std::fclose(f);
      }
    }
    fs::remove(fs::path(p.dir) / "progress.json");  // the last attempt's: not this one's progress
    Prepared x;
    x.job = j;
    x.active.run_id = p.id;
    x.active.dir = p.dir;
    x.active.command = command;
    x.active.n_extend = n_extend;
    x.active.n_resubmit = n_resubmit;
    auto rf = restart_files(p.dir);
    x.active.restart_at_start = rf.empty() ? "" : rf.back();
    return x;
  } catch (const std::exception& e) {
    db_->release(p.id, "failed", std::string("could not start: ") + e.what());
    spdlog::error("run {}: could not start: {}", p.id, e.what());
    return std::nullopt;
  }
}

void Manager::launch(std::vector<Prepared>& batch) {
  if (batch.empty()) return;
  std::vector<Job> jobs;
  for (auto& b : batch) jobs.push_back(b.job);
  std::vector<JobHandle> handles;
  try {
    handles = exec_->submit(jobs);
    if (handles.size() != jobs.size()) throw std::runtime_error("executor returned a wrong number of job handles");
  } catch (const std::exception& e) {
    std::string one_line = e.what();  // the reason column is one line
    for (auto& c : one_line)
      if (c == '\n') c = ' ';
    for (auto& b : batch) {
      if (exec_->detached()) {  // nothing ran: back to where it was, to be submitted again
        const bool restart = !restart_files(b.active.dir).empty();
        db_->release(b.active.run_id, restart ? "interrupted" : "pending", "could not submit: " + one_line);
      } else {
        db_->release(b.active.run_id, "failed", std::string("could not start: ") + e.what());
      }
    }
    if (exec_->detached()) throw std::runtime_error(fmt::format("{} run(s) not submitted: {}", batch.size(), e.what()));
    spdlog::error("run {}: could not start: {}", batch.front().active.run_id, e.what());
    return;
  }
  for (std::size_t i = 0; i < batch.size(); ++i) {
    auto& b = batch[i];
    const auto& h = handles[i];
    if (exec_->detached()) db_->hand_over(b.active.run_id, exec_->name(), h.job_id);
    else db_->set_solver_pid(b.active.run_id, h.pid), db_->set_job(b.active.run_id, exec_->name(), h.job_id);
    AttemptRow a;
    a.run_id = b.active.run_id;
    a.command = b.job.command;
    a.argv = argv_text(b.job.argv);
    a.start_time = now_unix();
    a.host = host_;
    a.manager_pid = pid_;
    a.pid = h.pid;
    a.executor = exec_->name();
    a.job_id = h.job_id;
    Active act = b.active;
    act.attempt_id = db_->start_attempt(a);
    act.pid = h.pid;
    act.job_id = h.job_id;
    active_.push_back(act);
    if (h.job_id.empty()) spdlog::info("run {}: {} (pid {})", act.run_id, act.command, h.pid);
    else spdlog::info("run {}: {} as {} job {}", act.run_id, act.command, exec_->name(), h.job_id);
  }
}

void Manager::collect() {
  if (!exec_->detached()) return;
  for (auto& [id, job, dir] : db_->open_jobs(spec_.name, exec_->name())) {
    if (std::any_of(active_.begin(), active_.end(), [&](const Active& a) { return a.run_id == id; })) continue;
    auto atts = db_->attempts(id);
    if (atts.empty()) continue;
    Active a;
    a.run_id = id;
    a.dir = dir;
    a.command = atts.back().command;
    a.attempt_id = atts.back().id;
    a.job_id = job;
    exec_->track(id, job, dir);
    active_.push_back(a);
  }
}

bool Manager::handle(const JobResult& r, Active& a) {
  if (exec_->detached()) {
    // one manager records a job's end (a `campaign status` may look at the same time)
    if (!db_->take_job_result(a.run_id, a.job_id, pid_, host_)) return false;
  }
  bool again = finish(r, a);
  if (again) ++a.n_extend;
  if (exec_->detached()) {
    auto row = db_->run(a.run_id);
    // a job we cancelled ourselves and the batch system has no record of: it was cancelled
    const bool ours = row && row->state == "cancelled";
    db_->set_job_state(a.run_id, !r.engine_state.empty() ? r.engine_state : ours ? "CANCELLED" : "UNKNOWN");
    if (!again && row && row->state == "interrupted") {
      // A batch system stopped it (time limit, preemption, node failure, kill): resubmit with a
      // new job if the job got somewhere (a newer restart file) and the cap allows it.
      auto rf = restart_files(a.dir);
      const std::string now = rf.empty() ? "" : rf.back();
      if (a.n_resubmit >= opts_.max_resubmits)
        spdlog::warn("run {}: interrupted {} times in this submit; not resubmitted (campaign resume does)", a.run_id, a.n_resubmit);
      else if (a.restart_at_start != "?" && now == a.restart_at_start && a.n_resubmit >= 3)
        spdlog::warn("run {}: its last jobs wrote no new restart file; not resubmitted (campaign resume does)", a.run_id);
      else
        again = true, ++a.n_resubmit;
    }
  }
  return again;
}

int Manager::refresh() {
  if (!exec_->detached()) return 0;
  collect();
  int n = 0;
  for (auto& r : exec_->poll()) {
    auto it = std::find_if(active_.begin(), active_.end(), [&](const Active& a) { return a.run_id == r.run_id; });
    if (it == active_.end()) continue;
    Active a = *it;
    active_.erase(it);
    handle(r, a);  // resubmission is submit's business, not status's
    ++n;
  }
  auto states = exec_->states();
  for (auto& a : active_)
    if (auto it = states.find(a.job_id); it != states.end()) db_->set_job_state(a.run_id, it->second.state);
  return n;
}

bool Manager::finish(const JobResult& r, Active a) {
  auto prog = read_progress((fs::path(a.dir) / "progress.json").string());
  std::string tail = tail_file((fs::path(a.dir) / "stderr.log").string(), 20);
  std::string state, reason;
  const std::string msg = prog && !prog->message.empty() ? prog->message : last_line(tail);
  switch (r.exit_code) {
    case 0: state = "done"; break;
    case 1: state = "failed", reason = "solver usage error: " + msg; break;
    case 2: state = "failed", reason = "bad spec: " + msg; break;
    case 3: state = "diverged", reason = msg.empty() ? "diverged (no message)" : msg; break;
    case 4: state = "failed", reason = "I/O error: " + msg; break;
    case 5:
      state = "interrupted";
      reason = r.note.empty() ? "interrupted (SIGINT/SIGTERM), restart file written" : "interrupted, restart file written";
      break;
    case 127: state = "failed", reason = "cannot execute solver " + opts_.solver; break;
    case JobResult::kNoSolverExit: state = "interrupted", reason = "stopped by the batch system (resumable from its newest restart file)"; break;
    case JobResult::kEngineFailed: state = "failed", reason = "the batch system failed the job"; break;
    default:
      if (r.exit_code < 0) state = "interrupted", reason = fmt::format("solver killed by signal {}", -r.exit_code);
      else state = "failed", reason = fmt::format("solver exit code {}: {}", r.exit_code, msg);
  }
  if (!r.note.empty() && state != "done") reason = reason + " (" + r.note + ")";
  bool again = false;
  if (state == "done") {
    auto stats = analyse_run(a.run_id, a.dir);
    if (stats.empty()) state = "failed", reason = "solver exited 0 but series.csv holds no rows";
    db_->store_statistics(stats);
    for (auto& s : stats)
      if (is_key_observable(s.observable)) {
        if (s.flags.find("not_steady") != std::string::npos) {
          state = "not_steady";
          reason = fmt::format("quasi-steady window from t = {} leaves n_eff = {:.1f} < 20", fmt_num(s.window_start), s.n_eff);
        }
        if (opts_.until_error && a.n_extend < opts_.max_extensions) {
          std::string why;
          if (auto T = extended_duration(a.run_id, s, prog ? prog->t : NAN, why)) {
            db_->set_duration_override(a.run_id, *T);
            reason = why;
            spdlog::info("run {}: {}", a.run_id, reason);
            state = "interrupted";
            again = true;
          } else if (!why.empty()) {
            reason += (reason.empty() ? "" : "; ") + why;
          }
        }
      }
  }
  if (state == "done" || state == "not_steady") {
    // a finished run that had to be resumed says why (the first interruption and how many)
    int n = 0;
    std::string first;
    for (auto& x : db_->attempts(a.run_id))
      if (x.id != a.attempt_id && x.outcome == "interrupted") {
        if (!n) first = x.reason;
        ++n;
      }
    if (n) reason += fmt::format("{}resumed {}x, first after: {}", reason.empty() ? "" : "; ", n, first);
  }
  AttemptRow at;
  at.id = a.attempt_id;
  at.end_time = now_unix();
  at.exit_code = r.exit_code;
  at.outcome = state;
  at.reason = reason;
  at.stderr_tail = tail;
  at.core_seconds = r.core_seconds > 0 ? r.core_seconds : (prog ? prog->core_seconds : 0);
  at.wall_s = r.wall_s;
  at.cell_updates = prog ? prog->cell_updates : 0;
  at.peak_rss_bytes = std::max(r.peak_rss_bytes, prog ? prog->peak_rss_bytes : 0);
  at.pid = r.pid;
  db_->finish_attempt(at);
  // cancel may have marked the run while it ran: keep that.
  auto now = db_->run(a.run_id);
  if (now && now->state == "cancelled")
    state = "cancelled", reason = r.note.empty() ? "cancelled" : "cancelled (" + r.note + ")", again = false;
  db_->release(a.run_id, state, reason);
  CostRow c;
  c.run_id = a.run_id;
  for (auto& x : db_->attempts(a.run_id)) {
    c.core_seconds += x.core_seconds.value_or(0);
    c.wall_s += x.wall_s.value_or(0);
    c.cell_updates = std::max(c.cell_updates, x.cell_updates.value_or(0));  // each the run's count at its end
    c.peak_rss_bytes = std::max(c.peak_rss_bytes, x.peak_rss_bytes.value_or(0));
    c.attempts++;
  }
  // The solver's own figures are cumulative over the steps the result is made of (schemas/run_dir.md):
  // they include an orphaned attempt, whose process the manager never reaped, and count once the
  // steps an interrupted attempt ran past its last restart file. The attempts' sum is the fallback.
  if (prog && prog->wall_s > 0 && prog->cell_updates > 0)
    c.core_seconds = prog->core_seconds, c.wall_s = prog->wall_s, c.cell_updates = prog->cell_updates;
  Series s = read_series((fs::path(a.dir) / "series.csv").string());
  if (auto* t = s.col(s.col("t") ? "t" : "revolutions"); t && !t->empty()) c.simulated = t->back();
  else if (prog) c.simulated = prog->t;
  db_->store_cost(c);
  auto lvl = state == "done" ? spdlog::level::info : spdlog::level::warn;
  spdlog::log(lvl, "run {}: {} ({}){}{}", a.run_id, state,
              r.exit_code == JobResult::kNoSolverExit ? "no solver exit status"
              : r.exit_code == JobResult::kEngineFailed ? "failed by the batch system"
                                                        : fmt::format("exit {}", r.exit_code),
              reason.empty() ? "" : ": ", reason);
  return again;
}

void Manager::print_progress(std::size_t queued, bool final_line) {
  std::size_t done = 0, total = planned_.size();
  for (auto& p : planned_)
    if (auto row = db_->run(p.id); row && (row->state == "done" || row->state == "not_steady")) ++done;
  std::string head = fmt::format("[campaign {}] {}/{} done, {} running, {} queued, {} elapsed", spec_.name, done, total,
                                 active_.size(), queued, human_duration(now_unix() - started_));
  std::vector<std::string> lines;
  for (auto& a : active_) {
    auto pr = read_progress((fs::path(a.dir) / "progress.json").string());
    std::string l = run_progress_line(a.run_id, a.command, pr);
    if (!a.job_id.empty()) {
      auto st = exec_->states();
      auto it = st.find(a.job_id);
      l += fmt::format("  ({} job {} {})", exec_->name(), a.job_id, it == st.end() ? "" : it->second.state);
    }
    lines.push_back(l);
  }
  if (live_on_) {  // a terminal: the block is redrawn in place by run()'s loop
    live_text_.clear();
    if (final_line) return;
    live_text_ = head + "\n";
    for (auto& l : lines) live_text_ += "  " + l + "\n";
    return;
  }
  fmt::print(stderr, "{}\n", head);
  for (auto& l : lines) fmt::print(stderr, "[campaign {}]   {}\n", spec_.name, l);
  std::fflush(stderr);
}

int Manager::run() {
  if (opts_.solver.empty()) throw UsageError("no solver found: pass --solver PATH or set SLURRY_BIN");
  if (planned_.empty()) plan();
  struct Queued {
    PlannedRun p;
    int n_extend = 0, n_resubmit = 0;
  };
  std::vector<Queued> queue;
  int not_selected = 0;
  for (auto& p : planned_)
    if (actionable(p.action))
      queue.push_back({p});
    else if (p.action == "held")
      ++not_selected;
    else if (p.action == "skip")
      spdlog::warn("run {}: {}", p.id, p.note);
    else if (p.action == "running" && !p.note.empty() && !p.note.starts_with("held by") && !p.note.starts_with(exec_->name() + " "))
      spdlog::warn("run {}: in {}; follow it with `campaign status` or the executor that holds it", p.id, p.note);
  if (not_selected)
    spdlog::info("{} run(s) not selected by --where '{}' wait (a submit without it runs them)", not_selected, opts_.where);
  started_ = now_unix();
  live_on_ = opts_.progress_every > 0 && ::isatty(2);
  collect();  // jobs already in the batch system: followed like the ones submitted now
  std::size_t qi = 0;
  double last_beat = now_unix(), last_progress = 0, last_wait_note = 0;
  bool stopping = false;
  const bool detached = exec_->detached();
  while (true) {
    if (live_on_) live_.clear();  // log lines of this pass go where the progress block was
    if (stop_requested() && !stopping) {
      stopping = true;
      if (detached) {
        spdlog::warn("stop requested: no longer following {} job(s); they keep running in the batch system "
                     "(`campaign status` follows them, `campaign cancel` stops them)", active_.size());
      } else {
        spdlog::warn("stop requested: asking {} solver(s) to write a restart file and stop", active_.size());
        for (auto& a : active_) exec_->terminate({a.run_id, a.pid, a.job_id});
      }
    }
    if (!stopping && qi < queue.size()) {
      // local: as many as there are free slots; a batch system: all of them, as one submission
      std::vector<Prepared> batch;
      for (std::size_t cap = exec_->capacity(); qi < queue.size() && batch.size() < cap;) {
        auto q = queue[qi++];
        if (auto x = prepare(q.p, q.n_extend, q.n_resubmit)) batch.push_back(std::move(*x));
        if (!detached) {
          launch(batch);
          batch.clear();
          cap = exec_->capacity() + batch.size();
        }
      }
      launch(batch);
    }
    if (detached && !opts_.wait && qi >= queue.size()) break;  // submitted: the batch system runs them
    for (auto& r : exec_->poll()) {
      auto it = std::find_if(active_.begin(), active_.end(), [&](const Active& a) { return a.run_id == r.run_id; });
      if (it == active_.end()) continue;
      Active a = *it;
      active_.erase(it);
      if (handle(r, a) && !stopping) {
        for (auto& p : planned_)
          if (p.id == a.run_id) {
            PlannedRun q = p;
            q.action = "resume";
            queue.push_back({q, a.n_extend, a.n_resubmit});
          }
      }
    }
    double now = now_unix();
    if (now - last_beat > 5) db_->heartbeat(pid_, host_), last_beat = now;
    bool finished = active_.empty() && (qi >= queue.size() || stopping);
    if (detached && stopping) finished = true;
    if (finished && !stopping) {
      // Runs held by another manager: wait for them; if that manager dies, take them over.
      std::size_t elsewhere = 0;
      for (auto& o : db_->recover_orphans())
        for (auto& p : planned_)
          if (p.id == o) {
            spdlog::warn("run {}: its manager died, resuming it here", o);
            PlannedRun q = p;
            q.action = "resume";
            queue.push_back({q});
          }
      for (auto& p : planned_)
        if (auto row = db_->run(p.id); row && row->state == "running" && row->job_id.empty()) ++elsewhere;
      if (qi < queue.size()) continue;
      if (elsewhere) {
        if (now - last_wait_note > 30) {
          spdlog::info("waiting for {} run(s) held by another manager", elsewhere);
          last_wait_note = now;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
        continue;
      }
    }
    if (opts_.progress_every > 0 && (now - last_progress >= (::isatty(2) ? opts_.progress_every : 5 * opts_.progress_every) || finished)) {
      print_progress(queue.size() - qi, finished);
      last_progress = now;
    }
    if (finished) break;
    if (live_on_ && !live_text_.empty()) live_.draw(live_text_);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  if (live_on_) live_.clear();
  int bad = 0;
  std::size_t nsteady = 0, held = 0;
  for (auto& p : planned_) {
    auto row = db_->run(p.id);
    const bool in_job = row && row->state == "running" && !row->job_id.empty();
    if (in_job) ++held;
    if (p.action == "held") continue;  // not selected by --where: neither run nor counted against the exit code
    if (!row || (row->state != "done" && row->state != "not_steady" && !(detached && !opts_.wait && in_job))) ++bad;
    if (row && row->state == "not_steady") ++nsteady;
  }
  if (detached && !opts_.wait && held)
    spdlog::info("{} run(s) in {} jobs; `campaign status {}` follows them, `campaign resume {}` resubmits interrupted ones",
                 held, exec_->name(), spec_.name, spec_.name);
  if (nsteady) spdlog::warn("{} run(s) not steady by their end (see `campaign status`)", nsteady);
  if (bad) spdlog::warn("{} of {} run(s) not finished", bad, planned_.size());
  if (!(detached && !opts_.wait) && spdlog::should_log(spdlog::level::info)) {
    std::map<std::string, int> counts;
    for (auto& p : planned_)
      if (auto row = db_->run(p.id)) counts[row->state]++;
    fmt::print(stderr, "{}", submit_summary(spec_.name, counts, now_unix() - started_, paths_.root, paths_.db));
    std::fflush(stderr);
  }
  return bad ? kRunsFailed : kOk;
}

}  // namespace slurry::pipe
