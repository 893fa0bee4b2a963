// Benchmarks: eq. A3 roots (PHYSICS.md Sec. 4), correlations, shipped data files and matching.
#include <gtest/gtest.h>

#include <cmath>

#include "benchmarks.hpp"

using namespace slurry::pipe;

TEST(Benchmarks, A3UniformMappingRootsAtTheBaseCase) {
  EXPECT_NEAR(a3_uniform_mapping(0.35, 1.85, 2.65, true), 0.1528, 5e-5);   // interstitial Re (paper: 0.153)
  EXPECT_NEAR(a3_uniform_mapping(0.35, 1.85, 2.65, false), 0.1558, 5e-5);  // superficial Re
  // Stokes limit: x -> (1-phi)^(beta+2).
  EXPECT_NEAR(a3_uniform_mapping(0.35, 1e-8, 2.65, true), std::pow(0.65, 4.65), 1e-6);
}

TEST(Benchmarks, Correlations) {
  EXPECT_DOUBLE_EQ(richardson_zaki_n(0.1), 4.65);
  EXPECT_NEAR(richardson_zaki_n(1.85), 4.45 * std::pow(1.85, -0.1), 1e-12);
  EXPECT_NEAR(rowe_n(1e-6), 4.7, 1e-3);
  EXPECT_NEAR(rowe_n(1e6), 0.41 / 0.175, 0.05);
  // Garside & Al-Dibouni: Stokes limit eps^4.14, high Re limit B.
  EXPECT_NEAR(garside_al_dibouni(0.35, 1e-9), std::pow(0.65, 4.14), 1e-9);
  EXPECT_NEAR(garside_al_dibouni(0.35, 1e9), 0.8 * std::pow(0.65, 1.28), 1e-6);
}

TEST(Benchmarks, ShippedFilesLoadAndMatch) {
  auto sets = load_benchmarks(std::string(PIPE_SOURCE_DIR) + "/reports/benchmarks");
  ASSERT_GE(sets.size(), 4u);
  FlatSpec base = resolve({});
  FlatSpec uni = base;
  uni["numerics.lambda_over_d"] = "inf";
  for (auto& s : sets) {
    EXPECT_FALSE(s.source.empty()) << s.name;
    auto refs = references_for(s, base);
    if (s.name == "paper_resolved") {
      ASSERT_EQ(refs.size(), 1u);
      EXPECT_EQ(refs[0].observable, "us");
      EXPECT_DOUBLE_EQ(refs[0].value, 0.135);
    }
    if (s.name == "uniform_mapping_a3") {
      EXPECT_TRUE(refs.empty());  // lambda = 1.5: not uniform mapping
      auto r = references_for(s, uni);
      ASSERT_EQ(r.size(), 1u);
      EXPECT_NEAR(r[0].value, 0.1528, 5e-5);
      FlatSpec sup = uni;
      sup["physics.drag.reynolds"] = "superficial";
      EXPECT_NEAR(references_for(s, sup)[0].value, 0.1558, 5e-5);
    }
  }
  FlatSpec other = base;
  other["suspension.solids_fraction"] = "0.3";
  for (auto& s : sets)
    if (s.name == "paper_resolved") EXPECT_TRUE(references_for(s, other).empty());
}

TEST(Benchmarks, UnknownKeysAreRefused) {
  EXPECT_THROW(parse_benchmark("name: x\nentrys: []\n", "x.yaml"), std::exception);
  EXPECT_THROW(parse_benchmark("name: x\nentries:\n  - {match: {suspension.phi: 0.3}, value: 1}\n", "x.yaml"), std::exception);
}
