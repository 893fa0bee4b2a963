// `campaign calibrate`: the argmin of the norm per d/Delta on runs built to deviate from a resolved
// set by a known profile in lambda/d, the norm's value and error, seed averaging, weights, and the
// default choice of the resolved set (shared with `campaign cost`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "calibrate.hpp"
#include "pipe_test_util.hpp"
#include "report.hpp"
#include "util.hpp"

using namespace slurry::pipe;
using pipetest::fake_run;
using pipetest::FakeStats;

namespace {

// A resolved set at the base point (phi 0.35, Re_inf 1.85, rho_s/rho 4): observable -> value, error.
const std::map<std::string, std::pair<double, double>> kRef{
    {"us", {0.135, 0.002}}, {"us_seen", {0.15, 0.002}}, {"ux", {0.1, 0.001}},
    {"uyz", {0.05, 0.001}}, {"upx", {0.08, 0.001}},    {"upyz", {0.04, 0.001}}};

BenchmarkSet ref_set(const std::string& name, const std::string& source, const std::string& phi = "0.35",
                     const std::vector<std::string>& skip = {}) {
  std::string y = fmt::format("name: {}\nkind: resolved_simulation\nsource: \"{}\"\nentries:\n", name, source);
  for (auto& [o, ve] : kRef)
    if (std::find(skip.begin(), skip.end(), o) == skip.end())
      y += fmt::format("  - {{match: {{suspension.solids_fraction: {}, suspension.re_inf: 1.85, suspension.density_ratio: 4}}, "
                       "observable: {}, value: {}, error: {}}}\n", phi, o, ve.first, ve.second);
  return parse_benchmark(y, name + ".yaml");
}

// The run's observables: the reference times (1 + dev(o)), with the reference's relative error.
FakeStats deviating(const std::map<std::string, double>& dev) {
  FakeStats s;
  for (auto& [o, ve] : kRef) {
    double d = dev.count(o) ? dev.at(o) : 0.0;
    s[o] = {ve.first * (1 + d), ve.second * (1 + d)};
  }
  return s;
}

// Slopes of the constructed deviation per unit of lambda/d away from the best width, and a
// constant offset of us that no width removes.
const std::map<std::string, double> kSlope{{"us", 0.2}, {"ux", -0.1}, {"uyz", 0.05}, {"upx", 0.15}, {"upyz", -0.3}};
constexpr double kOffsetUs = 0.01;

std::map<std::string, double> profile(double lam, double best) {
  std::map<std::string, double> d;
  for (auto& [o, a] : kSlope) d[o] = a * (lam - best) + (o == "us" ? kOffsetUs : 0.0);
  return d;
}

double cell(const Table& t, std::size_t row, const std::string& col) { return std::stod(t.rows[row][t.col(col)]); }

}  // namespace

TEST(Calibrate, TheArgminPerResolutionIsTheConstructedBestWidth) {
  pipetest::TempDir t("calibrate_argmin");
  Db db(t.path + "/c.db");
  const std::map<std::string, double> best{{"1", 2.0}, {"2", 1.5}};  // d/Delta -> lambda/d of least deviation
  const std::vector<double> lams{1, 1.5, 2, 3};
  for (auto& [res, lam_best] : best)
    for (double lam : lams)
      fake_run(db, "u", {{"numerics.d_over_dx", res}, {"numerics.lambda_over_d", fmt_num(lam)}},
               deviating(profile(lam, lam_best)), 10 * std::pow(std::stod(res), 4) + lam);
  Calibration c = calibrate(load_views(db, "u"), {ref_set("slurry_test", "slurry (this project)")}, "", default_weights());
  EXPECT_EQ(c.set, "slurry_test");
  EXPECT_TRUE(c.left_out.empty());
  ASSERT_EQ(c.table.rows.size(), best.size() * lams.size());
  int n_best = 0;
  for (std::size_t i = 0; i < c.table.rows.size(); ++i) {
    const auto& r = c.table.rows[i];
    const std::string res = r[c.table.col("numerics.d_over_dx")];
    const double lam = cell(c.table, i, "numerics.lambda_over_d");
    double s = 0;  // the norm over the five weighted observables, weights 1
    for (auto& [o, d] : profile(lam, best.at(res))) s += d * d;
    EXPECT_NEAR(cell(c.table, i, "norm_pct"), 100 * std::sqrt(s / kSlope.size()), 5e-3 * 100 * std::sqrt(s / kSlope.size()))
        << "d/Delta " << res << " lambda/d " << lam;
    EXPECT_NEAR(cell(c.table, i, "dev_us_pct"), 100 * profile(lam, best.at(res)).at("us"), 0.05);
    EXPECT_NEAR(cell(c.table, i, "core_s_per_d_over_u_inf"), 10 * std::pow(std::stod(res), 4) + lam, 1e-3);
    EXPECT_GT(cell(c.table, i, "norm_err_pct"), 0);
    const bool is_best = r[c.table.col("best")] == "yes";
    EXPECT_EQ(is_best, lam == best.at(res)) << "d/Delta " << res << " lambda/d " << lam;
    n_best += is_best;
  }
  EXPECT_EQ(n_best, 2);
  const std::string head = calibrate_headline(c);
  EXPECT_NE(head.find("best at d/Delta = 1: lambda/d = 2 "), std::string::npos) << head;
  EXPECT_NE(head.find("best at d/Delta = 2: lambda/d = 1.5 "), std::string::npos) << head;
  EXPECT_NE(head.find("us 1, ux 1, uyz 1, upx 1, upyz 1"), std::string::npos) << "the weights are printed:\n" << head;
  // The report carries the same answer.
  const std::string md = read_file(write_report("u", load_views(db, "u"), {ref_set("slurry_test", "slurry")}, t.path + "/report"));
  EXPECT_NE(md.find("## Calibration of lambda/d"), std::string::npos);
  EXPECT_NE(md.find("best at d/Delta = 2: lambda/d = 1.5 "), std::string::npos) << md;
}

TEST(Calibrate, OneWeightedObservableGivesItsDeviationAndError) {
  pipetest::TempDir t("calibrate_one");
  Db db(t.path + "/c.db");
  fake_run(db, "u", {{"numerics.lambda_over_d", "3"}}, deviating({{"us", 0.08}, {"ux", 0.5}}));
  Calibration c = calibrate(load_views(db, "u"), {ref_set("slurry_test", "slurry")}, "slurry_test", parse_weights("us=2"));
  ASSERT_EQ(c.table.rows.size(), 1u);
  EXPECT_NEAR(cell(c.table, 0, "norm_pct"), 8.0, 0.01);  // ux's 50% has weight 0
  // Its standard error: of (x - r)/r with x = 1.08 r, err(x) = 1.08 err(r).
  const double r = kRef.at("us").first, e = kRef.at("us").second;
  EXPECT_NEAR(cell(c.table, 0, "norm_err_pct"), 100 * std::hypot(1.08 * e, 1.08 * e) / r, 0.01);
}

TEST(Calibrate, SeedsAreAveragedBeforeTheNorm) {
  pipetest::TempDir t("calibrate_seeds");
  Db db(t.path + "/c.db");
  fake_run(db, "s", {{"numerics.lambda_over_d", "1"}, {"run.seed", "1"}}, deviating({{"us", 0.1}}));
  fake_run(db, "s", {{"numerics.lambda_over_d", "1"}, {"run.seed", "2"}}, deviating({{"us", -0.1}}));
  fake_run(db, "s", {{"numerics.lambda_over_d", "3"}, {"run.seed", "1"}}, deviating({{"us", 0.05}}));
  Calibration c = calibrate(load_views(db, "s"), {ref_set("slurry_test", "slurry")}, "", default_weights());
  ASSERT_EQ(c.table.rows.size(), 2u);
  EXPECT_EQ(c.table.rows[0][c.table.col("runs")], "2");
  EXPECT_EQ(c.table.rows[0][c.table.col("points")], "1");
  EXPECT_LT(std::abs(cell(c.table, 0, "norm_pct")), 1e-6);  // +10% and -10% average out
  EXPECT_NEAR(cell(c.table, 1, "norm_pct"), 5.0 / std::sqrt(5.0), 0.01);
  EXPECT_EQ(c.table.rows[0][c.table.col("best")], "yes");
}

TEST(Calibrate, ObservablesTheSetLacksAreLeftOutAndNamed) {
  pipetest::TempDir t("calibrate_left_out");
  Db db(t.path + "/c.db");
  fake_run(db, "u", {{"numerics.lambda_over_d", "3"}}, deviating({{"upyz", 0.9}, {"us", 0.1}}));
  Calibration c = calibrate(load_views(db, "u"), {ref_set("slurry_test", "slurry", "0.35", {"upyz"})}, "", default_weights());
  EXPECT_EQ(c.left_out, std::vector<std::string>{"upyz"});
  EXPECT_EQ(c.table.col("dev_upyz_pct"), -1);
  EXPECT_NEAR(cell(c.table, 0, "norm_pct"), 10.0 / std::sqrt(4.0), 0.01);
  EXPECT_NE(calibrate_headline(c).find("left out: upyz"), std::string::npos);
  EXPECT_THROW(calibrate(load_views(db, "u"), {ref_set("slurry_test", "slurry")}, "", parse_weights("uz=1")), UsageError);
}

TEST(Calibrate, WeightsAreCheckedWithTheAllowedValuesNamed) {
  EXPECT_EQ(parse_weights(" us = 2 , upx=0.5").size(), 2u);
  EXPECT_EQ(parse_weights("us=2,upx=0.5")[1], (std::pair<std::string, double>{"upx", 0.5}));
  for (const char* bad : {"uss=1", "us=-1", "us=x", "us", "us=0", "us=1,us=2", "us=inf"})
    EXPECT_THROW(parse_weights(bad), UsageError) << bad;
  try {
    parse_weights("upq=1");
    FAIL();
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'upq' (did you mean 'upx'? allowed: us, us_seen"), std::string::npos) << e.what();
  }
}

TEST(Calibrate, ThisProjectsResolvedSetComesFirstForCalibrateAndCost) {
  pipetest::TempDir t("calibrate_default");
  Db db(t.path + "/c.db");
  fake_run(db, "u", {{"numerics.lambda_over_d", "3"}}, deviating({{"us", 0.1}}));
  auto v = load_views(db, "u");
  const std::vector<BenchmarkSet> both{ref_set("paper_resolved", "the paper, Sec. 3.1"), ref_set("zz_own", "slurry campaign x"),
                                       ref_set("elsewhere", "someone else")};
  auto order = resolved_preference(both);
  ASSERT_EQ(order.size(), 3u);
  EXPECT_EQ(order[0]->name, "zz_own");
  EXPECT_EQ(order[1]->name, "paper_resolved");
  EXPECT_EQ(calibrate(v, both, "", default_weights()).set, "zz_own");
  Table cost = cost_table(v, both, "");
  ASSERT_EQ(cost.rows.size(), 1u);
  EXPECT_EQ(cost.rows[0][cost.col("benchmark")], "zz_own");
  // Where this project's set has no entry for the run's point, the paper's is used.
  const std::vector<BenchmarkSet> other_point{ref_set("paper_resolved", "paper"), ref_set("zz_own", "slurry", "0.3")};
  EXPECT_EQ(calibrate(v, other_point, "", default_weights()).set, "paper_resolved");
  EXPECT_EQ(cost_table(v, other_point, "").rows[0][cost.col("benchmark")], "paper_resolved");
  EXPECT_THROW(calibrate(v, {ref_set("zz_own", "slurry", "0.3")}, "", default_weights()), UsageError);
  EXPECT_THROW(calibrate(v, both, "zz_ow", default_weights()), UsageError);
}

TEST(Calibrate, CommandLineFormats) {
  pipetest::TempDir t("calibrate_cli");
  {
    Db db(t.path + "/c.db");
    fake_run(db, "u", {{"numerics.lambda_over_d", "3"}}, deviating({{"us", 0.1}}));
    fake_run(db, "u", {{"numerics.lambda_over_d", "1"}}, deviating({{"us", 0.2}}));
  }
  std::string y = "name: own\nkind: resolved_simulation\nsource: slurry\nentries:\n";
  for (auto& [o, ve] : kRef) y += fmt::format("  - {{match: {{suspension.solids_fraction: 0.35}}, observable: {}, value: {}, error: {}}}\n", o, ve.first, ve.second);
  std::filesystem::create_directories(t.path + "/b");
  pipetest::write(t.path + "/b/own.yaml", y);
  auto campaign = [&](const std::string& args) {
    return pipetest::sh(fmt::format("cd {} && {} --db c.db --benchmarks b calibrate u {} > out.txt 2>>err.log", t.path,
                                    CAMPAIGN_EXE, args));
  };
  ASSERT_EQ(campaign(""), kOk);
  std::string out = read_file(t.path + "/out.txt");
  EXPECT_EQ(out.rfind("norm: weighted RMS of the relative deviations", 0), 0u) << out;
  EXPECT_NE(out.find("best at d/Delta = 1: lambda/d = 3 "), std::string::npos) << out;
  for (const char* f : {"csv", "json", "md"}) {
    ASSERT_EQ(campaign(std::string("--format ") + f), kOk) << f;
    EXPECT_NE(read_file(t.path + "/out.txt").find("norm_err_pct"), std::string::npos) << f;
  }
  EXPECT_EQ(campaign("--format xml"), kUsage);
  EXPECT_EQ(campaign("--weights us=-1"), kUsage);
  EXPECT_NE(read_file(t.path + "/err.log").find("--weights: 'us=-1'"), std::string::npos);
}
