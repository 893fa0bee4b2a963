// Test 6: N steps straight equal N/2 + resume + N/2, byte for byte; the same after SIGTERM.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "io/h5archive.hpp"
#include "io/run_driver.hpp"

namespace fs = std::filesystem;
using namespace slurry;

namespace {
std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("slurry_restart_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  return d;
}
fs::path newest_restart(const fs::path& dir) {
  fs::path best;
  for (auto& e : fs::directory_iterator(dir / "restart"))
    if (e.path().extension() == ".h5" && e.path().filename().string() > best.filename().string()) best = e.path();
  return best;
}
// every dataset that determines the next step must match bit for bit
void expect_same_state(const fs::path& a, const fs::path& b) {
  io::H5Reader ra(a.string(), "slurry-restart", 1), rb(b.string(), "slurry-restart", 1);
  EXPECT_EQ(ra.get_i64("step"), rb.get_i64("step"));
  EXPECT_EQ(ra.get_i64("pid"), rb.get_i64("pid"));  // the spatial storage order
  for (const char* name : {"populations", "rho", "ux", "uy", "uz", "liquid_fraction_prev", "px", "py", "pz", "pux",
                           "puy", "puz", "correction", "accumulators", "remedy", "force_x"}) {
    const auto va = ra.get_f64(name), vb = rb.get_f64(name);
    ASSERT_EQ(va.size(), vb.size()) << name;
    EXPECT_EQ(0, std::memcmp(va.data(), vb.data(), va.size() * sizeof(double))) << name << " differs";
  }
}
fs::path write_spec(const fs::path& dir) {
  fs::create_directories(dir);
  // a small, fast case with every module on: d = Delta, 12 x 6 x 6 cells, lambda = 1.5 d
  std::ofstream(dir / "spec.in.yaml") << "scene: periodic_settling\nsuspension:\n  d_over_nx: 0.083333333333333333\n"
                                         "physics:\n  rotation: true\nrun:\n  duration: 8\n  sample_every: 0.1\n"
                                         "  restart_every: 2\n  progress_every: 1000\n  threads: 1\n";
  return dir / "spec.in.yaml";
}
}  // namespace

TEST(Restart, HalfPlusResumeEqualsStraight) {
  const fs::path base = fresh_dir("half");
  const fs::path spec = write_spec(base);
  ASSERT_EQ(kFinished, run_new(spec.string(), (base / "straight").string(), {}));
  ASSERT_EQ(kFinished, run_new(spec.string(), (base / "split").string(), {"run.duration=4"}));
  ASSERT_EQ(kFinished, run_resume((base / "split").string(), {"run.duration=8"}));
  EXPECT_EQ(slurp(base / "straight" / "series.csv"), slurp(base / "split" / "series.csv"));
  expect_same_state(newest_restart(base / "straight"), newest_restart(base / "split"));
  fs::remove_all(base);
}

TEST(Restart, SigtermThenResumeEqualsStraight) {
  const fs::path base = fresh_dir("sigterm");
  const fs::path spec = write_spec(base);
  ASSERT_EQ(kFinished, run_new(spec.string(), (base / "straight").string(), {"run.duration=12"}));
  const fs::path dir = base / "killed";
  pid_t pid = fork();
  if (pid == 0) {
    execl(SLURRY_BIN, SLURRY_BIN, "run", spec.c_str(), "--out", dir.c_str(), "--set", "run.duration=12",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  // wait until the run has a few rows, then interrupt it mid-run
  for (int i = 0; i < 600; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (fs::exists(dir / "series.csv") && fs::file_size(dir / "series.csv") > 4000) break;
  }
  kill(pid, SIGTERM);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  const int code = WEXITSTATUS(status);
  if (code == kFinished) GTEST_SKIP() << "the run finished before the signal arrived; machine too fast for this check";
  ASSERT_EQ(kInterrupted, code);
  EXPECT_NE(slurp(dir / "progress.json").find("interrupted"), std::string::npos);
  ASSERT_EQ(kFinished, run_resume(dir.string(), {}));
  EXPECT_EQ(slurp(base / "straight" / "series.csv"), slurp(dir / "series.csv"));
  expect_same_state(newest_restart(base / "straight"), newest_restart(dir));
  fs::remove_all(base);
}

// Spreading is coloured by z slabs with a fixed summation order, and every other sum that feeds
// back is serial: 1 and 2 threads give the same bytes (base-case box: 2 slabs, parallel phases).
TEST(Restart, ThreadCountDoesNotChangeResults) {
  const fs::path base = fresh_dir("threads");
  fs::create_directories(base);
  std::ofstream(base / "spec.yaml") << "scene: periodic_settling\nrun:\n  duration: 3\n  progress_every: 1000\n";
  ASSERT_EQ(kFinished, run_new((base / "spec.yaml").string(), (base / "t1").string(), {"run.threads=1"}));
  ASSERT_EQ(kFinished, run_new((base / "spec.yaml").string(), (base / "t2").string(), {"run.threads=2"}));
  EXPECT_EQ(slurp(base / "t1" / "series.csv"), slurp(base / "t2" / "series.csv"));
  expect_same_state(newest_restart(base / "t1"), newest_restart(base / "t2"));
  fs::remove_all(base);
}

// A restart file whose checksum is valid but whose scalar datasets are empty (a writer bug, or a
// file from a broken build) is refused like a corrupt one: resume falls back to the previous file.
TEST(Restart, EmptyScalarDatasetFallsBackToThePreviousFile) {
  const fs::path base = fresh_dir("empty_scalar");
  const fs::path spec = write_spec(base);
  ASSERT_EQ(kFinished, run_new(spec.string(), (base / "straight").string(), {}));
  ASSERT_EQ(kFinished, run_new(spec.string(), (base / "split").string(), {"run.duration=4"}));
  const fs::path newest = newest_restart(base / "split");
  {
    io::H5Writer w(newest.string(), "slurry-restart", 1);
    w.put_i64("step", {});
    w.commit();
  }
  ASSERT_EQ(kFinished, run_resume((base / "split").string(), {"run.duration=8"}));
  EXPECT_EQ(slurp(base / "straight" / "series.csv"), slurp(base / "split" / "series.csv"));
  expect_same_state(newest_restart(base / "straight"), newest_restart(base / "split"));
  fs::remove_all(base);
}
