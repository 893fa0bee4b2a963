// Campaign-spec expansion: product, zip, exclude; refusals with key path and line.
#include <gtest/gtest.h>

#include "campaign_spec.hpp"
#include "identity.hpp"
#include "util.hpp"

using namespace slurry::pipe;

namespace {
std::string error_of(const std::string& yaml) {
  try {
    parse_campaign(yaml, "spec.yaml");
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Expansion, ProductOfAxesLastVariesFastest) {
  auto c = parse_campaign(
      "name: t\nbase: {suspension: {solids_fraction: 0.3}}\nsweep:\n  numerics.d_over_dx: [2, 1, 0.75]\n"
      "  numerics.lambda_over_d: [1, 1.5, 2, 3, inf]\n",
      "t.yaml");
  auto runs = expand(c);
  ASSERT_EQ(runs.size(), 15u);
  EXPECT_EQ(runs[0].spec.at("numerics.d_over_dx"), "2");
  EXPECT_EQ(runs[0].spec.at("numerics.lambda_over_d"), "1");
  EXPECT_EQ(runs[4].spec.at("numerics.lambda_over_d"), "inf");
  EXPECT_EQ(runs[5].spec.at("numerics.d_over_dx"), "1");
  EXPECT_EQ(runs[14].spec.at("numerics.d_over_dx"), "0.75");
  EXPECT_EQ(runs[0].spec.at("suspension.solids_fraction"), "0.3");      // base
  EXPECT_EQ(runs[0].spec.at("suspension.re_inf"), "1.85");              // schema default
  EXPECT_EQ(runs[7].params.size(), 2u);
  for (std::size_t i = 0; i < runs.size(); ++i) EXPECT_EQ(runs[i].idx, i);
}

TEST(Expansion, ZipGroupsVaryTogether) {
  auto c = parse_campaign(
      "name: t\nsweep:\n  run.seed: [1, 2]\nzip:\n  - suspension.solids_fraction: [0.3, 0.4, 0.5]\n"
      "    suspension.re_inf: [0.1, 1, 10]\n",
      "t.yaml");
  auto runs = expand(c);
  ASSERT_EQ(runs.size(), 6u);
  for (auto& r : runs) {
    if (r.spec.at("suspension.solids_fraction") == "0.3") EXPECT_EQ(r.spec.at("suspension.re_inf"), "0.1");
    if (r.spec.at("suspension.solids_fraction") == "0.5") EXPECT_EQ(r.spec.at("suspension.re_inf"), "10");
  }
}

TEST(Expansion, ExcludeDropsMatchingRuns) {
  auto c = parse_campaign(
      "name: t\nsweep:\n  numerics.d_over_dx: [2, 1, 0.75]\n  numerics.lambda_over_d: [1, 1.5, inf]\n"
      "exclude:\n  - {numerics.d_over_dx: 0.75, numerics.lambda_over_d: 1}\n  - {numerics.lambda_over_d: [inf], numerics.d_over_dx: [2, 1]}\n",
      "t.yaml");
  auto runs = expand(c);
  ASSERT_EQ(runs.size(), 9u - 1u - 2u);
  for (auto& r : runs) {
    EXPECT_FALSE(r.spec.at("numerics.d_over_dx") == "0.75" && r.spec.at("numerics.lambda_over_d") == "1");
    if (r.spec.at("numerics.lambda_over_d") == "inf") EXPECT_EQ(r.spec.at("numerics.d_over_dx"), "0.75");
  }
}

TEST(Expansion, UnknownCampaignKeyNamesLineAndSuggestion) {
  std::string e = error_of("name: t\nsweeps:\n  run.seed: [1]\n");
  EXPECT_NE(e.find("spec.yaml:2:"), std::string::npos) << e;
  EXPECT_NE(e.find("'sweeps'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'sweep'"), std::string::npos) << e;
}

TEST(Expansion, UnknownRunKeyNamesPathLineAndClosestKey) {
  std::string e = error_of("name: t\nbase:\n  suspension:\n    solid_fraction: 0.3\n");
  EXPECT_NE(e.find("spec.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("suspension.solid_fraction"), std::string::npos) << e;
  EXPECT_NE(e.find("suspension.solids_fraction"), std::string::npos) << e;
  e = error_of("name: t\nsweep:\n  numerics.lamda_over_d: [1]\n");
  EXPECT_NE(e.find("spec.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("numerics.lambda_over_d"), std::string::npos) << e;
}

TEST(Expansion, TypeAndRangeErrorsAreRefused) {
  // the schema's range covers both couplings (0.75-2 unresolved, 8-24 resolved); the solver refuses a
  // value outside its mode's range when submit asks it about each run (ShippedCampaignsAreValid)
  std::string e = error_of("name: t\nsweep:\n  numerics.d_over_dx: [1, 30]\n");
  EXPECT_NE(e.find("spec.yaml:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("outside [0.75, 24]"), std::string::npos) << e;
  e = error_of("name: t\nbase: {physics: {contacts: maybe}}\n");
  EXPECT_NE(e.find("not a boolean"), std::string::npos) << e;
  e = error_of("name: t\nbase: {physics: {drag: {reynolds: hydraulic}}}\n");
  EXPECT_NE(e.find("interstitial"), std::string::npos) << e;
  e = error_of("name: t\nbase: {run: {seed: 1.5}}\n");
  EXPECT_NE(e.find("not an integer"), std::string::npos) << e;
  EXPECT_NE(error_of("sweep: {}\n").find("missing required key 'name'"), std::string::npos);
  EXPECT_NE(error_of("name: t\nzip:\n  - {run.seed: [1, 2], suspension.re_inf: [1]}\n").find("zip list"), std::string::npos);
  EXPECT_NE(error_of("name: t\nsweep: {run.seed: [1]}\nzip:\n  - {run.seed: [2]}\n").find("swept twice"), std::string::npos);
}

TEST(Expansion, ShippedCampaignsParse) {
  for (auto [f, n] : {std::pair{"base_case", 15u}, {"parameter_study", 15u}, {"quick", 2u}}) {
    auto c = load_campaign(std::string(PIPE_SOURCE_DIR) + "/campaigns/" + f + ".yaml");
    EXPECT_EQ(expand(c).size(), n) << f;
  }
}

// Campaigns of the tank expand like the box's: a sweep of a tank key gives one run per point,
// each with its own id (the tank's keys are its physics).
TEST(Expansion, TankCampaignsExpand) {
  const auto c = parse_campaign("name: t\nbase: {scene: stirred_tank, tank: {solids_fraction: 0.1}}\n"
                                "sweep: {tank.reynolds: [400, 800]}\n", "t.yaml");
  const auto runs = expand(c);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].spec.at("scene"), "stirred_tank");
  EXPECT_NE(run_id(runs[0].spec, "v1"), run_id(runs[1].spec, "v1"));
}
