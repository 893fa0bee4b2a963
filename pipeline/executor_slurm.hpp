// The Slurm engine: runs go to Slurm as job arrays (sbatch --array=0-N%K, split below MaxArraySize,
// short runs packed into one task), each task running `slurry run` or `slurry resume` for its run
// directory (or its few packed ones) through a generated task script. The database stays with the
// manager; job states come from squeue, then `scontrol -o show job`, then the job-completion file
// (jobcomp/filetxt) or sacct when the job has left the controller's memory.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "executor.hpp"

namespace slurry::pipe {

// Parsed "Key=Value Key=Value ..." record of `scontrol -o show job` or of a jobcomp/filetxt line.
std::map<std::string, std::string> parse_slurm_record(const std::string& line);
// Slurm time ("MM", "MM:SS", "HH:MM:SS", "D-HH", "D-HH:MM", "D-HH:MM:SS", "UNLIMITED") in seconds;
// -1 for UNLIMITED/INFINITE; throws UsageError naming `flag` when malformed.
long long parse_slurm_time(const std::string& text, const std::string& flag = "--time");
// True for states after which the job does not run again (COMPLETED, FAILED, TIMEOUT, ...).
bool slurm_state_final(const std::string& state);

class SlurmExecutor : public Executor {
 public:
  // Flags (ExecutorOptions::values): partition, time, cpus-per-run, account, qos, signal-lead,
  // max-array-size, pack, poll-every, sbatch-args. Throws UsageError for a bad one.
  SlurmExecutor(const ExecutorOptions& opts, const std::string& work_dir);
  std::string name() const override { return "slurm"; }
  bool detached() const override { return true; }
  std::size_t capacity() const override { return static_cast<std::size_t>(-1); }
  unsigned threads_per_run() const override { return static_cast<unsigned>(cpus_); }
  std::vector<JobHandle> submit(const std::vector<Job>& jobs) override;
  void track(const std::string& run_id, const std::string& job_id, const std::string& dir) override;
  std::vector<JobResult> poll() override;
  std::map<std::string, JobState> states() override { return states_; }
  void terminate(const JobHandle& job) override;
  void cancel(const JobHandle& job) override;
  std::size_t active() const override { return tracked_.size(); }

 private:
  struct Tracked {
    std::string run_id, job_id, dir;
  };
  std::string work_dir_, campaign_, partition_, time_, account_, qos_;
  std::vector<std::string> extra_;
  int cpus_ = 1, throttle_ = 0;
  long long time_s_ = -1, signal_lead_ = 0, max_array_ = 0;
  double pack_s_ = 60, poll_every_ = 5, last_poll_ = 0;
  std::vector<Tracked> tracked_;
  std::map<std::string, JobState> states_;
  std::string job_name() const { return "slurry:" + campaign_; }
  long long max_array_size();
  // Final record of a job that left squeue: scontrol, then the jobcomp file, then sacct.
  std::map<std::string, std::string> final_record(const std::string& job_id);
  JobResult result_of(const Tracked& t, const std::map<std::string, std::string>& rec);
};

}  // namespace slurry::pipe
