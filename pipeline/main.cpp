// campaign: the campaign manager (specs -> runs -> database -> tables and reports).
// Data goes to stdout, logs to stderr; exit codes in util.hpp and docs/campaigns.md.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "benchmark_export.hpp"
#include "benchmarks.hpp"
#include "calibrate.hpp"
#include "campaign_spec.hpp"
#include "database.hpp"
#include "executor.hpp"
#include "manager.hpp"
#include "queries.hpp"
#include "report.hpp"
#include "util.hpp"
#include "views.hpp"

namespace fs = std::filesystem;
using namespace slurry::pipe;

namespace {

struct Globals {
  std::string runs_dir = "runs", db, solver, solver_version, benchmarks;
  bool verbose = false, quiet = false;
};

bool is_spec_file(const std::string& a) {
  return (a.ends_with(".yaml") || a.ends_with(".yml")) && fs::is_regular_file(a);
}

// A campaign argument: a spec file, or a name under --runs-dir (or --db).
struct Located {
  std::string name, db;
  std::optional<CampaignSpec> spec;
};

Located locate(const Globals& g, const std::string& arg) {
  Located l;
  if (is_spec_file(arg)) {
    l.spec = load_campaign(arg);
    l.name = l.spec->name;
    l.db = g.db.empty() ? paths_for(*l.spec).db : g.db;
  } else {
    l.name = arg;
    l.db = g.db.empty() ? (fs::path(g.runs_dir) / arg / "campaign.db").string() : g.db;
  }
  if (!fs::exists(l.db)) throw UsageError(fmt::format("no database for campaign '{}' at {} (submit it first, or pass --db / --runs-dir)", arg, l.db));
  return l;
}

// All campaign databases under --runs-dir (or --db).
std::vector<std::string> all_dbs(const Globals& g) {
  if (!g.db.empty()) return {g.db};
  std::vector<std::string> out;
  std::error_code ec;
  for (auto& e : fs::directory_iterator(g.runs_dir, ec))
    if (fs::exists(e.path() / "campaign.db")) out.push_back((e.path() / "campaign.db").string());
  std::sort(out.begin(), out.end());
  return out;
}

CampaignSpec stored_spec(Db& db, const std::string& name) {
  auto info = db.campaign_info(name);
  if (!info) throw UsageError("campaign '" + name + "' is not in the database");
  CampaignSpec c = parse_campaign((*info)[1], (*info)[0]);
  c.path = (*info)[0];
  c.root = (*info)[2];
  return c;
}

// Executor flags of submit/resume/retry: --executor and the engine's own (--partition, --time, ...).
struct ExecFlags {
  std::string executor;
  std::map<std::string, std::string> values;
  std::map<std::string, CLI::Option*> given;
  CLI::Option* executor_opt = nullptr;
  bool wait = false;
};

void add_executor_flags(CLI::App* app, ExecFlags& f) {
  f.executor_opt = app->add_option("--executor", f.executor,
                                   "local or slurm (default: the engine of the campaign's last submit, else local)");
  const std::vector<std::pair<std::string, std::string>> flags{
      {"partition", "slurm: partition (sbatch --partition)"},
      {"time", "slurm: time limit per job (MM, HH:MM:SS, D-HH:MM); the solver gets SIGTERM --signal-lead s before it"},
      {"cpus-per-run", "slurm: CPUs per run (sbatch --cpus-per-task; run.threads: 0 becomes this), default 1"},
      {"account", "slurm: account (sbatch --account)"},
      {"qos", "slurm: QOS (sbatch --qos)"},
      {"signal-lead", "slurm: seconds before the time limit at which the solver gets SIGTERM (default 120, at most half of --time)"},
      {"max-array-size", "slurm: tasks per job array (default: the cluster's MaxArraySize)"},
      {"pack", "slurm: runs predicted shorter than this many seconds share array tasks of at most that length (default 60, 0: off)"},
      {"poll-every", "slurm: seconds between squeue queries while following jobs (default 5)"},
      {"sbatch-args", "slurm: further sbatch arguments, space separated (e.g. '--mem=4G --constraint=avx2')"}};
  for (auto& [k, d] : flags) f.given[k] = app->add_option("--" + k, f.values[k], d);
  app->add_flag("--wait", f.wait, "slurm: stay until every run is finished, resubmitting interrupted runs (default: return after submitting)");
}

// The engine and its options: the flags given, on top of what the campaign's last submit used.
std::pair<std::string, ExecutorOptions> resolve_executor(const ExecFlags& f, const std::string& db_path,
                                                         const std::string& campaign, int jobs, bool jobs_given) {
  std::pair<std::string, std::string> stored;
  if (!db_path.empty() && fs::exists(db_path)) {
    Db db(db_path);
    stored = db.campaign_executor(campaign);
  }
  const bool named = f.executor_opt && f.executor_opt->count() > 0;
  std::string name = named ? f.executor : (stored.first.empty() ? "local" : stored.first);
  ExecutorOptions o = stored.first == name ? ExecutorOptions::parse(stored.second) : ExecutorOptions{};
  for (auto& [k, opt] : f.given)
    if (opt->count() > 0) o.values[k] = f.values.at(k);
  if (jobs_given) o.jobs = jobs, o.jobs_given = true;
  o.campaign = campaign;
  if (!named && !stored.first.empty() && stored.first != "local")
    spdlog::info("executor {} (as at the last submit; --executor local to run here)", name);
  return {name, o};
}

// A campaign spec as `campaign submit` takes it: relative to the source tree or the working
// directory where it lies inside one of them, else absolute.
std::string submit_path(const std::string& spec) {
  for (const std::string base : {std::string(SLURRY_SOURCE_DIR), fs::current_path().string()})
    if (std::string rel = relative_if_inside(spec, base); rel != spec) return rel;
  return spec;
}

SubmitOptions make_opts(const Globals& g, const char* argv0, bool need_solver) {
  SubmitOptions o;
  o.solver = find_solver(g.solver, argv0);
  if (o.solver.empty() && need_solver) throw UsageError("no solver found: pass --solver PATH or set SLURRY_BIN");
  if (o.solver.empty()) spdlog::warn("no solver found: run ids use the version '{}', predicted costs are unknown", solver_version(""));
  o.solver_version = g.solver_version.empty() ? solver_version(o.solver) : g.solver_version;
  o.db_path = g.db;
  return o;
}

int do_submit(const CampaignSpec& c, SubmitOptions o, bool dry, const std::string& engine, ExecutorOptions eo,
              bool wait) {
  auto exec = make_executor(engine, eo, paths_for(c).root);  // bad flags are refused before anything is recorded
  check_runs_with_solver(o.solver, expand(c), c.swept_keys());  // nothing is recorded for a refused campaign
  o.jobs = eo.jobs;
  o.wait = wait || !exec->detached();
  Manager m(c, o, std::move(exec));
  auto plan = m.plan();
  if (dry) {
    Table t;
    t.columns = {"idx", "run", "action"};
    std::vector<std::string> keys = c.swept_keys();
    t.columns.insert(t.columns.end(), keys.begin(), keys.end());
    t.columns.insert(t.columns.end(), {"predicted_core_s", "threads", "note"});
    double total = 0;
    unsigned widest = 1;  // the most threads a run of the work left gets
    for (auto& p : plan) {
      std::vector<std::string> row{std::to_string(p.plan.idx), p.id, p.action};
      for (auto& k : keys) row.push_back(p.plan.spec.at(k));
      row.push_back(p.predicted_core_s >= 0 ? fmt_num(p.predicted_core_s, 3) : "?");
      row.push_back(std::to_string(p.threads));
      row.push_back(p.note);
      if (p.predicted_core_s > 0 && p.action != "done" && p.action != "skip" && p.action != "running" && p.action != "held")
        total += p.predicted_core_s, widest = std::max(widest, p.threads);
      t.add(row);
    }
    std::cout << t.render("table");
    // wall: the core-seconds over the CPUs the jobs keep busy (locally at most the machine's)
    double cpus = double(o.jobs) * widest;
    if (engine == "local") cpus = std::min(cpus, double(std::max(1u, std::thread::hardware_concurrency())));
    spdlog::info("{} runs; predicted cost of the work left: {} core-s ({} with --jobs {}); database {}", plan.size(),
                 fmt_num(total, 3), fmt_num(total / cpus, 3) + " s wall", o.jobs, m.paths().db);
    return kOk;
  }
  m.db().set_campaign_executor(c.name, engine, eo.serialize());
  install_stop_handlers();
  return m.run();
}

// Brings a campaign's job states up to date from its batch system (no-op for local campaigns).
void refresh_jobs(const Globals& g, const char* argv0, Db& db, const std::string& name) {
  auto [engine, text] = db.campaign_executor(name);
  if (engine.empty() || engine == "local") return;
  CampaignSpec c = stored_spec(db, name);
  ExecutorOptions eo = ExecutorOptions::parse(text);
  eo.campaign = name;
  auto level = spdlog::get_level();
  spdlog::set_level(std::max(level, spdlog::level::warn));  // no solver-version chatter in status
  SubmitOptions o;
  try {
    o = make_opts(g, argv0, false);
  } catch (...) {
  }
  spdlog::set_level(level);
  Manager m(c, o, make_executor(engine, eo, c.root));
  m.refresh();
}

}  // namespace

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) must surface as a clear error from SQLite or the file write, not
  // as death by SIGXFSZ without a message (found by tests/reliability/campaign_faults.sh).
  signal(SIGXFSZ, SIG_IGN);
  auto logger = spdlog::stderr_color_mt("campaign");
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[campaign] %^%l%$: %v");

  CLI::App app{"campaign: runs, resumes and analyses slurry campaigns"};
  app.require_subcommand(1);
  Globals g;
  app.add_option("--runs-dir", g.runs_dir, "Where campaigns named without a spec file live (default runs)");
  app.add_option("--db", g.db, "Campaign database (default <root>/campaign.db)");
  app.add_option("--solver", g.solver, "slurry executable (default $SLURRY_BIN, ../solver/slurry next to campaign, PATH)");
  app.add_option("--solver-version", g.solver_version, "Solver version used in run ids (default: `slurry --version`)");
  app.add_option("--benchmarks", g.benchmarks, "Benchmark directory (default $SLURRY_BENCHMARKS or reports/benchmarks)");
  app.add_flag("-v,--verbose", g.verbose, "Debug logging");
  app.add_flag("-q,--quiet", g.quiet, "Warnings and errors only");

  std::string spec, camp, run_arg, where, format = "table", bench, out_dir, until, columns;
  int jobs = 1, lines = 0;
  bool dry = false, watch = false, failed = false, diverged = false, all_columns = false;
  std::vector<std::string> cancel_runs;
  double progress_every = 2.0;

  ExecFlags ef_submit, ef_resume, ef_retry;  // one per subcommand: CLI11 options are per subcommand
  CLI::Option* jobs_opt = nullptr;
  auto* submit = app.add_subcommand("submit", "Expand a campaign spec, record its runs and run what is not done");
  submit->add_option("spec", spec, "Campaign spec (YAML)")->required();
  jobs_opt = submit->add_option("-j,--jobs", jobs, "Runs in parallel (slurm: the array throttle %K)")->check(CLI::Range(1, 1024));
  add_executor_flags(submit, ef_submit);
  submit->add_flag("--dry-run", dry, "Print runs, ids, actions and predicted cost; run nothing");
  submit->add_option("--until-error", until, "Extend runs until the relative error of us is below this (e.g. 2%)");
  submit->add_option("--progress-every", progress_every, "Seconds between progress lines (0: none)");
  submit->add_option("--where", where,
                     "Run only the runs passing this filter on their spec keys or id, e.g. 'suspension.re_inf=1.85' "
                     "(the others wait, planned 'held')");

  auto* status = app.add_subcommand("status", "Runs by state with progress; exit 3 while any is unfinished or failed");
  status->add_option("campaign", camp, "Campaign name or spec (default: all under --runs-dir)");
  status->add_flag("--watch", watch, "Refresh every 2 s until all runs are finished");
  status->add_option("--format", format, "table|csv|json|md");

  auto* resume = app.add_subcommand("resume", "Run the campaign's unfinished runs again (interrupted ones resume)");
  resume->add_option("campaign", camp, "Campaign name or spec")->required();
  auto* resume_jobs = resume->add_option("-j,--jobs", jobs, "Runs in parallel (slurm: the array throttle %K)")->check(CLI::Range(1, 1024));
  add_executor_flags(resume, ef_resume);
  resume->add_option("--until-error", until, "As for submit");
  resume->add_option("--progress-every", progress_every, "Seconds between progress lines (0: none)");

  auto* retry = app.add_subcommand("retry", "Run failed (and, if asked, diverged) runs again");
  retry->add_option("campaign", camp, "Campaign name or spec")->required();
  retry->add_flag("--failed", failed, "Retry failed runs");
  retry->add_flag("--diverged", diverged, "Also retry diverged runs (after changing what made them diverge)");
  auto* retry_jobs = retry->add_option("-j,--jobs", jobs, "Runs in parallel (slurm: the array throttle %K)")->check(CLI::Range(1, 1024));
  add_executor_flags(retry, ef_retry);
  retry->add_option("--progress-every", progress_every, "Seconds between progress lines (0: none)");

  auto* cancel = app.add_subcommand("cancel", "Cancel pending/interrupted runs and stop running ones (restart kept)");
  cancel->add_option("campaign", camp, "Campaign name or spec")->required();
  cancel->add_option("--run", cancel_runs, "Only these runs (id or prefix)");

  auto* show = app.add_subcommand("show", "A run: spec, state, attempts, statistics, cost");
  show->add_option("run", run_arg, "Run id (or unique prefix)")->required();
  auto* logs = app.add_subcommand("logs", "Print a run's stderr.log");
  logs->add_option("run", run_arg, "Run id (or unique prefix)")->required();
  logs->add_option("-n,--lines", lines, "Only the last N lines");

  auto* results = app.add_subcommand("results", "One row per run: swept keys, observables (mean, err, n_eff), cost");
  results->add_option("campaign", camp, "Campaign name or spec")->required();
  results->add_option("--where", where, "Filter, e.g. 'numerics.d_over_dx=1 and status=done'");
  results->add_option("--format", format, "table (the few columns below; default), csv|json (every column), md");
  auto* columns_opt = results->add_option("--columns", columns, "Only these columns, by their stable names (e.g. run,us,us_err,tau_int_us)");
  results->add_flag("--all", all_columns, "Every column (the stable names of CSV/JSON)")->excludes(columns_opt);

  // compare, cost, calibrate: a campaign against a benchmark set, in a format.
  auto against_benchmark = [&](const char* name, const char* what, const char* bench_help) {
    auto* c = app.add_subcommand(name, what);
    c->add_option("campaign", camp, "Campaign name or spec")->required();
    c->add_option("--benchmark", bench, bench_help);
    c->add_option("--format", format, "table|csv|json|md");
    return c;
  };
  auto* compare = against_benchmark("compare", "Each run against the benchmark values matching its parameters", "Only this benchmark set");
  compare->add_option("--where", where, "Filter rows");
  auto* cost = against_benchmark("cost", "Core-seconds per d/u_inf against error, per setting, with the Pareto front",
                                 "Benchmark for the error column (default: a resolved set that matches, this project's own "
                                 "before paper_resolved; then eq. A3, then Garside & Al-Dibouni)");
  std::string weights, set_name;
  bool force = false;
  auto* calibrate_cmd = against_benchmark("calibrate", "Per d/Delta, the lambda/d closest to a benchmark set over slip and fluctuations, with its cost",
                                          "Benchmark set (default: this project's resolved set that matches, then paper_resolved)");
  calibrate_cmd->add_option("--weights", weights, "Observables of the norm and their weights (default us=1,ux=1,uyz=1,upx=1,upyz=1)");

  auto* benchmark_cmd = app.add_subcommand("benchmark", "Benchmark sets from a campaign's runs");
  benchmark_cmd->require_subcommand(1);
  auto* bexport = benchmark_cmd->add_subcommand("export", "Write the done runs' statistics as a benchmark set NAME.yaml");
  bexport->add_option("campaign", camp, "Campaign name or spec")->required();
  bexport->add_option("--name", set_name, "Name of the set (letters, digits, _ and -; the file is NAME.yaml)")->required();
  bexport->add_option("--out", out_dir, "Directory (default --benchmarks, else $SLURRY_BENCHMARKS or reports/benchmarks)");
  bexport->add_option("--where", where, "Only the runs passing this filter (the stable columns of `results`)");
  bexport->add_flag("--force", force, "Overwrite an existing NAME.yaml");
  bool include_not_steady = false;
  bexport->add_flag("--include-not-steady", include_not_steady,
                    "Also the runs that ended not steady; their entries carry the statistics' flags");

  auto* report = app.add_subcommand("report", "Markdown report with tables and PNG plots (gnuplot)");
  report->add_option("campaign", camp, "Campaign name or spec")->required();
  report->add_option("-o,--out", out_dir, "Output directory (default <root>/report)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? kOk : kUsage;
  }
  if (g.verbose) spdlog::set_level(spdlog::level::debug);
  if (g.quiet) spdlog::set_level(spdlog::level::warn);

  try {
    auto bench_dir = [&] { return g.benchmarks.empty() ? default_benchmark_dir() : g.benchmarks; };
    if (*submit) {
      CampaignSpec c = load_campaign(spec);
      SubmitOptions o = make_opts(g, argv[0], !dry);
      o.jobs = jobs;
      o.progress_every = progress_every;
      o.dry_run = dry;
      o.where = where;
      if (!until.empty()) o.until_error = parse_fraction(until);
      auto [engine, eo] = resolve_executor(ef_submit, g.db.empty() ? paths_for(c).db : g.db, c.name, jobs, jobs_opt->count() > 0);
      return do_submit(c, o, dry, engine, eo, ef_submit.wait);
    }
    if (*resume || *retry) {
      if (*retry && !failed && !diverged) throw UsageError("retry: say what to retry: --failed and/or --diverged");
      Located l = locate(g, camp);
      CampaignSpec c = [&] {
        Db db(l.db);
        return stored_spec(db, l.name);
      }();
      SubmitOptions o = make_opts(g, argv[0], true);
      o.jobs = jobs;
      o.retry_failed = failed;
      o.retry_diverged = diverged;
      o.progress_every = progress_every;
      if (!until.empty()) o.until_error = parse_fraction(until);
      const bool jg = (*resume ? resume_jobs : retry_jobs)->count() > 0;
      const ExecFlags& ef = *resume ? ef_resume : ef_retry;
      auto [engine, eo] = resolve_executor(ef, l.db, c.name, jobs, jg);
      return do_submit(c, o, false, engine, eo, ef.wait);
    }
    if (*status) {
      std::vector<std::pair<std::string, std::string>> targets;  // db, name
      if (!camp.empty()) {
        Located l = locate(g, camp);
        targets.push_back({l.db, l.name});
      } else {
        for (auto& d : all_dbs(g)) {
          Db db(d);
          for (auto& n : db.campaigns()) targets.push_back({d, n});
        }
        if (targets.empty()) throw UsageError("no campaigns under " + g.runs_dir);
      }
      while (true) {
        int unfinished = 0;
        std::string out;
        for (auto& [d, n] : targets) {
          Db db(d);
          for (auto& o : db.recover_orphans()) spdlog::warn("run {}: its manager is gone; now interrupted (resumable)", o);
          try {
            refresh_jobs(g, argv[0], db, n);
          } catch (const std::exception& e) {
            spdlog::warn("campaign {}: job states not refreshed: {}", n, e.what());
          }
          auto v = load_views(db, n);
          int here = 0;
          for (auto& r : v)
            if (r.row.state != "done" && r.row.state != "not_steady") ++here;
          unfinished += here;
          if (format == "table" || format == "md") out += fmt::format("# campaign {}: {}\n", n, state_counts(v));
          Table st = status_table(v);
          if (format == "table") st = terminal_names(drop_empty_columns(st, {"job", "job_state", "steps_per_s", "eta_s", "reason"}));
          out += st.render(format);
          if (format == "table") out += status_hint(n, v) + "\n";
        }
        if (watch && ::isatty(1)) std::cout << "\033[H\033[2J";
        std::cout << out << std::flush;
        if (!watch || unfinished == 0) return unfinished ? kRunsFailed : kOk;
        bool anything_running = false;
        for (auto& [d, n] : targets) {
          Db db(d);
          for (auto& r : db.runs(n)) anything_running |= r.state == "running";
        }
        if (!anything_running) return kRunsFailed;  // nothing will change by waiting
        std::this_thread::sleep_for(std::chrono::seconds(2));
      }
    }
    if (*cancel) {
      Located l = locate(g, camp);
      Db db(l.db);
      db.recover_orphans();
      int n = 0;
      std::unique_ptr<Executor> engine;  // the batch system holding the campaign's jobs, if any
      if (auto [name, text] = db.campaign_executor(l.name); !name.empty() && name != "local") {
        ExecutorOptions eo = ExecutorOptions::parse(text);
        eo.campaign = l.name;
        engine = make_executor(name, eo, stored_spec(db, l.name).root);
      }
      for (auto& r : db.runs(l.name)) {
        if (!cancel_runs.empty() &&
            std::none_of(cancel_runs.begin(), cancel_runs.end(), [&](const std::string& p) { return r.id.starts_with(p); }))
          continue;
        if (r.state == "pending" || r.state == "interrupted") {
          db.set_state(r.id, "cancelled", "cancelled by user");
          ++n;
        } else if (r.state == "running" && !r.job_id.empty() && r.executor != "local") {
          if (!engine || engine->name() != r.executor)
            throw UsageError(fmt::format("run {} is in {} job {}, but the campaign's executor is not {}", r.id, r.executor, r.job_id, r.executor));
          engine->cancel({r.id, 0, r.job_id});  // scancel: the solver gets SIGTERM and writes a restart file
          db.set_state(r.id, "cancelled", "cancelled by user");
          db.set_job_state(r.id, "CANCELLING");
          spdlog::info("run {}: {} job {} cancelled", r.id, r.executor, r.job_id);
          ++n;
        } else if (r.state == "running") {
          db.set_state(r.id, "cancelled", "cancelled by user");
          if (r.lease_host == hostname() && r.solver_pid > 0) ::kill(static_cast<pid_t>(r.solver_pid), SIGTERM);
          else spdlog::warn("run {} runs on {}: its manager stops it at the next heartbeat", r.id, r.lease_host);
          ++n;
        }
      }
      spdlog::info("{} run(s) cancelled", n);
      return kOk;
    }
    if (*show || *logs) {
      std::optional<RunRow> found;
      std::string found_db;
      for (auto& d : all_dbs(g)) {
        Db db(d);
        if (auto r = db.run(run_arg)) {
          if (found) throw UsageError("run prefix '" + run_arg + "' is ambiguous");
          found = r, found_db = d;
        }
      }
      if (!found) throw UsageError("no run '" + run_arg + "' under " + (g.db.empty() ? g.runs_dir : g.db));
      if (*logs) {
        std::string path = (fs::path(found->dir) / "stderr.log").string();
        if (!fs::exists(path)) throw UsageError("run " + found->id + " has no stderr.log yet");
        std::cout << (lines > 0 ? tail_file(path, lines) : read_file(path));
        return kOk;
      }
      Db db(found_db);
      auto& r = *found;
      std::cout << fmt::format("run:       {}\ncampaign:  {}\nstate:     {}\nreason:    {}\ndir:       {}\nparams:    {}\nsolver:    {}\n",
                               r.id, r.campaign, r.state, r.reason, r.dir, r.params, r.solver_version);
      if (r.state == "running" && r.job_id.empty()) std::cout << fmt::format("lease:     pid {} on {}, solver pid {}\n", r.lease_pid, r.lease_host, r.solver_pid);
      if (!r.job_id.empty()) std::cout << fmt::format("job:       {} {} ({})\n", r.executor, r.job_id, r.job_state);
      if (r.duration_override) std::cout << fmt::format("run.duration extended to {}\n", *r.duration_override);
      std::cout << "\n## spec\n" << r.spec << "\n## attempts\n";
      Table at;
      at.columns = {"n", "command", "start", "wall_s", "host", "pid", "job", "exit_code", "outcome", "reason"};
      for (auto& a : db.attempts(r.id))
        at.add({std::to_string(a.n), a.command, fmt::format("{:.0f}", a.start_time), a.wall_s ? fmt_num(*a.wall_s) : "",
                a.host, std::to_string(a.pid), a.job_id.empty() ? a.executor : a.executor + " " + a.job_id,
                a.exit_code ? std::to_string(*a.exit_code) : "", a.outcome, a.reason});
      std::cout << at.render("table");
      auto atts = db.attempts(r.id);
      if (!atts.empty() && !atts.back().stderr_tail.empty() && r.state != "done")
        std::cout << "\n## last lines of stderr (attempt " << atts.back().n << ")\n" << atts.back().stderr_tail;
      std::cout << "\n## statistics\n";
      Table st;
      st.columns = {"observable", "mean", "err", "err_batch", "tau_int", "window_start", "n_samples", "n_eff", "flags"};
      for (auto& s : db.statistics(r.id))
        st.add({s.observable, fmt_num(s.mean, 6), fmt_num(s.err), fmt_num(s.err_batch), fmt_num(s.tau_int),
                fmt_num(s.window_start), std::to_string(s.n_samples), fmt_num(s.n_eff), s.flags});
      std::cout << st.render("table");
      if (auto c = db.cost(r.id))
        std::cout << fmt::format("\n## cost\ncore_seconds {}  wall_s {}  cell_updates {}  peak_rss_bytes {}  simulated {} d/u_inf  attempts {}\n",
                                 fmt_num(c->core_seconds), fmt_num(c->wall_s), fmt_num(c->cell_updates),
                                 fmt_num(c->peak_rss_bytes), fmt_num(c->simulated), c->attempts);
      return kOk;
    }
    if (*results || *compare || *cost || *report || *calibrate_cmd || *bexport) {
      Located l = locate(g, camp);
      Db db(l.db);
      auto v = load_views(db, l.name);
      if (*bexport) {
        ExportOptions eo;
        eo.name = set_name;
        eo.campaign = l.name;
        eo.where = where;
        eo.base_dir = fs::current_path().string();
        eo.include_not_steady = include_not_steady;
        auto info = db.campaign_info(l.name);  // [0]: the spec file as submitted
        eo.command = "campaign submit " + submit_path(l.spec ? l.spec->path : info ? (*info)[0] : l.name + ".yaml");
        const std::string path = write_benchmark(out_dir.empty() ? bench_dir() : out_dir, set_name,
                                                 export_benchmark(filter_views(v, where), eo), force);
        spdlog::info("wrote {} (benchmark set '{}'; `campaign compare {} --benchmark {}`)", path, set_name, l.name, set_name);
        return kOk;
      }
      if (*results) {
        Table full = filter_rows(results_table(v), where);
        if (!columns.empty()) std::cout << select_columns(full, columns).render(format);
        else if (all_columns || format == "csv" || format == "json") std::cout << full.render(format);
        else std::cout << results_view(full, v).render(format) << (format == "table" ? "\n" + results_legend(full.col("power_number") >= 0) : "");
        return kOk;
      }
      auto b = load_benchmarks(bench_dir());
      const auto keys = swept_keys(v);
      if (*compare) {
        Table full = filter_rows(compare_table(v, b, bench), where);
        if (format != "table") std::cout << full.render(format);
        else std::cout << compare_headline(full) << "\n" << compare_view(full, keys).render("table")
                       << "\nvalue, reference: / u_inf (dimensionless) ± one standard error; dev_%: (value - reference) / reference\n"
                          "in %; z: the deviation over the combined error. Source and every column: --format md|csv|json.\n";
        return kOk;
      }
      if (*calibrate_cmd) {
        Calibration c = calibrate(v, b, bench, weights.empty() ? default_weights() : parse_weights(weights));
        if (format != "table") std::cout << c.table.render(format);
        else std::cout << calibrate_headline(c) << "\n" << calibrate_view(c).render("table") << "\n" << calibrate_legend();
        return kOk;
      }
      if (*cost) {
        Table full = cost_table(v, b, bench);
        if (format != "table") std::cout << full.render(format);
        else std::cout << cost_headline(full) << "\n" << cost_view(full).render("table")
                       << "\ncore_s per d/u_inf: CPU core-seconds per unit of simulated time; us / u_inf ± one standard error.\n"
                          "err_%: against the benchmark named; vs_finest_%: against the finest resolution of the same other keys;\n"
                          "pareto: no other setting is both cheaper and more accurate. Every column: --format md|csv|json.\n";
        return kOk;
      }
      if (out_dir.empty()) out_dir = (fs::path(l.db).parent_path() / "report").string();
      std::cout << write_report(l.name, v, b, out_dir) << "\n";
      return kOk;
    }
  } catch (const SpecError& e) {
    spdlog::error("{}", e.what());
    return kBadSpec;
  } catch (const UsageError& e) {
    spdlog::error("{}", e.what());
    return kUsage;
  } catch (const DbBusy& e) {
    spdlog::error("database busy: {}", e.what());
    return kDbBusy;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return kInternal;
  }
  return kUsage;
}
