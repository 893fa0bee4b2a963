// numerics.u_inf_lattice: auto (issue 21): the largest lattice velocity that meets every stability
// limit and numerics.overlap_target, capped at 0.05, with the binding limit named; explicit values
// keep their refusals; every point of the paper's Figs. 5-6 runs with the default numerics.
#include <gtest/gtest.h>

#include "scene_helpers.hpp"

using namespace slurry;

namespace {
LatticeUnits units(std::vector<std::string> overrides) { return derive_lattice_units(test::spec_with(overrides)); }
}  // namespace

// The base case: the overlap target binds; the model's estimate at the chosen u is the target, and a
// 1% larger u would exceed it; every other limit passes there.
TEST(UInfAuto, BaseCaseIsSetByTheOverlapTargetAndMeetsEveryLimit) {
  const RunSpec spec = test::spec_with({});
  ASSERT_TRUE(spec.u_inf_auto);  // the default
  const LatticeUnits lu = derive_lattice_units(spec);
  EXPECT_EQ(lu.u_inf_limit, "overlap_target");
  EXPECT_NEAR(lu.expected_peak_overlap, spec.overlap_target, 1e-9);
  EXPECT_GT(expected_peak_overlap(spec, lu, 1.01 * lu.u_inf), spec.overlap_target);
  // the value: 0.0067 (3x the steps of 0.02; PHYSICS.md Sec. 6 found ~0.02 from the weight alone,
  // but the peak overlap comes from collisions as much as from stacked weight)
  EXPECT_GT(lu.u_inf, 0.0062);
  EXPECT_LT(lu.u_inf, 0.0072);
  EXPECT_LE(lu.weight_overlap, spec.max_weight_overlap);
  EXPECT_LE(lu.lubrication_damping, spec.max_lubrication_damping);
  EXPECT_GE(lu.tau - 0.5, spec.min_tau_margin);
  // the same spec with that value given explicitly derives the same lattice
  const LatticeUnits given = units({fmt::format("numerics.u_inf_lattice={:.17g}", lu.u_inf)});
  EXPECT_EQ(given.u_inf, lu.u_inf);
  EXPECT_EQ(given.u_inf_limit, "given");
  EXPECT_EQ(given.total_steps, lu.total_steps);
}

// Trading overlap for speed: a looser target gives a larger u until the ceiling (0.05) binds; with
// contacts off nothing but the lubrication and the ceiling limit it.
TEST(UInfAuto, LooserTargetsGiveLargerVelocitiesUpToTheCeiling) {
  double last = 0;
  for (double target : {0.005, 0.01, 0.02, 0.05}) {
    const LatticeUnits lu = units({fmt::format("numerics.overlap_target={}", target)});
    EXPECT_GT(lu.u_inf, last) << target;
    last = lu.u_inf;
  }
  const LatticeUnits ceiling = units({"numerics.overlap_target=0.2", "physics.lubrication=false"});
  EXPECT_EQ(ceiling.u_inf, 0.05);
  EXPECT_EQ(ceiling.u_inf_limit, "ceiling");
}

// Re_inf = 0.1: the saturated lubrication's damping binds (u <= 3 / damping per unit u); the issue's
// example, Re_inf 0.5 at phi 0.4, was refused with the former default 0.02 and runs now.
TEST(UInfAuto, LowReynoldsIsSetByTheLubricationAndTheFormerRefusalRuns) {
  const LatticeUnits lu = units({"suspension.re_inf=0.1"});
  EXPECT_EQ(lu.u_inf_limit, "max_lubrication_damping");
  EXPECT_NEAR(lu.lubrication_damping, 3.0, 1e-9);
  EXPECT_THROW(units({"suspension.re_inf=0.5", "suspension.solids_fraction=0.4", "numerics.u_inf_lattice=0.02"}),
               SpecError);
  EXPECT_NO_THROW(units({"suspension.re_inf=0.5", "suspension.solids_fraction=0.4"}));
}

// Every point of the paper's Figs. 5-6 (d/Delta {0.75, 1, 2} x lambda/d {1, 1.5, 2, 3, inf} at the
// base case; phi {0.3 .. 0.5} x Re_inf {0.1, 1, 10} at d = Delta) is accepted with the defaults.
TEST(UInfAuto, EveryPointOfFigures5And6IsAcceptedWithTheDefaults) {
  for (double d : {0.75, 1.0, 2.0})
    for (const char* l : {"1", "1.5", "2", "3", "inf"})
      EXPECT_NO_THROW(units({fmt::format("numerics.d_over_dx={}", d), fmt::format("numerics.lambda_over_d={}", l)}))
          << d << " " << l;
  for (double phi : {0.3, 0.35, 0.4, 0.45, 0.5})
    for (double re : {0.1, 1.0, 10.0}) {
      const std::vector<std::string> o = {fmt::format("suspension.solids_fraction={}", phi),
                                          fmt::format("suspension.re_inf={}", re)};
      EXPECT_NO_THROW(units(o)) << phi << " " << re;
    }
}

// No value meets every limit: the refusal names the knobs (tau margin against the overlap target).
TEST(UInfAuto, RefusesWithTheBindingLimitsWhenNoValueMeetsThem) {
  const std::string m = test::spec_error_message([] { units({"suspension.re_inf=40", "numerics.d_over_dx=0.75"}); });
  EXPECT_NE(m.find("numerics.u_inf_lattice = auto"), std::string::npos) << m;
  EXPECT_NE(m.find("numerics.min_tau_margin"), std::string::npos) << m;
  EXPECT_NE(m.find("numerics.overlap_target"), std::string::npos) << m;
}
