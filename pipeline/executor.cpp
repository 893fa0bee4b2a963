#include "executor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

#include <fmt/format.h>

#include "executor_slurm.hpp"
#include "util.hpp"

namespace slurry::pipe {

std::string ExecutorOptions::serialize() const {
  std::string o;
  for (auto& [k, v] : values) o += k + "=" + v + "\n";
  if (jobs_given) o += fmt::format("jobs={}\n", jobs);
  return o;
}

ExecutorOptions ExecutorOptions::parse(const std::string& text) {
  ExecutorOptions o;
  for (auto& line : split(text, '\n')) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string k = line.substr(0, eq), v = line.substr(eq + 1);
    if (k == "jobs") o.jobs = std::stoi(v), o.jobs_given = true;
    else o.values[k] = v;
  }
  return o;
}

const std::vector<std::string>& executor_names() {
  static const std::vector<std::string> n{"local", "slurm"};
  return n;
}

std::unique_ptr<Executor> make_executor(const std::string& name, const ExecutorOptions& opts,
                                        const std::string& work_dir) {
  if (name == "local") {
    if (!opts.values.empty())
      throw UsageError(fmt::format("--{} {}: only for --executor slurm (this campaign uses --executor local)",
                                   opts.values.begin()->first, opts.values.begin()->second));
    return std::make_unique<LocalExecutor>(opts.jobs);
  }
  if (name == "slurm") return std::make_unique<SlurmExecutor>(opts, work_dir);
  std::string allowed;
  for (auto& n : executor_names()) allowed += (allowed.empty() ? "" : ", ") + n;
  throw UsageError(fmt::format("--executor {}: unknown engine (allowed: {})", name, allowed));
}

std::size_t LocalExecutor::capacity() const {
  return running_.size() >= static_cast<std::size_t>(jobs_) ? 0 : static_cast<std::size_t>(jobs_) - running_.size();
}

unsigned LocalExecutor::threads_per_run() const {
  unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  return std::max(1u, hw / static_cast<unsigned>(std::max(1, jobs_)));
}

std::vector<JobHandle> LocalExecutor::submit(const std::vector<Job>& jobs) {
  std::vector<JobHandle> out;
  for (auto& j : jobs) {
    const long long pid = start(j);
    out.push_back({j.run_id, pid, ""});
  }
  return out;
}

long long LocalExecutor::start(const Job& job) {
  if (job.argv.empty()) throw std::runtime_error("empty command");
  std::vector<char*> argv;
  for (auto& a : job.argv) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int err_fd = ::open(job.stderr_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (err_fd < 0) throw std::runtime_error("cannot open " + job.stderr_path + ": " + std::strerror(errno));
  int out_fd = ::open((job.stdout_path.empty() ? "/dev/null" : job.stdout_path.c_str()),
                      O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  const pid_t parent = ::getpid();
  pid_t pid = ::fork();
  if (pid < 0) {
    ::close(err_fd);
    if (out_fd >= 0) ::close(out_fd);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    // If the manager dies (even by SIGKILL) the solver gets SIGTERM, writes a restart file and
    // exits 5, so the next manager resumes it instead of racing a leftover process.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    ::setpgid(0, 0);  // Ctrl-C at the terminal goes to the manager, which forwards it
    ::dup2(err_fd, 2);
    if (out_fd >= 0) ::dup2(out_fd, 1);
    int in = ::open("/dev/null", O_RDONLY);
    if (in >= 0) ::dup2(in, 0);
    ::execv(argv[0], argv.data());
    const char* m = "campaign: exec failed\n";
    (void)!::write(2, m, std::strlen(m));
    ::_exit(127);
  }
  ::close(err_fd);
  if (out_fd >= 0) ::close(out_fd);
  running_.push_back({pid, job.run_id, now_unix()});
  return pid;
}

std::vector<JobResult> LocalExecutor::poll() {
  std::vector<JobResult> out;
  for (std::size_t i = 0; i < running_.size();) {
    int status = 0;
    struct rusage ru {};
    pid_t r = ::wait4(static_cast<pid_t>(running_[i].pid), &status, WNOHANG, &ru);
    if (r == 0 || (r < 0 && errno == EINTR)) {
      ++i;
      continue;
    }
    JobResult j;
    j.run_id = running_[i].run_id;
    j.pid = running_[i].pid;
    j.wall_s = now_unix() - running_[i].t0;
    if (r > 0) {
      j.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : (WIFSIGNALED(status) ? -WTERMSIG(status) : -1);
      j.core_seconds = ru.ru_utime.tv_sec + ru.ru_utime.tv_usec * 1e-6 + ru.ru_stime.tv_sec + ru.ru_stime.tv_usec * 1e-6;
      j.peak_rss_bytes = static_cast<double>(ru.ru_maxrss) * 1024.0;
    }
    out.push_back(j);
    running_.erase(running_.begin() + static_cast<long>(i));
  }
  return out;
}

void LocalExecutor::terminate(const JobHandle& job) {
  if (job.pid > 0) ::kill(static_cast<pid_t>(job.pid), SIGTERM);
}

}  // namespace slurry::pipe
