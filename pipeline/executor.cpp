#include "executor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "util.hpp"

namespace slurry::pipe {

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

void LocalExecutor::terminate(long long pid) { ::kill(static_cast<pid_t>(pid), SIGTERM); }

}  // namespace slurry::pipe
