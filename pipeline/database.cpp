#include "database.hpp"

#include <signal.h>
#include <sqlite3.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <regex>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "embedded_schemas.hpp"
#include "util.hpp"

namespace slurry::pipe {

namespace {

struct Migration {
  int version;
  std::string sql;
};

std::vector<Migration> migrations() {
  std::vector<Migration> out;
  std::string text = schema::kDbSchema;
  std::regex head(R"(^-- migration (\d+):.*$)", std::regex::multiline);
  std::vector<std::pair<int, std::size_t>> marks;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), head); it != std::sregex_iterator(); ++it)
    marks.push_back({std::stoi((*it)[1]), static_cast<std::size_t>(it->position())});
  for (std::size_t i = 0; i < marks.size(); ++i) {
    std::size_t end = i + 1 < marks.size() ? marks[i + 1].second : text.size();
    out.push_back({marks[i].first, text.substr(marks[i].second, end - marks[i].second)});
  }
  return out;
}

[[noreturn]] void fail(sqlite3* db, int rc, const std::string& what) {
  std::string msg = fmt::format("sqlite: {}: {}", what, db ? sqlite3_errmsg(db) : sqlite3_errstr(rc));
  if (rc == SQLITE_BUSY || rc == SQLITE_LOCKED) throw DbBusy(msg);
  throw std::runtime_error(msg);
}

class Stmt {
 public:
  Stmt(sqlite3* db, const std::string& sql) : db_(db) {
    int rc = sqlite3_prepare_v2(db, sql.c_str(), -1, &s_, nullptr);
    if (rc != SQLITE_OK) fail(db, rc, "prepare " + sql);
  }
  ~Stmt() { sqlite3_finalize(s_); }
  void bind(const std::vector<DbValue>& args) {
    for (std::size_t i = 0; i < args.size(); ++i) {
      int k = static_cast<int>(i + 1);
      std::visit(
          [&](auto&& v) {
            using T = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<T, std::nullptr_t>) sqlite3_bind_null(s_, k);
            else if constexpr (std::is_same_v<T, long long>) sqlite3_bind_int64(s_, k, v);
            else if constexpr (std::is_same_v<T, double>) sqlite3_bind_double(s_, k, v);
            else sqlite3_bind_text(s_, k, v.c_str(), static_cast<int>(v.size()), SQLITE_TRANSIENT);
          },
          args[i]);
    }
  }
  bool step() {
    int rc = sqlite3_step(s_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(db_, rc, "step");
  }
  DbValue col(int i) {
    switch (sqlite3_column_type(s_, i)) {
      case SQLITE_INTEGER: return static_cast<long long>(sqlite3_column_int64(s_, i));
      case SQLITE_FLOAT: return sqlite3_column_double(s_, i);
      case SQLITE_NULL: return nullptr;
      default: return std::string(reinterpret_cast<const char*>(sqlite3_column_text(s_, i)));
    }
  }
  int ncols() { return sqlite3_column_count(s_); }

 private:
  sqlite3* db_;
  sqlite3_stmt* s_ = nullptr;
};

std::string S(const DbValue& v) {
  if (auto* s = std::get_if<std::string>(&v)) return *s;
  if (auto* i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (auto* d = std::get_if<double>(&v)) return fmt::format("{}", *d);
  return "";
}
long long I(const DbValue& v) {
  if (auto* i = std::get_if<long long>(&v)) return *i;
  if (auto* d = std::get_if<double>(&v)) return static_cast<long long>(*d);
  return 0;
}
double D(const DbValue& v) {
  if (auto* d = std::get_if<double>(&v)) return *d;
  if (auto* i = std::get_if<long long>(&v)) return static_cast<double>(*i);
  return NAN;
}
std::optional<double> OD(const DbValue& v) {
  if (std::holds_alternative<std::nullptr_t>(v)) return std::nullopt;
  return D(v);
}
DbValue V(std::optional<double> d) { return d ? DbValue(*d) : DbValue(nullptr); }

const char* kRunCols =
    "id, campaign, idx, spec, canonical, params, solver_version, dir, state, coalesce(reason,''), "
    "coalesce(lease_pid,0), coalesce(lease_host,''), coalesce(lease_time,0), coalesce(solver_pid,0), "
    "duration_override, coalesce(executor,''), coalesce(job_id,''), coalesce(job_state,'')";

RunRow to_run(const std::vector<DbValue>& r) {
  RunRow x;
  x.id = S(r[0]);
  x.campaign = S(r[1]);
  x.idx = I(r[2]);
  x.spec = S(r[3]);
  x.canonical = S(r[4]);
  x.params = S(r[5]);
  x.solver_version = S(r[6]);
  x.dir = S(r[7]);
  x.state = S(r[8]);
  x.reason = S(r[9]);
  x.lease_pid = I(r[10]);
  x.lease_host = S(r[11]);
  x.lease_time = D(r[12]);
  x.solver_pid = I(r[13]);
  x.duration_override = OD(r[14]);
  x.executor = S(r[15]);
  x.job_id = S(r[16]);
  x.job_state = S(r[17]);
  return x;
}

}  // namespace

Db::Db(const std::string& path, int busy_timeout_ms) : path_(path) {
  int rc = sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
  if (rc != SQLITE_OK) {
    std::string m = db_ ? sqlite3_errmsg(db_) : sqlite3_errstr(rc);
    sqlite3_close(db_);
    db_ = nullptr;
    throw std::runtime_error("cannot open database " + path + ": " + m);
  }
  sqlite3_busy_timeout(db_, busy_timeout_ms);
  exec("PRAGMA journal_mode=WAL");
  exec("PRAGMA synchronous=NORMAL");
  exec("PRAGMA foreign_keys=ON");
  migrate();
}

Db::~Db() {
  if (db_) sqlite3_close(db_);
}

int Db::latest_schema_version() {
  int v = 0;
  for (auto& m : migrations()) v = std::max(v, m.version);
  return v;
}

int Db::schema_version() {
  auto r = query("PRAGMA user_version");
  return r.empty() ? 0 : static_cast<int>(I(r[0][0]));
}

void Db::migrate() {
  if (schema_version() >= latest_schema_version()) return;
  transaction([&] {
    int cur = schema_version();  // re-read under the write lock: another process may have migrated
    for (auto& m : migrations()) {
      if (m.version <= cur) continue;
      char* err = nullptr;
      int rc = sqlite3_exec(db_, m.sql.c_str(), nullptr, nullptr, &err);
      if (rc != SQLITE_OK) {
        std::string e = err ? err : "";
        sqlite3_free(err);
        throw std::runtime_error(fmt::format("database migration {} failed: {}", m.version, e));
      }
      exec("INSERT INTO schema_version(version, applied_at) VALUES (?, ?)", {(long long)m.version, now_iso()});
      exec(fmt::format("PRAGMA user_version={}", m.version));
    }
  });
}

void Db::transaction(const std::function<void()>& fn) {
  exec("BEGIN IMMEDIATE");
  try {
    fn();
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  exec("COMMIT");
}

void Db::exec(const std::string& sql, const std::vector<DbValue>& args) {
  Stmt s(db_, sql);
  s.bind(args);
  while (s.step()) {
  }
}

std::vector<std::vector<DbValue>> Db::query(const std::string& sql, const std::vector<DbValue>& args) {
  Stmt s(db_, sql);
  s.bind(args);
  std::vector<std::vector<DbValue>> out;
  while (s.step()) {
    std::vector<DbValue> row;
    for (int i = 0; i < s.ncols(); ++i) row.push_back(s.col(i));
    out.push_back(std::move(row));
  }
  return out;
}

long long Db::changes() { return sqlite3_changes(db_); }
long long Db::last_insert_id() { return sqlite3_last_insert_rowid(db_); }

void Db::upsert_campaign(const std::string& name, const std::string& spec_path, const std::string& text,
                         const std::string& root) {
  exec("INSERT INTO campaigns(name, spec_path, spec_text, root, created_at, updated_at) VALUES (?,?,?,?,?,?) "
       "ON CONFLICT(name) DO UPDATE SET spec_path=excluded.spec_path, spec_text=excluded.spec_text, "
       "root=excluded.root, updated_at=excluded.updated_at",
       {name, spec_path, text, root, now_iso(), now_iso()});
}

std::optional<std::vector<std::string>> Db::campaign_info(const std::string& name) {
  auto r = query("SELECT spec_path, spec_text, root FROM campaigns WHERE name=?", {name});
  if (r.empty()) return std::nullopt;
  return std::vector<std::string>{S(r[0][0]), S(r[0][1]), S(r[0][2])};
}

void Db::set_campaign_executor(const std::string& name, const std::string& executor, const std::string& options) {
  exec("UPDATE campaigns SET executor=?, executor_options=? WHERE name=?", {executor, options, name});
}

std::pair<std::string, std::string> Db::campaign_executor(const std::string& name) {
  auto r = query("SELECT coalesce(executor,''), coalesce(executor_options,'') FROM campaigns WHERE name=?", {name});
  if (r.empty()) return {"", ""};
  return {S(r[0][0]), S(r[0][1])};
}

std::vector<std::string> Db::campaigns() {
  std::vector<std::string> out;
  for (auto& r : query("SELECT name FROM campaigns ORDER BY name")) out.push_back(S(r[0]));
  return out;
}

bool Db::insert_run(const RunRow& r) {
  exec("INSERT OR IGNORE INTO runs(id, campaign, idx, spec, canonical, params, solver_version, dir, state, "
       "created_at, updated_at) VALUES (?,?,?,?,?,?,?,?,'pending',?,?)",
       {r.id, r.campaign, r.idx, r.spec, r.canonical, r.params, r.solver_version, r.dir, now_iso(), now_iso()});
  return changes() == 1;
}

std::optional<RunRow> Db::run(const std::string& id_or_prefix) {
  auto r = query(fmt::format("SELECT {} FROM runs WHERE id LIKE ? ORDER BY id LIMIT 2", kRunCols),
                 {id_or_prefix + "%"});
  if (r.size() != 1) return std::nullopt;
  return to_run(r[0]);
}

std::vector<RunRow> Db::runs(const std::string& campaign) {
  std::vector<RunRow> out;
  for (auto& r : query(fmt::format("SELECT {} FROM runs WHERE campaign=? ORDER BY idx, id", kRunCols), {campaign}))
    out.push_back(to_run(r));
  return out;
}

void Db::set_state(const std::string& id, const std::string& state, const std::string& reason) {
  exec("UPDATE runs SET state=?, reason=?, updated_at=? WHERE id=?", {state, reason, now_iso(), id});
}

void Db::set_duration_override(const std::string& id, std::optional<double> d) {
  exec("UPDATE runs SET duration_override=? WHERE id=?", {V(d), id});
}

bool Db::claim(const std::string& id, const std::vector<std::string>& from, long long pid, const std::string& host) {
  std::string in;
  std::vector<DbValue> args{pid, host, now_unix(), now_iso(), id};
  for (auto& s : from) {
    in += in.empty() ? "?" : ",?";
    args.push_back(s);
  }
  bool ok = false;
  transaction([&] {
    exec(fmt::format("UPDATE runs SET state='running', lease_pid=?, lease_host=?, lease_time=?, solver_pid=NULL, "
                     "executor=NULL, job_id=NULL, job_state=NULL, updated_at=? WHERE id=? AND state IN ({})",
                     in),
         args);
    ok = changes() == 1;
  });
  return ok;
}

void Db::heartbeat(long long pid, const std::string& host) {
  exec("UPDATE runs SET lease_time=? WHERE state='running' AND lease_pid=? AND lease_host=?", {now_unix(), pid, host});
}

void Db::set_solver_pid(const std::string& id, long long pid) {
  exec("UPDATE runs SET solver_pid=? WHERE id=?", {pid, id});
}

void Db::hand_over(const std::string& id, const std::string& executor, const std::string& job_id) {
  exec("UPDATE runs SET executor=?, job_id=?, job_state='PENDING', lease_pid=NULL, lease_host=NULL, lease_time=NULL, "
       "updated_at=? WHERE id=?",
       {executor, job_id, now_iso(), id});
}

void Db::set_job(const std::string& id, const std::string& executor, const std::string& job_id) {
  exec("UPDATE runs SET executor=?, job_id=? WHERE id=?",
       {executor, job_id.empty() ? DbValue(nullptr) : DbValue(job_id), id});
}

void Db::set_job_state(const std::string& id, const std::string& job_state) {
  exec("UPDATE runs SET job_state=? WHERE id=?", {job_state, id});
}

std::vector<std::tuple<std::string, std::string, std::string>> Db::open_jobs(const std::string& campaign,
                                                                             const std::string& executor) {
  std::vector<std::tuple<std::string, std::string, std::string>> out;
  for (auto& r : query("SELECT r.id, r.job_id, r.dir FROM runs r JOIN attempts a ON a.run_id = r.id AND a.job_id = r.job_id "
                       "WHERE r.campaign=? AND r.executor=? AND a.end_time IS NULL AND r.state IN ('running','cancelled') "
                       "ORDER BY r.idx",
                       {campaign, executor}))
    out.push_back({S(r[0]), S(r[1]), S(r[2])});
  return out;
}

bool Db::take_job_result(const std::string& id, const std::string& job_id, long long pid, const std::string& host) {
  bool ok = false;
  transaction([&] {
    auto r = query("SELECT coalesce(job_state,'') FROM runs WHERE id=? AND job_id=? AND state IN ('running','cancelled') "
                   "AND EXISTS (SELECT 1 FROM attempts a WHERE a.run_id=runs.id AND a.job_id=runs.job_id AND a.end_time IS NULL)",
                   {id, job_id});
    if (r.empty()) return;
    // "collecting <host> <pid>": another manager is recording this job's end, unless it died
    auto f = split(S(r[0][0]), ' ');
    if (f.size() == 3 && f[0] == "collecting" && !(f[1] == host && (std::stoll(f[2]) == pid || !pid_alive(std::stoll(f[2])))))
      return;
    exec("UPDATE runs SET job_state=? WHERE id=?", {fmt::format("collecting {} {}", host, pid), id});
    ok = true;
  });
  return ok;
}

void Db::release(const std::string& id, const std::string& state, const std::string& reason) {
  exec("UPDATE runs SET state=?, reason=?, lease_pid=NULL, lease_host=NULL, lease_time=NULL, solver_pid=NULL, "
       "updated_at=? WHERE id=?",
       {state, reason, now_iso(), id});
}

namespace {
// True if pid is alive and its command line mentions `needle` (guards against pid reuse).
bool solver_alive(long long pid, const std::string& needle) {
  if (!pid_alive(pid)) return false;
  std::string cmd;
  try {
    cmd = read_file(fmt::format("/proc/{}/cmdline", pid));
  } catch (...) {
    return false;
  }
  return cmd.find(needle) != std::string::npos;
}
}  // namespace

std::vector<std::string> Db::recover_orphans(double stale_s) {
  const std::string host = hostname();
  std::vector<std::string> out;
  // Runs held by a batch system (a job id) belong to no manager: their jobs are collected instead.
  auto rows = query(fmt::format("SELECT {} FROM runs WHERE state='running' AND coalesce(job_id,'')=''", kRunCols));
  for (auto& row : rows) {
    RunRow r = to_run(row);
    bool orphan = false;
    std::string why;
    if (r.lease_host == host) {
      if (!pid_alive(r.lease_pid)) orphan = true, why = fmt::format("manager pid {} on {} is gone", r.lease_pid, host);
    } else if (now_unix() - r.lease_time > stale_s) {
      orphan = true;
      why = fmt::format("lease of {}:{} not renewed for {:.0f} s", r.lease_host, r.lease_pid, now_unix() - r.lease_time);
    }
    if (!orphan) continue;
    // A solver left behind by a dead manager still writes into the run directory: stop it first
    // (SIGTERM makes slurry write a restart file and exit 5).
    if (r.lease_host == host && solver_alive(r.solver_pid, r.dir)) {
      spdlog::warn("run {}: stopping orphaned solver pid {}", r.id, r.solver_pid);
      ::kill(static_cast<pid_t>(r.solver_pid), SIGTERM);
      for (int i = 0; i < 300 && solver_alive(r.solver_pid, r.dir); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
      if (solver_alive(r.solver_pid, r.dir)) ::kill(static_cast<pid_t>(r.solver_pid), SIGKILL);
    }
    bool done = false;
    transaction([&] {
      exec("UPDATE runs SET state='interrupted', reason=?, lease_pid=NULL, lease_host=NULL, lease_time=NULL, "
           "solver_pid=NULL, updated_at=? WHERE id=? AND state='running' AND lease_pid=? AND lease_host=?",
           {"orphaned: " + why, now_iso(), r.id, r.lease_pid, r.lease_host});
      done = changes() == 1;
      if (done)
        exec("UPDATE attempts SET end_time=?, outcome='interrupted', reason=? WHERE run_id=? AND end_time IS NULL",
             {now_unix(), "orphaned: " + why, r.id});
    });
    if (done) out.push_back(r.id);
  }
  return out;
}

long long Db::start_attempt(const AttemptRow& a) {
  long long id = 0;
  transaction([&] {
    auto r = query("SELECT coalesce(max(n),0)+1 FROM attempts WHERE run_id=?", {a.run_id});
    long long n = I(r[0][0]);
    exec("INSERT INTO attempts(run_id, n, command, argv, start_time, host, manager_pid, pid, executor, job_id) "
         "VALUES (?,?,?,?,?,?,?,?,?,?)",
         {a.run_id, n, a.command, a.argv, a.start_time, a.host, a.manager_pid, a.pid,
          a.executor.empty() ? DbValue(nullptr) : DbValue(a.executor), a.job_id.empty() ? DbValue(nullptr) : DbValue(a.job_id)});
    id = last_insert_id();
  });
  return id;
}

void Db::finish_attempt(const AttemptRow& a) {
  exec("UPDATE attempts SET end_time=?, exit_code=?, outcome=?, reason=?, stderr_tail=?, core_seconds=?, wall_s=?, "
       "cell_updates=?, peak_rss_bytes=?, pid=? WHERE id=?",
       {V(a.end_time), a.exit_code ? DbValue(*a.exit_code) : DbValue(nullptr), a.outcome, a.reason, a.stderr_tail,
        V(a.core_seconds), V(a.wall_s), V(a.cell_updates), V(a.peak_rss_bytes), a.pid, a.id});
}

std::vector<AttemptRow> Db::attempts(const std::string& run_id) {
  std::vector<AttemptRow> out;
  for (auto& r : query("SELECT id, run_id, n, command, argv, start_time, end_time, host, manager_pid, "
                       "coalesce(pid,0), exit_code, coalesce(outcome,''), coalesce(reason,''), "
                       "coalesce(stderr_tail,''), core_seconds, wall_s, cell_updates, peak_rss_bytes, "
                       "coalesce(executor,''), coalesce(job_id,'') "
                       "FROM attempts WHERE run_id=? ORDER BY n",
                       {run_id})) {
    AttemptRow a;
    a.id = I(r[0]);
    a.run_id = S(r[1]);
    a.n = I(r[2]);
    a.command = S(r[3]);
    a.argv = S(r[4]);
    a.start_time = D(r[5]);
    a.end_time = OD(r[6]);
    a.host = S(r[7]);
    a.manager_pid = I(r[8]);
    a.pid = I(r[9]);
    if (!std::holds_alternative<std::nullptr_t>(r[10])) a.exit_code = I(r[10]);
    a.outcome = S(r[11]);
    a.reason = S(r[12]);
    a.stderr_tail = S(r[13]);
    a.core_seconds = OD(r[14]);
    a.wall_s = OD(r[15]);
    a.cell_updates = OD(r[16]);
    a.peak_rss_bytes = OD(r[17]);
    a.executor = S(r[18]);
    a.job_id = S(r[19]);
    out.push_back(a);
  }
  return out;
}

void Db::store_statistics(const std::vector<StatRow>& rows) {
  transaction([&] {
    for (auto& s : rows)
      exec("INSERT OR REPLACE INTO statistics(run_id, observable, mean, err, err_batch, tau_int, window_start, "
           "window_index, n_samples, n_eff, flags) VALUES (?,?,?,?,?,?,?,?,?,?,?)",
           {s.run_id, s.observable, s.mean, s.err, s.err_batch, s.tau_int, s.window_start, s.window_index,
            s.n_samples, s.n_eff, s.flags});
  });
}

std::vector<StatRow> Db::statistics(const std::string& run_id) {
  std::vector<StatRow> out;
  for (auto& r : query("SELECT run_id, observable, mean, err, err_batch, tau_int, window_start, window_index, "
                       "n_samples, n_eff, coalesce(flags,'') FROM statistics WHERE run_id=? ORDER BY observable",
                       {run_id})) {
    StatRow s;
    s.run_id = S(r[0]);
    s.observable = S(r[1]);
    s.mean = D(r[2]);
    s.err = D(r[3]);
    s.err_batch = D(r[4]);
    s.tau_int = D(r[5]);
    s.window_start = D(r[6]);
    s.window_index = I(r[7]);
    s.n_samples = I(r[8]);
    s.n_eff = D(r[9]);
    s.flags = S(r[10]);
    out.push_back(s);
  }
  return out;
}

void Db::store_cost(const CostRow& c) {
  exec("INSERT OR REPLACE INTO cost(run_id, core_seconds, wall_s, cell_updates, peak_rss_bytes, simulated, attempts) "
       "VALUES (?,?,?,?,?,?,?)",
       {c.run_id, c.core_seconds, c.wall_s, c.cell_updates, c.peak_rss_bytes, c.simulated, c.attempts});
}

std::optional<CostRow> Db::cost(const std::string& run_id) {
  auto r = query("SELECT run_id, core_seconds, wall_s, cell_updates, peak_rss_bytes, simulated, attempts FROM cost "
                 "WHERE run_id=?",
                 {run_id});
  if (r.empty()) return std::nullopt;
  CostRow c;
  c.run_id = S(r[0][0]);
  c.core_seconds = D(r[0][1]);
  c.wall_s = D(r[0][2]);
  c.cell_updates = D(r[0][3]);
  c.peak_rss_bytes = D(r[0][4]);
  c.simulated = D(r[0][5]);
  c.attempts = I(r[0][6]);
  return c;
}

}  // namespace slurry::pipe
