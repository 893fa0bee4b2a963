// The tables for people, end to end with fake_slurry.py: `campaign results` fits 160 columns for
// every shipped campaign, the answer comes first in status/compare/cost, and submit ends with its
// summary.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "pipe_test_util.hpp"
#include "table.hpp"
#include "util.hpp"

using namespace slurry::pipe;
using pipetest::sh;
namespace fs = std::filesystem;

namespace {

std::string campaign(const pipetest::TempDir& d, const std::string& args, const char* sleep = "0") {
  return fmt::format("cd {} && FAKE_SLURRY_SLEEP={} {} {}", d.path, sleep, pipetest::campaign_cmd(FAKE_SLURRY), args);
}

std::size_t widest_line(const std::string& text) {
  std::istringstream in(text);
  std::string l;
  std::size_t w = 0;
  while (std::getline(in, l)) w = std::max(w, display_width(l));
  return w;
}

std::string first_line(const std::string& text) { return text.substr(0, text.find('\n')); }

}  // namespace

TEST(Views, ResultsFitATerminalForEveryShippedCampaign) {
  pipetest::TempDir d("views_shipped");
  int n = 0;
  for (auto& e : fs::directory_iterator(fs::path(PIPE_SOURCE_DIR) / "campaigns")) {
    if (e.path().extension() != ".yaml") continue;
    ASSERT_EQ(sh(campaign(d, fmt::format("-q submit {} -j 2 --progress-every 0", e.path().string()))), 0) << e.path();
    std::string name = e.path().stem().string();
    ASSERT_EQ(sh(campaign(d, "results " + name + " > results.txt")), 0) << name;
    std::string out = read_file(d.path + "/results.txt");
    EXPECT_LE(widest_line(out), 160u) << name << ":\n" << out;
    EXPECT_EQ(first_line(out).rfind("run  ", 0), 0u) << out;
    EXPECT_NE(out.find(" ± "), std::string::npos) << out;
    ASSERT_EQ(sh(campaign(d, "status " + name + " > status.txt")), 0) << name;
    std::string st = read_file(d.path + "/status.txt");
    EXPECT_LE(widest_line(st), 160u) << name << ":\n" << st;
    EXPECT_EQ(first_line(st).rfind("# campaign " + name + ": ", 0), 0u) << st;
    // --all is the full table: the stable columns, far wider than a terminal.
    ASSERT_EQ(sh(campaign(d, "results " + name + " --all > all.txt")), 0);
    // (a tank campaign's key observable is the power number: its table leads with Np)
    const bool tank = name.rfind("tank_", 0) == 0;
    EXPECT_NE(read_file(d.path + "/all.txt").find(tank ? "tau_int_power_number" : "tau_int_us"), std::string::npos) << name;
    ASSERT_EQ(sh(campaign(d, "results " + name + " --format csv > all.csv")), 0);
    EXPECT_EQ(read_file(d.path + "/all.csv").rfind("run,status,", 0), 0u);
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(Views, AnswerFirstAndSubmitEndsWithItsSummary) {
  pipetest::TempDir d("views_answer");
  pipetest::write(d.path + "/spec.yaml",
                  "name: ans\nbase:\n  run: {duration: 20, sample_every: 0.02, restart_every: 5}\n"
                  "sweep:\n  numerics.lambda_over_d: [1.5, inf]\n  suspension.re_inf: [1.85, 45]\n");
  // stderr piped: plain progress lines, then the summary (re_inf = 45 diverges in the fake solver).
  EXPECT_EQ(sh(campaign(d, "submit spec.yaml -j 2 --progress-every 0.05 2> submit.err", "0.002")), kRunsFailed);
  std::string err = read_file(d.path + "/submit.err");
  EXPECT_NE(err.find("campaign ans: 4 run(s) in "), std::string::npos) << err;
  EXPECT_NE(err.find(": 2 done, 0 not steady, 2 failed (2 diverged)"), std::string::npos) << err;
  EXPECT_NE(err.find("next:    campaign results ans"), std::string::npos) << err;
  EXPECT_EQ(err.find("\033["), std::string::npos) << "terminal escapes in piped output";
  EXPECT_NE(err.find("d/u_inf  ETA"), std::string::npos) << "no per-run progress line:\n" << err;

  EXPECT_EQ(sh(campaign(d, "status ans > status.txt")), kRunsFailed);
  std::string st = read_file(d.path + "/status.txt");
  EXPECT_EQ(first_line(st), "# campaign ans: 4 runs: 2 done, 2 diverged") << st;
  EXPECT_NE(st.find("next: "), std::string::npos) << st;
  EXPECT_NE(st.find("campaign retry ans --failed"), std::string::npos) << st;

  ASSERT_EQ(sh(campaign(d, "results ans > results.txt")), 0);
  std::string res = read_file(d.path + "/results.txt");
  EXPECT_LE(widest_line(res), 160u) << res;
  EXPECT_NE(res.find("diverged at step"), std::string::npos) << "the note names why:\n" << res;

  ASSERT_EQ(sh(campaign(d, "compare ans > compare.txt")), 0);
  std::string cmp = read_file(d.path + "/compare.txt");
  EXPECT_NE(first_line(cmp).find("within 2 standard errors"), std::string::npos) << cmp;
  EXPECT_LE(widest_line(cmp), 160u) << cmp;

  ASSERT_EQ(sh(campaign(d, "cost ans > cost.txt")), 0);
  std::string cost = read_file(d.path + "/cost.txt");
  EXPECT_EQ(first_line(cost).rfind("cheapest on the Pareto front: ", 0), 0u) << cost;
  EXPECT_NE(cost.find("core-s per d/u_inf"), std::string::npos) << cost;
  EXPECT_LE(widest_line(cost), 160u) << cost;
}
