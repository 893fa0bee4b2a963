// Test 3: uniform mapping (lambda = inf) reproduces the hindered-settling root of eq. A3.
#include <gtest/gtest.h>

#include "scene_helpers.hpp"

using namespace slurry;

struct A3Case { double phi, re_inf; const char* reynolds; };
class UniformMapping : public ::testing::TestWithParam<A3Case> {};

TEST_P(UniformMapping, SlipEqualsA3Root) {
  const auto c = GetParam();
  const bool superficial = std::string(c.reynolds) == "superficial";
  std::vector<std::string> keys = {"numerics.lambda_over_d=inf", fmt::format("suspension.solids_fraction={}", c.phi),
                                    fmt::format("suspension.re_inf={}", c.re_inf),
                                    std::string("physics.drag.reynolds=") + c.reynolds};
  // at Re_inf = 0.1 the default lattice velocity is refused (contacts, lubrication): use the window
  const double u = std::min(0.02, 0.95 * stable_u_inf_window(test::spec_with(keys)).hi);
  keys.push_back(fmt::format("numerics.u_inf_lattice={}", u));
  auto spec = test::spec_with(keys);
  auto lu = derive_lattice_units(spec);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  // relaxation to the steady slip takes a few particle response times; 10 d/u_inf is ample
  const auto steps = std::llround(10 * lu.steps_per_time_unit);
  for (long i = 0; i < steps; ++i) scene.step();
  ASSERT_TRUE(scene.failure().empty()) << scene.failure();
  const Sample s = scene.sample();
  // the root uses the actual phi of the integer particle count (differs from the nominal by < 1e-4)
  const double root = test::a3_root(lu.solids_fraction, c.re_inf, 2.65, superficial);
  // 1%: the bound. The remaining error is the O(u^2) compressibility of the LBM and the
  // discrete drag update; with uniform mapping there are no fluctuations, so us = us_seen.
  EXPECT_NEAR(s.us / root, 1.0, 0.01) << "us = " << s.us << ", A3 root = " << root;
  EXPECT_NEAR(s.us_seen / root, 1.0, 0.01);
  EXPECT_LT(s.ux, 1e-6);  // uniform mapping: no fluctuations
  RecordProperty("us", std::to_string(s.us));
  RecordProperty("a3_root", std::to_string(root));
}

TEST(UniformMapping, BaseCaseRootsMatchPhysicsNotes) {
  // PHYSICS.md Sec. 4: 0.1528 (interstitial) and 0.1558 (superficial) at the base case
  EXPECT_NEAR(test::a3_root(0.35, 1.85, 2.65, false), 0.1528, 5e-5);
  EXPECT_NEAR(test::a3_root(0.35, 1.85, 2.65, true), 0.1558, 5e-5);
}

INSTANTIATE_TEST_SUITE_P(
    Corners, UniformMapping,
    ::testing::Values(A3Case{0.35, 1.85, "interstitial"}, A3Case{0.35, 1.85, "superficial"},
                      A3Case{0.3, 0.1, "interstitial"}, A3Case{0.3, 10, "interstitial"},
                      A3Case{0.5, 0.1, "interstitial"}, A3Case{0.5, 10, "interstitial"},
                      A3Case{0.5, 10, "superficial"}),
    [](const auto& info) {
      return fmt::format("phi{}_re{}_{}", int(info.param.phi * 100), int(info.param.re_inf * 10), info.param.reynolds);
    });
