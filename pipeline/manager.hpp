// The campaign manager: records a campaign's runs in its database, decides per run what to do
// (new / done / resume / retry / extend), runs them through an Executor with leases, ingests the
// results (statistics, cost) and shows aggregated progress.
#pragma once
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "campaign_spec.hpp"
#include "database.hpp"
#include "executor.hpp"
#include "progress_view.hpp"
#include "series.hpp"
#include "statistics.hpp"

namespace slurry::pipe {

struct SubmitOptions {
  int jobs = 1;
  bool dry_run = false;
  std::optional<double> until_error;  // target relative error of us
  bool retry_failed = false, retry_diverged = false;
  std::string solver;          // solver executable (resolved)
  std::string solver_version;  // used in run ids
  double progress_every = 2.0; // s
  int max_extensions = 4;
  // With a detached executor (a batch system): stay, follow the jobs and resubmit interrupted runs
  // until every run is finished (true), or return once everything is submitted (false).
  bool wait = true;
  int max_resubmits = 50;  // per run and submit, for runs a batch system keeps interrupting
  std::string db_path;     // --db: the database elsewhere than <root>/campaign.db
  // --where: only the runs whose spec keys (or id) pass this filter (queries.hpp filter_rows) run; the
  // others are planned "held" and keep their state, so a later submit runs them
  std::string where;
};

// The solver: --solver, $SLURRY_BIN, next to the campaign binary (../solver/slurry), PATH.
std::string find_solver(const std::string& option, const std::string& argv0);
// First line of `solver --version`, or "slurry-<project version>" if the solver has no such flag.
std::string solver_version(const std::string& solver);
// Asks `slurry info` whether the solver accepts every run of the campaign (derived-parameter limits
// the schema cannot express: tau, contact overlap, lubrication damping, box size). Throws SpecError
// naming each refused run and the solver's message, before anything is recorded.
void check_runs_with_solver(const std::string& solver, const std::vector<RunPlan>& runs,
                            const std::vector<std::string>& swept_keys);

struct CampaignPaths {
  std::string root, db;
};
CampaignPaths paths_for(const CampaignSpec& c);

// Observables analysed from series.csv (plus derived uyz, upyz).
const std::vector<std::string>& observables();
// The stirred tank's (scene: stirred_tank): power number and the suspension's bed observables.
const std::vector<std::string>& tank_observables();
// The observable whose statistics decide whether a run is steady and whether --until-error extends
// it: us for the periodic box, the power number for the tank.
inline bool is_key_observable(const std::string& o) { return o == "us" || o == "power_number"; }
// Statistics of one run directory's series with a common window (detected on us, ux, upx).
std::vector<StatRow> analyse_run(const std::string& run_id, const std::string& dir, double min_n_eff = 20.0);

struct PlannedRun {
  RunPlan plan;
  std::string id, dir, action, note;
  std::string state;  // database state when planned
  double predicted_core_s = -1;
  unsigned threads = 1;  // threads it gets (Manager::threads_for); a finished run: those it ran on
};

class Manager {
 public:
  Manager(const CampaignSpec& spec, SubmitOptions opts, std::unique_ptr<Executor> exec = nullptr);
  // Records the campaign, recovers orphans and plans each run.
  std::vector<PlannedRun> plan();
  // Runs everything actionable; returns the campaign exit code.
  int run();
  // Detached executors: records the end of jobs that ended and the engine state of the others,
  // without planning or submitting anything (campaign status). Returns the number of jobs ended.
  int refresh();
  Db& db() { return *db_; }
  const CampaignPaths& paths() const { return paths_; }

 private:
  struct Active {
    std::string run_id, dir, command;
    long long attempt_id = 0, pid = 0;
    int n_extend = 0;
    std::string job_id;
    std::string restart_at_start = "?";  // newest restart file when it was submitted ("?" unknown)
    int n_resubmit = 0;
  };
  struct Prepared {
    Job job;
    Active active;
  };
  CampaignSpec spec_;
  SubmitOptions opts_;
  CampaignPaths paths_;
  std::unique_ptr<Db> db_;
  std::unique_ptr<Executor> exec_;
  std::vector<PlannedRun> planned_;
  std::vector<Active> active_;
  std::string host_;
  long long pid_;
  double started_ = 0;        // when run() began (unix s)
  bool live_on_ = false;      // stderr is a terminal: the progress block is redrawn in place
  LiveBlock live_{stderr};
  std::string live_text_;     // the block's text, refreshed every --progress-every s

  // Claims a run and prepares its attempt (input, command); nullopt if it is not to run now.
  std::optional<Prepared> prepare(const PlannedRun& p, int n_extend, int n_resubmit);
  // Hands prepared attempts to the executor and records them.
  void launch(std::vector<Prepared>& batch);
  // Follows the open jobs of a detached executor (submitted by this or an earlier manager).
  void collect();
  // Records a job's end; returns true if the run should be queued again (extension, or a batch
  // system interrupted it after progress), with the Active it had.
  bool handle(const JobResult& r, Active& a);
  std::optional<double> extended_duration(const std::string& id, const StatRow& us, double t_end, std::string& why);
  // Returns true if the run should be queued again (extension).
  bool finish(const JobResult& r, Active a);
  void print_progress(std::size_t queued, bool final_line);
  // Core-seconds of run p on `threads` threads (the cost model); -1 if `slurry info` cannot say.
  double predict(const PlannedRun& p, unsigned threads);
  // Threads a run gets: its run.threads, or with run.threads: 0 (executor_threads) the executor's
  // share per run.
  unsigned threads_for(const PlannedRun& p) const;
  static bool executor_threads(const PlannedRun& p) { return p.plan.spec.at("run.threads") == "0"; }
  void hold_unselected();  // submit --where
};

// Sends stop requests to a running manager's loop (signal handler side).
void install_stop_handlers();
bool stop_requested();

}  // namespace slurry::pipe
