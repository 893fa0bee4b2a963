// The campaign database (SQLite, schema and migrations in schemas/db_schema.sql): WAL mode, busy
// timeout, short IMMEDIATE transactions, leases (pid + host + time) so that two managers never run
// the same run, and orphan detection.
#pragma once
#include <functional>
#include <tuple>
#include <optional>
#include <string>
#include <variant>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace slurry::pipe {

using DbValue = std::variant<std::nullptr_t, long long, double, std::string>;

struct RunRow {
  std::string id, campaign, spec, canonical, params, solver_version, dir, state, reason;
  long long idx = 0;
  long long lease_pid = 0, solver_pid = 0;
  std::string lease_host;
  double lease_time = 0;
  std::optional<double> duration_override;
  std::string executor, job_id, job_state;  // engine, its job id and state (empty for none)
};

struct AttemptRow {
  long long id = 0, n = 0, manager_pid = 0, pid = 0;
  std::string run_id, command, argv, host, outcome, reason, stderr_tail, executor, job_id;
  double start_time = 0;
  std::optional<double> end_time, core_seconds, wall_s, cell_updates, peak_rss_bytes;
  std::optional<long long> exit_code;
};

struct StatRow {
  std::string run_id, observable, flags;
  double mean = 0, err = 0, err_batch = 0, tau_int = 0, window_start = 0, n_eff = 0;
  long long window_index = 0, n_samples = 0;
};

struct CostRow {
  std::string run_id;
  double core_seconds = 0, wall_s = 0, cell_updates = 0, peak_rss_bytes = 0, simulated = 0;
  long long attempts = 0;
};

class Db {
 public:
  // Opens (creating if needed) and migrates to the newest schema version.
  explicit Db(const std::string& path, int busy_timeout_ms = 15000);
  ~Db();
  Db(const Db&) = delete;
  Db& operator=(const Db&) = delete;

  int schema_version();
  static int latest_schema_version();

  // Runs fn inside BEGIN IMMEDIATE ... COMMIT (rolled back on exception). Throws DbBusy.
  void transaction(const std::function<void()>& fn);
  void exec(const std::string& sql, const std::vector<DbValue>& args = {});
  // Rows as vectors of values.
  std::vector<std::vector<DbValue>> query(const std::string& sql, const std::vector<DbValue>& args = {});
  long long changes();
  long long last_insert_id();

  // Campaigns and runs.
  void upsert_campaign(const std::string& name, const std::string& spec_path, const std::string& text,
                       const std::string& root);
  std::optional<std::vector<std::string>> campaign_info(const std::string& name);  // spec_path, text, root
  std::vector<std::string> campaigns();
  // Engine of the campaign's last submit and its flags (ExecutorOptions::serialize); "" if none.
  void set_campaign_executor(const std::string& name, const std::string& executor, const std::string& options);
  std::pair<std::string, std::string> campaign_executor(const std::string& name);
  // Inserts a pending run unless the id exists; returns true if inserted.
  bool insert_run(const RunRow& r);
  std::optional<RunRow> run(const std::string& id_or_prefix);
  std::vector<RunRow> runs(const std::string& campaign);
  void set_state(const std::string& id, const std::string& state, const std::string& reason);
  void set_duration_override(const std::string& id, std::optional<double> d);

  // Atomically takes the lease of a run whose state is in `from`: state -> running.
  bool claim(const std::string& id, const std::vector<std::string>& from, long long pid, const std::string& host);
  void heartbeat(long long pid, const std::string& host);
  void set_solver_pid(const std::string& id, long long pid);
  // A detached engine (batch system) now holds the run: the manager's lease is released, the run
  // stays `running` with the engine's job id until a manager collects the job's result.
  void hand_over(const std::string& id, const std::string& executor, const std::string& job_id);
  void set_job(const std::string& id, const std::string& executor, const std::string& job_id);
  void set_job_state(const std::string& id, const std::string& job_state);
  // Runs whose current attempt is an open job of `executor`: (run id, job id, dir).
  std::vector<std::tuple<std::string, std::string, std::string>> open_jobs(const std::string& campaign,
                                                                           const std::string& executor);
  // Takes the right to record the end of job `job_id` of run `id` (one manager only). False if
  // another process has it or the job is no longer the run's current one.
  bool take_job_result(const std::string& id, const std::string& job_id, long long pid, const std::string& host);
  // Releases a lease held by (pid, host) and sets the state.
  void release(const std::string& id, const std::string& state, const std::string& reason);
  // Runs in state running whose manager is gone (pid dead on this host, or lease older than
  // stale_s elsewhere) become interrupted; their open attempts are closed. Returns the ids.
  std::vector<std::string> recover_orphans(double stale_s = 120.0);

  // Attempts.
  long long start_attempt(const AttemptRow& a);
  void finish_attempt(const AttemptRow& a);
  std::vector<AttemptRow> attempts(const std::string& run_id);

  void store_statistics(const std::vector<StatRow>& rows);
  std::vector<StatRow> statistics(const std::string& run_id);
  void store_cost(const CostRow& c);
  std::optional<CostRow> cost(const std::string& run_id);

 private:
  sqlite3* db_ = nullptr;
  std::string path_;
  void migrate();
};

}  // namespace slurry::pipe
