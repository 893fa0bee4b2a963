// The Slurm executor's parsing and option checks, without a Slurm (label unit).
#include <gtest/gtest.h>

#include "executor_slurm.hpp"
#include "util.hpp"

using namespace slurry::pipe;

TEST(SlurmParse, ScontrolRecordWithSpacesInValues) {
  const std::string line =
      "JobId=3 ArrayJobId=1 ArrayTaskId=1 JobName=slurry:quick UserId=root(0) JobState=FAILED Reason=NonZeroExitCode "
      "ExitCode=3:0 RunTime=00:00:41 TimeLimit=00:01:00 Comment=campaign=quick WorkDir=/data/my runs/quick StdErr=/x";
  auto m = parse_slurm_record(line);
  EXPECT_EQ(m["JobId"], "3");
  EXPECT_EQ(m["ArrayJobId"], "1");
  EXPECT_EQ(m["ArrayTaskId"], "1");
  EXPECT_EQ(m["JobState"], "FAILED");
  EXPECT_EQ(m["ExitCode"], "3:0");
  EXPECT_EQ(m["Comment"], "campaign=quick");
  EXPECT_EQ(m["WorkDir"], "/data/my runs/quick");
  EXPECT_EQ(m["JobName"], "slurry:quick");
}

TEST(SlurmParse, JobcompLine) {
  const std::string line =
      "JobId=5 UserId=root(0) GroupId=root(0) Name=slurry:quick JobState=TIMEOUT Partition=debug TimeLimit=1 "
      "StartTime=2026-12-13T06:59:16 EndTime=2026-12-13T07:00:18 NodeList=vm NodeCnt=1 ProcCnt=1 WorkDir=/tmp/r "
      "ReservationName= Tres=cpu=1,mem=24105M,node=1,billing=1 Account= QOS= WcKey= Cluster=unknown "
      "ArrayJobId=4 ArrayTaskId=0 DerivedExitCode=0:0 ExitCode=0:15 ";
  auto m = parse_slurm_record(line);
  EXPECT_EQ(m["JobState"], "TIMEOUT");
  EXPECT_EQ(m["ArrayJobId"], "4");
  EXPECT_EQ(m["ArrayTaskId"], "0");
  EXPECT_EQ(m["ExitCode"], "0:15");
  EXPECT_EQ(m["ReservationName"], "");
  EXPECT_EQ(m["Tres"], "cpu=1,mem=24105M,node=1,billing=1");
  EXPECT_EQ(parse_slurm_time(m["TimeLimit"]), 60);
}

TEST(SlurmParse, Times) {
  EXPECT_EQ(parse_slurm_time("5"), 300);
  EXPECT_EQ(parse_slurm_time("5:30"), 330);
  EXPECT_EQ(parse_slurm_time("01:02:03"), 3723);
  EXPECT_EQ(parse_slurm_time("2-03"), 2 * 86400 + 3 * 3600);
  EXPECT_EQ(parse_slurm_time("1-00:10"), 86400 + 600);
  EXPECT_EQ(parse_slurm_time("1-00:00:07"), 86407);
  EXPECT_EQ(parse_slurm_time("UNLIMITED"), -1);
  try {
    parse_slurm_time("1h");
    FAIL() << "accepted 1h";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--time 1h"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("HH:MM:SS"), std::string::npos);
  }
}

TEST(SlurmParse, FinalStates) {
  for (auto s : {"COMPLETED", "FAILED", "TIMEOUT", "CANCELLED", "CANCELLED by 0", "PREEMPTED", "NODE_FAIL", "OUT_OF_MEMORY"})
    EXPECT_TRUE(slurm_state_final(s)) << s;
  for (auto s : {"PENDING", "RUNNING", "COMPLETING", "REQUEUED", "SUSPENDED", "CONFIGURING"})
    EXPECT_FALSE(slurm_state_final(s)) << s;
}

TEST(SlurmOptions, RoundTripAndRefusals) {
  ExecutorOptions o;
  o.values = {{"partition", "gpu"}, {"time", "1:00:00"}, {"sbatch-args", "--mem=4G --exclusive"}};
  o.jobs = 7;
  o.jobs_given = true;
  auto p = ExecutorOptions::parse(o.serialize());
  EXPECT_EQ(p.values, o.values);
  EXPECT_EQ(p.jobs, 7);
  EXPECT_TRUE(p.jobs_given);

  auto refused = [](std::map<std::string, std::string> v, const std::string& name, const std::string& needle) {
    ExecutorOptions x;
    x.values = std::move(v);
    try {
      make_executor(name, x, "/tmp");
      return std::string("accepted");
    } catch (const UsageError& e) {
      return std::string(e.what()).find(needle) != std::string::npos ? std::string("ok") : std::string(e.what());
    }
  };
  EXPECT_EQ(refused({{"time", "soon"}}, "slurm", "--time soon"), "ok");
  EXPECT_EQ(refused({{"cpus-per-run", "0"}}, "slurm", "--cpus-per-run 0: not an integer in [1, 4096]"), "ok");
  EXPECT_EQ(refused({{"partiton", "x"}}, "slurm", "--partiton x: not a Slurm executor flag"), "ok");
  EXPECT_EQ(refused({{"time", "2"}, {"signal-lead", "120"}}, "slurm", "--signal-lead 120: must be below --time 2"), "ok");
  EXPECT_EQ(refused({{"partition", "x"}}, "local", "--partition x: only for --executor slurm"), "ok");
  EXPECT_EQ(refused({}, "kubernetes", "--executor kubernetes: unknown engine (allowed: local, slurm)"), "ok");
  ExecutorOptions ok;
  ok.values = {{"time", "1"}, {"cpus-per-run", "4"}};
  auto e = make_executor("slurm", ok, "/tmp");
  EXPECT_EQ(e->name(), "slurm");
  EXPECT_TRUE(e->detached());
  EXPECT_EQ(e->threads_per_run(), 4u);
}
