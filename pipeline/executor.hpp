// Executors run the solver for runs. The manager sees only this interface; an engine is one class
// in its own file (LocalExecutor here: child processes on this machine; SlurmExecutor in
// executor_slurm.cpp: Slurm job arrays). A new engine (Kubernetes Job, HTCondor) is a new file plus
// one line in make_executor(), not a change to the manager.
#pragma once
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slurry::pipe {

struct Job {
  std::string run_id, dir;
  std::string command;            // "run" or "resume"
  std::vector<std::string> argv;  // argv[0] = solver executable
  std::string stderr_path, stdout_path;
  double predicted_wall_s = -1;   // from the cost model (-1: unknown); engines may pack short jobs
};

// What an engine returns for a submitted job: a local pid, or an external id (Slurm "123_4").
struct JobHandle {
  std::string run_id;
  long long pid = 0;
  std::string job_id;
};

struct JobResult {
  std::string run_id, job_id;
  long long pid = 0;
  // Solver exit status, or -signal if it was killed by a signal. kNoSolverExit when the engine
  // ended the job without the solver reporting (time limit, preemption, node failure, cancel).
  int exit_code = -1;
  static constexpr int kNoSolverExit = -1000;
  // The engine failed the job itself (out of memory, boot failure, task script error): not resumable.
  static constexpr int kEngineFailed = -1001;
  std::string engine_state;  // e.g. COMPLETED, TIMEOUT, PREEMPTED ("" for local children)
  std::string note;          // the engine's view of why the job ended, for the run's reason
  double core_seconds = 0, wall_s = 0, peak_rss_bytes = 0;
};

// A job's state in the engine, for `campaign status` (PENDING, RUNNING, COMPLETED, TIMEOUT, ...).
struct JobState {
  std::string job_id, state, reason;
};

// Engine settings from the command line (--partition, --time, ...), as flag name -> value, plus
// the number of runs at a time (-j). Engines refuse flags they do not know.
struct ExecutorOptions {
  std::map<std::string, std::string> values;
  int jobs = 1;
  bool jobs_given = false;
  std::string campaign;  // for job names (not serialized)
  // "key=value" lines, stored with the campaign so that resume/status use the same engine settings.
  std::string serialize() const;
  static ExecutorOptions parse(const std::string& text);
};

class Executor {
 public:
  virtual ~Executor() = default;
  // Engine name recorded per run ("local", "slurm").
  virtual std::string name() const = 0;
  // True when jobs outlive the manager (a batch system): the manager may exit after submitting,
  // and a later manager learns what became of them through track() and poll().
  virtual bool detached() const = 0;
  // Runs the engine may take now (local: free slots of -j; a batch system: all of them).
  virtual std::size_t capacity() const = 0;
  // Threads one run may use when the spec says run.threads: 0.
  virtual unsigned threads_per_run() const = 0;
  // Starts or submits jobs; returns one handle per job, in order. Throws std::runtime_error.
  virtual std::vector<JobHandle> submit(const std::vector<Job>& jobs) = 0;
  // Follows a job submitted by an earlier manager (detached engines).
  virtual void track(const std::string& run_id, const std::string& job_id, const std::string& dir) {
    (void)run_id, (void)job_id, (void)dir;
  }
  // Jobs that ended since the last call (non-blocking).
  virtual std::vector<JobResult> poll() = 0;
  // Engine state of the jobs followed now, by job id (empty for engines without one).
  virtual std::map<std::string, JobState> states() { return {}; }
  // Asks a job to stop: the solver gets SIGTERM, writes a restart file and exits 5.
  virtual void terminate(const JobHandle& job) = 0;
  // Cancels a job for good (campaign cancel). Default: terminate.
  virtual void cancel(const JobHandle& job) { terminate(job); }
  virtual std::size_t active() const = 0;
};

// "local" or "slurm". Throws UsageError naming the flag, its value and the allowed values.
std::unique_ptr<Executor> make_executor(const std::string& name, const ExecutorOptions& opts,
                                        const std::string& work_dir);
const std::vector<std::string>& executor_names();

class LocalExecutor : public Executor {
 public:
  explicit LocalExecutor(int jobs = 1) : jobs_(jobs) {}
  std::string name() const override { return "local"; }
  bool detached() const override { return false; }
  std::size_t capacity() const override;
  unsigned threads_per_run() const override;
  std::vector<JobHandle> submit(const std::vector<Job>& jobs) override;
  std::vector<JobResult> poll() override;
  void terminate(const JobHandle& job) override;
  std::size_t active() const override { return running_.size(); }

  long long start(const Job& job);  // one child; returns its pid

 private:
  struct Child {
    long long pid;
    std::string run_id;
    double t0;
  };
  int jobs_;
  std::vector<Child> running_;
};

}  // namespace slurry::pipe
