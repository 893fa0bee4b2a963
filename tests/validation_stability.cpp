// Test 7: every corner of phi {0.3, 0.5} x Re_inf {0.1, 10} x d/Delta {0.75, 2} x lambda/d {1, 3}
// with the default numerics (u_inf_lattice: auto) either runs 30 d/u_inf (the fluctuations peak near
// 10) with no NaN, inside the speed guard and near the overlap target, or is refused up front with a
// message that names the knob to turn.
#include <gtest/gtest.h>

#include "scene_helpers.hpp"

using namespace slurry;

struct Corner { double phi, re_inf, d_over_dx, lambda_over_d; };

class StabilityCorner : public ::testing::TestWithParam<Corner> {};

TEST_P(StabilityCorner, RunsOrIsRefused) {
  const auto c = GetParam();
  // A box of 16 d (d/nx = 1/16: nx = 12, 16, 32 cells at d = 0.75, 1, 2 Delta) instead of the base
  // case's 24 d: the corners are in phi, Re_inf, d/Delta and lambda/d, and the smaller periodic box
  // (still 5 kernel widths at lambda = 3 d, about 600 particles) keeps 16 corners x 30 d/u_inf at
  // the default lattice velocity (337 steps per d/u_inf at Re_inf 0.1) to minutes. One thread: ctest
  // runs two tests at once on the two cores.
  const test::ThreadGuard one_thread(1);
  auto spec = test::spec_with({"suspension.d_over_nx=0.0625", fmt::format("suspension.solids_fraction={}", c.phi),
                               fmt::format("suspension.re_inf={}", c.re_inf),
                               fmt::format("numerics.d_over_dx={}", c.d_over_dx),
                               fmt::format("numerics.lambda_over_d={}", c.lambda_over_d)});
  LatticeUnits lu;
  try {
    lu = derive_lattice_units(spec);
  } catch (const SpecError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("numerics."), std::string::npos) << "refusal must name the knob: " << m;
    RecordProperty("outcome", "refused: " + m);
    std::cout << "refused up front: " << m << "\n";
    return;
  }
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  const auto steps = std::llround(30 * lu.steps_per_time_unit);
  double max_u = 0, max_overlap = 0;
  for (long i = 1; i <= steps && scene.failure().empty(); ++i) {
    scene.step_as_scheduled();
    if (i % lu.sample_interval == 0) {
      const Sample s = scene.sample();
      max_u = std::max(max_u, s.max_u_lattice), max_overlap = std::max(max_overlap, s.max_overlap_d);
    }
  }
  EXPECT_TRUE(scene.failure().empty()) << scene.failure();
  EXPECT_LT(max_u, spec.speed_guard);
  // auto aims the peak overlap at numerics.overlap_target (1e-2 d) with a model fitted at the base
  // case; at the corners it must hold to within 2x (the paper's figure is below 1e-2 d).
  EXPECT_LT(max_overlap, 2 * spec.overlap_target);
  std::cout << fmt::format("ran 30 d/u_inf: u_inf_lattice = {:.4g} ({}), tau = {:.4f}, max |u| = {:.4f} Delta/Delta_t "
                           "(guard {}), max overlap {:.4f} d (expected {:.4f})\n", lu.u_inf, lu.u_inf_limit, lu.tau, max_u,
                           spec.speed_guard, max_overlap, lu.expected_peak_overlap);
  RecordProperty("outcome", fmt::format("ran, u_inf {:.4g}, tau {:.4f}, max_u {:.4f}, overlap {:.4f}", lu.u_inf, lu.tau,
                                        max_u, max_overlap));
}

static std::vector<Corner> corners() {
  std::vector<Corner> v;
  for (double phi : {0.3, 0.5})
    for (double re : {0.1, 10.0})
      for (double d : {0.75, 2.0})
        for (double l : {1.0, 3.0}) v.push_back({phi, re, d, l});
  return v;
}

INSTANTIATE_TEST_SUITE_P(Extremes, StabilityCorner, ::testing::ValuesIn(corners()), [](const auto& info) {
  const auto& c = info.param;
  return fmt::format("phi{}_re{}_d{}_lambda{}", int(c.phi * 100), int(c.re_inf * 10), int(c.d_over_dx * 100),
                     int(c.lambda_over_d));
});

// A refused corner is not a dead end: the window the refusal quotes runs. phi = 0.3, Re_inf = 0.1,
// d = 0.75 Delta, lambda = d (least smooth phi_c), asked for at u_inf_lattice 0.02 (an explicit value
// outside the window is refused), run at 95% of the largest accepted u_inf_lattice.
TEST(StabilityWindow, RefusedCornerRunsInsideTheQuotedWindow) {
  auto probe = test::spec_with({"suspension.solids_fraction=0.3", "suspension.re_inf=0.1", "numerics.d_over_dx=0.75",
                                "numerics.lambda_over_d=1", "numerics.u_inf_lattice=0.02"});
  EXPECT_THROW(derive_lattice_units(probe), SpecError);
  const VelocityWindow w = stable_u_inf_window(probe);
  ASSERT_LT(w.lo, w.hi);
  auto spec = test::spec_with({"suspension.solids_fraction=0.3", "suspension.re_inf=0.1", "numerics.d_over_dx=0.75",
                               "numerics.lambda_over_d=1", fmt::format("numerics.u_inf_lattice={}", 0.95 * w.hi)});
  const LatticeUnits lu = derive_lattice_units(spec);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  double max_overlap = 0;
  const auto steps = std::llround(5 * lu.steps_per_time_unit);
  for (long i = 1; i <= steps && scene.failure().empty(); ++i) {
    scene.step();
    if (i % lu.sample_interval == 0) max_overlap = std::max(max_overlap, scene.sample().max_overlap_d);
  }
  EXPECT_TRUE(scene.failure().empty()) << scene.failure();
  // the paper's figure is 1e-2 d; the window is set from single-particle estimates, so allow 2x
  EXPECT_LT(max_overlap, 0.02);
  std::cout << fmt::format("u_inf_lattice = {:.4g}: ran 5 d/u_inf, max overlap {:.3g} d\n", 0.95 * w.hi, max_overlap);
}
