// Executors start solver processes for runs. The interface leaves room for a batch-system
// executor (Slurm) later; LocalExecutor runs child processes on this machine.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace slurry::pipe {

struct Job {
  std::string run_id;
  std::vector<std::string> argv;  // argv[0] = solver executable
  std::string stderr_path, stdout_path;
};

struct JobResult {
  std::string run_id;
  long long pid = 0;
  int exit_code = -1;  // exit status, or -signal if killed by a signal
  double core_seconds = 0, wall_s = 0, peak_rss_bytes = 0;
};

class Executor {
 public:
  virtual ~Executor() = default;
  // Starts a job; returns its pid (or an id). Throws std::runtime_error on failure.
  virtual long long start(const Job& job) = 0;
  // Jobs that finished since the last call (non-blocking).
  virtual std::vector<JobResult> poll() = 0;
  // Asks a job to stop (SIGTERM: slurry writes a restart file and exits 5).
  virtual void terminate(long long pid) = 0;
  virtual std::size_t active() const = 0;
};

class LocalExecutor : public Executor {
 public:
  long long start(const Job& job) override;
  std::vector<JobResult> poll() override;
  void terminate(long long pid) override;
  std::size_t active() const override { return running_.size(); }

 private:
  struct Child {
    long long pid;
    std::string run_id;
    double t0;
  };
  std::vector<Child> running_;
};

}  // namespace slurry::pipe
