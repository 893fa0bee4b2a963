// Test 4: total momentum stays at zero with the remedy of PHYSICS.md Sec. 5, and the drift it
// removes is there without it; liquid mass drift is bounded.
#include <gtest/gtest.h>

#include "scene_helpers.hpp"

using namespace slurry;

namespace {
struct MomentumRun { double max_abs_momentum, final_momentum, min_mass, max_mass; };
MomentumRun run_base_case(const char* remedy, double duration) {
  auto spec = test::spec_with({std::string("physics.momentum_remedy=") + remedy});
  auto lu = derive_lattice_units(spec);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  MomentumRun r{0, 0, 1, 1};
  const auto steps = std::llround(duration * lu.steps_per_time_unit);
  for (long i = 1; i <= steps; ++i) {
    scene.step();
    EXPECT_TRUE(scene.failure().empty()) << scene.failure();
    if (i % lu.sample_interval) continue;
    const Sample s = scene.sample();
    r.max_abs_momentum = std::max(r.max_abs_momentum, std::abs(s.momentum[0]));
    r.final_momentum = s.momentum[0];
    r.min_mass = std::min(r.min_mass, s.liquid_mass), r.max_mass = std::max(r.max_mass, s.liquid_mass);
  }
  return r;
}
}  // namespace

TEST(Momentum, RemedyKeepsTotalMomentumAtZero) {
  const MomentumRun on = run_base_case("liquid_impulse", 40);
  // momentum is normalised by total mass and u_inf: 1e-3 means the box moves at 0.1% of u_inf,
  // two orders below the slip (0.15); the deadbeat correction leaves only the last step's drift.
  EXPECT_LT(on.max_abs_momentum, 1e-3);
  // liquid mass: the mass source is not discretely conservative; 1% over 40 d/u_inf bounds it
  EXPECT_GT(on.min_mass, 0.99);
  EXPECT_LT(on.max_mass, 1.01);
  RecordProperty("max_abs_momentum_remedy_on", std::to_string(on.max_abs_momentum));
}

TEST(Momentum, DriftIsThereWithoutRemedy) {
  const MomentumRun off = run_base_case("none", 40);
  // PHYSICS.md Sec. 5: a steady drift in -x carrying the box to several u_inf within a few hundred
  // d/u_inf; after 40 d/u_inf it must exceed 0.1 u_inf (measured ~1 u_inf), i.e. 100x the bound above
  EXPECT_LT(off.final_momentum, -0.1);
  RecordProperty("final_momentum_remedy_off", std::to_string(off.final_momentum));
}
