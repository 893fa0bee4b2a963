#include "executor_slurm.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <optional>
#include <filesystem>
#include <regex>
#include <set>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "util.hpp"

namespace fs = std::filesystem;

namespace slurry::pipe {

namespace {

std::string quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

struct CmdResult {
  int rc = -1;
  std::string out, err;
};

// Runs a Slurm client command; stdout and stderr captured separately.
CmdResult run_cmd(const std::vector<std::string>& argv) {
  CmdResult r;
  const std::string errf = fmt::format("/tmp/campaign-slurm-{}-{}.err", ::getpid(), static_cast<long long>(now_unix() * 1e6));
  std::string cmd;
  for (auto& a : argv) cmd += quote(a) + " ";
  cmd += "2>" + quote(errf) + " </dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) {
    r.err = "cannot run " + argv[0];
    return r;
  }
  char buf[4096];
  std::size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int st = ::pclose(p);
  r.rc = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  try {
    r.err = trim(read_file(errf));
  } catch (...) {
  }
  std::error_code ec;
  fs::remove(errf, ec);
  if (r.rc == 127 && r.err.find("not found") != std::string::npos)
    r.err = argv[0] + ": command not found (is the Slurm client installed and on PATH?)";
  return r;
}

long long parse_int(const std::string& flag, const std::string& v, long long lo, long long hi) {
  std::size_t pos = 0;
  long long x = 0;
  try {
    x = std::stoll(v, &pos);
  } catch (...) {
    pos = std::string::npos;
  }
  if (pos != v.size() || x < lo || x > hi)
    throw UsageError(fmt::format("--{} {}: not an integer in [{}, {}]", flag, v, lo, hi));
  return x;
}

// "12_3" -> ("12", "3")
std::pair<std::string, std::string> split_id(const std::string& id) {
  const auto u = id.find('_');
  if (u == std::string::npos) return {id, ""};
  return {id.substr(0, u), id.substr(u + 1)};
}

std::string first_word(const std::string& s) {
  const auto sp = s.find(' ');
  return sp == std::string::npos ? s : s.substr(0, sp);
}

}  // namespace

std::map<std::string, std::string> parse_slurm_record(const std::string& line) {
  // Values may contain spaces (Command, WorkDir, Comment): a key starts after a space and is
  // [A-Za-z:/]+ followed by '='; everything up to the next such key is its value.
  std::map<std::string, std::string> m;
  static const std::regex key(R"((^|\s)([A-Za-z][A-Za-z0-9_:/]*)=)");
  std::vector<std::tuple<std::string, std::size_t, std::size_t>> marks;  // key, key start, value start
  for (auto it = std::sregex_iterator(line.begin(), line.end(), key); it != std::sregex_iterator(); ++it)
    marks.push_back({(*it)[2], static_cast<std::size_t>(it->position(2)), static_cast<std::size_t>(it->position() + it->length())});
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const auto& [k, ks, vs] = marks[i];
    const std::size_t end = i + 1 < marks.size() ? std::get<1>(marks[i + 1]) : line.size();
    m[k] = trim(line.substr(vs, end - vs));
  }
  return m;
}

long long parse_slurm_time(const std::string& text, const std::string& flag) {
  const std::string t = trim(text);
  if (t == "UNLIMITED" || t == "INFINITE" || t == "Partition_Limit") return -1;
  static const std::regex re(R"(^(?:(\d+)-)?(\d+)(?::(\d+))?(?::(\d+))?$)");
  std::smatch m;
  if (!std::regex_match(t, m, re))
    throw UsageError(fmt::format("{} {}: not a Slurm time (allowed: MM, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS)", flag, text));
  auto n = [&](int i) { return m[i].matched ? std::stoll(m[i]) : 0LL; };
  if (m[1].matched) return n(1) * 86400 + n(2) * 3600 + n(3) * 60 + n(4);   // D-HH[:MM[:SS]]
  if (m[4].matched) return n(2) * 3600 + n(3) * 60 + n(4);                  // HH:MM:SS
  if (m[3].matched) return n(2) * 60 + n(3);                                // MM:SS
  return n(2) * 60;                                                         // MM
}

bool slurm_state_final(const std::string& s) {
  static const std::set<std::string> fin{"COMPLETED", "FAILED", "TIMEOUT", "CANCELLED", "PREEMPTED", "NODE_FAIL",
                                         "OUT_OF_MEMORY", "BOOT_FAIL", "DEADLINE", "SPECIAL_EXIT", "REVOKED"};
  return fin.count(first_word(s)) > 0;
}

SlurmExecutor::SlurmExecutor(const ExecutorOptions& o, const std::string& work_dir)
    : work_dir_(work_dir), campaign_(o.campaign.empty() ? fs::path(work_dir).filename().string() : o.campaign) {
  static const std::vector<std::string> known{"partition", "time", "cpus-per-run", "account", "qos", "signal-lead",
                                              "max-array-size", "pack", "poll-every", "sbatch-args"};
  for (auto& [k, v] : o.values) {
    if (std::find(known.begin(), known.end(), k) == known.end())
      throw UsageError(fmt::format("--{} {}: not a Slurm executor flag (known: --{})", k, v, [&] {
        std::string s;
        for (auto& x : known) s += (s.empty() ? "" : ", --") + x;
        return s;
      }()));
    if (v.empty() && k != "sbatch-args") throw UsageError(fmt::format("--{}: needs a value", k));
  }
  auto get = [&](const std::string& k, const std::string& d = "") {
    auto it = o.values.find(k);
    return it == o.values.end() ? d : it->second;
  };
  partition_ = get("partition");
  account_ = get("account");
  qos_ = get("qos");
  time_ = get("time");
  if (!time_.empty()) {
    time_s_ = parse_slurm_time(time_, "--time");
    if (time_s_ == 0) throw UsageError("--time " + time_ + ": must be at least 1 minute");
  }
  cpus_ = static_cast<int>(parse_int("cpus-per-run", get("cpus-per-run", "1"), 1, 4096));
  if (o.jobs_given) throttle_ = o.jobs;
  // The solver must get SIGTERM before the limit so that it writes a restart file; Slurm sends it
  // up to 60 s early, and only to the batch shell (B:), which forwards it to the solver.
  signal_lead_ = parse_int("signal-lead", get("signal-lead", "120"), 0, 65535);
  if (time_s_ > 0 && !o.values.count("signal-lead") && signal_lead_ > time_s_ / 2) signal_lead_ = time_s_ / 2;
  if (time_s_ > 0 && signal_lead_ >= time_s_)
    throw UsageError(fmt::format("--signal-lead {}: must be below --time {} ({} s)", signal_lead_, time_, time_s_));
  max_array_ = o.values.count("max-array-size") ? parse_int("max-array-size", get("max-array-size"), 1, 100000000) : 0;
  pack_s_ = static_cast<double>(parse_int("pack", get("pack", "60"), 0, 100000000));
  poll_every_ = static_cast<double>(parse_int("poll-every", get("poll-every", "5"), 1, 3600));
  for (auto& a : split(get("sbatch-args"), ' '))
    if (!trim(a).empty()) extra_.push_back(trim(a));
}

long long SlurmExecutor::max_array_size() {
  if (max_array_ > 0) return max_array_;
  max_array_ = 1001;  // Slurm's default
  auto r = run_cmd({"scontrol", "show", "config"});
  static const std::regex re(R"(MaxArraySize\s*=\s*(\d+))");
  std::smatch m;
  if (r.rc == 0 && std::regex_search(r.out, m, re)) max_array_ = std::max(1LL, std::stoll(m[1]));
  return max_array_;
}

std::vector<JobHandle> SlurmExecutor::submit(const std::vector<Job>& jobs) {
  std::vector<JobHandle> out;
  if (jobs.empty()) return out;
  // Tasks: one run each, except runs predicted shorter than --pack seconds, which share tasks of at
  // most --pack seconds (and half the time limit) in total.
  double budget = pack_s_;
  if (time_s_ > 0) budget = std::min(budget, 0.5 * static_cast<double>(time_s_ - signal_lead_));
  std::vector<std::vector<std::size_t>> tasks;
  std::vector<std::size_t> pack;
  double pack_sum = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    const double w = jobs[i].predicted_wall_s;
    if (budget > 0 && w >= 0 && w < budget) {
      if (!pack.empty() && pack_sum + w > budget) tasks.push_back(pack), pack.clear(), pack_sum = 0;
      pack.push_back(i);
      pack_sum += w;
    } else {
      tasks.push_back({i});
    }
  }
  if (!pack.empty()) tasks.push_back(pack);

  const fs::path sdir = fs::path(work_dir_) / "slurm";
  fs::create_directories(sdir);
  for (auto& j : jobs) {
    // The command of this attempt, one argument per line, read by the task script.
    std::string argv;
    for (auto& a : j.argv) {
      if (a.find('\n') != std::string::npos) throw std::runtime_error("argument with a newline: " + a);
      argv += a + "\n";
    }
    write_file_atomic((fs::path(j.dir) / "slurm_argv").string(), argv);
    std::error_code ec;
    fs::remove(fs::path(j.dir) / "slurm_exit", ec);
  }
  const std::size_t chunk = static_cast<std::size_t>(max_array_size());
  out.resize(jobs.size());
  for (std::size_t first = 0; first < tasks.size(); first += chunk) {
    const std::size_t n = std::min(chunk, tasks.size() - first);
    const std::string stamp = fmt::format("{}_{}_{}", static_cast<long long>(now_unix() * 1000), ::getpid(), first);
    const fs::path list = sdir / ("array_" + stamp + ".tasks"), script = sdir / ("array_" + stamp + ".sh");
    std::string lines;
    for (std::size_t t = first; t < first + n; ++t) {
      std::string l;
      for (auto i : tasks[t]) {
        if (jobs[i].dir.find('\t') != std::string::npos || jobs[i].dir.find('\n') != std::string::npos)
          throw std::runtime_error("run directory with a tab or newline: " + jobs[i].dir);
        l += (l.empty() ? "" : "\t") + jobs[i].dir;
      }
      lines += l + "\n";
    }
    write_file_atomic(list.string(), lines);
    // The task script: task i runs the runs on line i+1 of the list, one after the other, and
    // records each solver's exit status in <dir>/slurm_exit. SIGTERM (from --signal before the time
    // limit, from scancel or a preemption) is forwarded to the solver, which writes a restart file
    // and exits 5; runs of the task not yet started are left for the next submit.
    std::string sh = fmt::format(R"(#!/bin/bash
# Generated by `campaign` for campaign {campaign}: array task -> run directories ({list}).
set -u
line=$(sed -n "$((SLURM_ARRAY_TASK_ID + 1))p" {qlist})
IFS=$'\t' read -r -a dirs <<< "$line"
id="${{SLURM_ARRAY_JOB_ID}}_${{SLURM_ARRAY_TASK_ID}}"
child=0
stop=0
trap 'stop=1; [ "$child" -gt 0 ] && kill -TERM "$child" 2>/dev/null' TERM INT USR1
last=0
for d in "${{dirs[@]}}"; do
  if [ "$stop" = 1 ]; then echo "task $id: stopped before run $d"; continue; fi
  mapfile -t argv < "$d/slurm_argv"
  echo "task $id on $(hostname): ${{argv[*]}}"
  "${{argv[@]}}" >> "$d/stdout.log" 2>> "$d/stderr.log" < /dev/null &
  child=$!
  rc=0; wait "$child" || rc=$?
  while kill -0 "$child" 2>/dev/null; do rc=0; wait "$child" || rc=$?; done
  child=0
  echo "$id $rc $stop" > "$d/slurm_exit.tmp" && mv -f "$d/slurm_exit.tmp" "$d/slurm_exit"
  echo "task $id: exit $rc"
  [ "$rc" != 0 ] && last=$rc
done
exit "$last"
)",
                                 fmt::arg("campaign", campaign_), fmt::arg("list", list.string()),
                                 fmt::arg("qlist", quote(list.string())));
    write_file_atomic(script.string(), sh);
    fs::permissions(script, fs::perms::owner_all | fs::perms::group_read | fs::perms::others_read);
    std::vector<std::string> argv{"sbatch", "--parsable", "--job-name=" + job_name(), "--comment=campaign=" + campaign_,
                                  fmt::format("--array=0-{}{}", n - 1, throttle_ > 0 ? fmt::format("%{}", throttle_) : ""),
                                  "--output=" + (sdir / "%A_%a.out").string(), "--ntasks=1",
                                  fmt::format("--cpus-per-task={}", cpus_), "--chdir=" + work_dir_};
    if (!partition_.empty()) argv.push_back("--partition=" + partition_);
    if (!time_.empty()) argv.push_back("--time=" + time_);
    if (!account_.empty()) argv.push_back("--account=" + account_);
    if (!qos_.empty()) argv.push_back("--qos=" + qos_);
    if (signal_lead_ > 0) argv.push_back(fmt::format("--signal=B:TERM@{}", signal_lead_));
    argv.insert(argv.end(), extra_.begin(), extra_.end());
    argv.push_back(script.string());
    auto r = run_cmd(argv);
    std::string cmdline;
    for (auto& a : argv) cmdline += (cmdline.empty() ? "" : " ") + a;
    const std::string id = trim(split(trim(r.out), ';').empty() ? "" : split(trim(r.out), ';').front());
    if (r.rc != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
      throw std::runtime_error(fmt::format("sbatch failed (exit {}): {}\n  command: {}", r.rc,
                                           r.err.empty() ? trim(r.out) : r.err, cmdline));
    spdlog::info("slurm: job array {} ({} task(s), {} run(s)): {}", id, n, [&] {
      std::size_t k = 0;
      for (std::size_t t = first; t < first + n; ++t) k += tasks[t].size();
      return k;
    }(), cmdline);
    for (std::size_t t = first; t < first + n; ++t)
      for (auto i : tasks[t]) {
        out[i] = {jobs[i].run_id, 0, fmt::format("{}_{}", id, t - first)};
        tracked_.push_back({jobs[i].run_id, out[i].job_id, jobs[i].dir});
        states_[out[i].job_id] = {out[i].job_id, "PENDING", ""};
      }
  }
  last_poll_ = now_unix();  // squeue knows them now; look again after poll-every seconds
  return out;
}

void SlurmExecutor::track(const std::string& run_id, const std::string& job_id, const std::string& dir) {
  for (auto& t : tracked_)
    if (t.run_id == run_id) return;
  tracked_.push_back({run_id, job_id, dir});
  last_poll_ = 0;  // look now
}

std::map<std::string, std::string> SlurmExecutor::final_record(const std::string& job_id) {
  const auto [array, task] = split_id(job_id);
  // 1. The controller still remembers finished jobs for MinJobAge seconds.
  // A task that never started is still part of its array's meta record (JobId = the array id, no
  // single ArrayTaskId), there and in the jobcomp file.
  auto matches = [&](std::map<std::string, std::string>& m) {
    if (m["ArrayJobId"] == array && m["ArrayTaskId"] == task) return 2;
    if (m["JobId"] == array && (task.empty() || m["ArrayTaskId"].empty() || m["ArrayTaskId"].find_first_of("[-,") != std::string::npos))
      return 1;
    return 0;
  };
  auto r = run_cmd({"scontrol", "-o", "show", "job", array});
  if (r.rc == 0) {
    std::map<std::string, std::string> meta;
    for (auto& line : split(r.out, '\n')) {
      auto m = parse_slurm_record(line);
      const int k = matches(m);
      if (k == 2) return m;
      if (k == 1) meta = m;
    }
    if (!meta.empty()) return meta;
  }
  // 2. The job-completion record (jobcomp/filetxt), which needs no accounting database.
  auto cfg = run_cmd({"scontrol", "show", "config"});
  std::smatch m;
  static const std::regex type(R"(JobCompType\s*=\s*(\S+))"), loc(R"(JobCompLoc\s*=\s*(\S+))"),
      acct(R"(AccountingStorageType\s*=\s*(\S+))");
  if (cfg.rc == 0 && std::regex_search(cfg.out, m, type) && m[1] == "jobcomp/filetxt" &&
      std::regex_search(cfg.out, m, loc)) {
    std::map<std::string, std::string> found, meta;
    try {
      for (auto& line : split(read_file(m[1]), '\n')) {
        if (line.find("JobId=" + array + " ") == std::string::npos) continue;  // also matches ArrayJobId=
        auto rec = parse_slurm_record(line);
        const int k = matches(rec);
        if (k == 2) found = rec;  // the last record wins (a requeued job has several)
        if (k == 1) meta = rec;
      }
      if (found.empty()) found = meta;
    } catch (const std::exception& e) {
      spdlog::debug("slurm: cannot read the jobcomp file: {}", e.what());
    }
    if (!found.empty()) return found;
  }
  // 3. Accounting, where the cluster has it.
  if (cfg.rc == 0 && std::regex_search(cfg.out, m, acct) && m[1] != "accounting_storage/none") {
    auto s = run_cmd({"sacct", "-n", "-P", "-X", "-j", job_id, "-o", "JobID,State,ExitCode,Elapsed,Timelimit"});
    for (auto& line : split(s.out, '\n')) {
      auto f = split(trim(line), '|');
      if (f.size() >= 5 && f[0] == job_id)
        return {{"JobState", first_word(f[1])}, {"ExitCode", f[2]}, {"RunTime", f[3]}, {"TimeLimit", f[4]}};
    }
  }
  return {};
}

JobResult SlurmExecutor::result_of(const Tracked& t, const std::map<std::string, std::string>& rec) {
  JobResult j;
  j.run_id = t.run_id;
  j.job_id = t.job_id;
  auto get = [&](const char* k) {
    auto it = rec.find(k);
    return it == rec.end() ? std::string() : it->second;
  };
  j.engine_state = first_word(get("JobState"));
  long long run_s = -1, limit_s = -1;
  try {
    if (!get("RunTime").empty()) run_s = parse_slurm_time(get("RunTime"), "RunTime");
  } catch (...) {
  }
  try {
    // scontrol prints TimeLimit as a time; jobcomp/filetxt in minutes
    const std::string tl = get("TimeLimit");
    if (!tl.empty()) limit_s = parse_slurm_time(tl, "TimeLimit");
  } catch (...) {
  }
  if (run_s < 0 && !get("StartTime").empty() && !get("EndTime").empty()) {
    // jobcomp: StartTime/EndTime as local ISO times
    std::tm a{}, b{};
    if (strptime(get("StartTime").c_str(), "%Y-%m-%dT%H:%M:%S", &a) && strptime(get("EndTime").c_str(), "%Y-%m-%dT%H:%M:%S", &b)) {
      a.tm_isdst = b.tm_isdst = -1;
      run_s = static_cast<long long>(std::difftime(std::mktime(&b), std::mktime(&a)));
    }
  }
  if (run_s >= 0) j.wall_s = static_cast<double>(run_s);
  const std::string ran = run_s >= 0 ? fmt::format(" after {}{} s", run_s, limit_s > 0 ? fmt::format(" of {}", limit_s) : "") : "";
  // The task script's record of the solver's exit status, when it got that far.
  std::optional<int> rc;
  bool signalled = false;
  try {
    auto f = split(trim(read_file((fs::path(t.dir) / "slurm_exit").string())), ' ');
    if (f.size() >= 2 && f[0] == t.job_id) {
      rc = std::stoi(f[1]);
      signalled = f.size() >= 3 && f[2] == "1";
    }
  } catch (...) {
  }
  const std::string st = j.engine_state.empty() ? "no record" : j.engine_state;
  if (rc) {
    j.exit_code = *rc > 128 ? -(*rc - 128) : *rc;
    if (*rc == 5 && signalled) {
      // Slurm sends the --signal up to 60 s early, and SIGTERM itself at the limit
      const bool near_limit = limit_s > 0 && run_s >= 0 && run_s + signal_lead_ + 65 >= limit_s;
      j.note = fmt::format("Slurm job {} {}: SIGTERM{}", t.job_id,
                           j.engine_state == "TIMEOUT" || near_limit ? "at its time limit"
                           : j.engine_state == "PREEMPTED"           ? "preempted"
                                                                     : "signalled (scancel or preemption)",
                           ran);
    } else {
      j.note = fmt::format("Slurm job {}, {}{}", t.job_id, st, ran);
    }
    return j;
  }
  // No record from the script: Slurm stopped the job before or while the solver ran.
  const std::string ec = get("ExitCode");  // "exit:signal"
  int code = 0, sig = 0;
  if (auto c = ec.find(':'); c != std::string::npos) {
    try {
      code = std::stoi(ec.substr(0, c));
      sig = std::stoi(ec.substr(c + 1));
    } catch (...) {
    }
  }
  j.note = fmt::format("Slurm job {}, {}{}{}", t.job_id, st, ec.empty() ? "" : " with ExitCode " + ec, ran);
  if (j.engine_state == "OUT_OF_MEMORY" || j.engine_state == "BOOT_FAIL") {
    j.exit_code = JobResult::kEngineFailed;
  } else if (j.engine_state == "FAILED" && sig == 0 && code != 0) {
    // the task script failed before starting the solver (e.g. the run directory is not on a
    // filesystem the node sees)
    j.exit_code = JobResult::kEngineFailed;
    j.note += ": the task script failed before the solver started; see " + (fs::path(work_dir_) / "slurm").string() +
              "/" + t.job_id + ".out";
  } else {
    // TIMEOUT, PREEMPTED, NODE_FAIL, CANCELLED, DEADLINE, killed by a signal, or no record at all
    j.exit_code = JobResult::kNoSolverExit;
  }
  return j;
}

std::vector<JobResult> SlurmExecutor::poll() {
  std::vector<JobResult> out;
  if (tracked_.empty() || now_unix() - last_poll_ < poll_every_) return out;
  last_poll_ = now_unix();
  // squeue -r: one line per array task (pending tasks too); by job name, so that ids Slurm has
  // forgotten do not make the whole query fail.
  std::string user = std::getenv("USER") ? std::getenv("USER") : "";
  std::vector<std::string> argv{"squeue", "-h", "-r", "--name=" + job_name(), "-o", "%i|%T|%r"};
  if (!user.empty()) argv.insert(argv.end(), {"-u", user});
  auto q = run_cmd(argv);
  if (q.rc != 0) {
    spdlog::warn("slurm: squeue failed (exit {}): {}; keeping job states as they were", q.rc, q.err);
    return out;
  }
  std::map<std::string, JobState> live;
  for (auto& line : split(q.out, '\n')) {
    auto f = split(trim(line), '|');
    if (f.size() >= 2) live[f[0]] = {f[0], f[1], f.size() >= 3 ? f[2] : ""};
  }
  std::vector<Tracked> keep;
  for (auto& t : tracked_) {
    auto it = live.find(t.job_id);
    if (it != live.end() && !slurm_state_final(it->second.state)) {
      states_[t.job_id] = it->second;
      keep.push_back(t);
      continue;
    }
    auto rec = final_record(t.job_id);
    const std::string st = rec.count("JobState") ? first_word(rec["JobState"]) : "";
    if (!st.empty() && !slurm_state_final(st)) {  // e.g. COMPLETING: look again next time
      states_[t.job_id] = {t.job_id, st, rec["Reason"]};
      keep.push_back(t);
      continue;
    }
    if (st.empty()) spdlog::warn("slurm: job {} of run {} left squeue and Slurm has no record of it", t.job_id, t.run_id);
    JobResult r = result_of(t, rec);
    states_[t.job_id] = {t.job_id, st.empty() ? "UNKNOWN" : st, ""};
    out.push_back(r);
  }
  tracked_ = keep;
  return out;
}

void SlurmExecutor::terminate(const JobHandle& job) {
  // SIGTERM to the batch shell, which forwards it to the solver (restart file, exit 5).
  auto r = run_cmd({"scancel", "--batch", "--signal=TERM", job.job_id});
  if (r.rc != 0) spdlog::warn("slurm: scancel --batch --signal=TERM {} failed: {}", job.job_id, r.err);
}

void SlurmExecutor::cancel(const JobHandle& job) {
  // Pending: removed. Running: Slurm sends SIGTERM (the solver writes a restart file), SIGKILL
  // after KillWait.
  auto r = run_cmd({"scancel", job.job_id});
  if (r.rc != 0) throw std::runtime_error(fmt::format("scancel {} failed (exit {}): {}", job.job_id, r.rc, r.err));
}

}  // namespace slurry::pipe
