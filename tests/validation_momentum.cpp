// Liquid mass and total momentum of the base case (PHYSICS.md Sec. 5, issue 21), recomputed here
// from the populations and the particles, not taken from the sums the solver reports (which the
// remedies drive): the mass stays at its initial value to 1e-4 over 200 d/u_inf, also with a uniform
// velocity offset, and drifts without the mass remedy; the momentum stays at its initial value with
// the momentum remedy and drifts without it.
#include <gtest/gtest.h>

#include "lattice/d3q19.hpp"
#include "scene_helpers.hpp"

using namespace slurry;

namespace {
// From the scene's post-collision populations (canonical layout), each cell weighted by the phi_c
// of the step that produced them (the coupling's previous fraction once the step has ended):
// liquid mass sum phi_c sum_q f*_q and momentum sum phi_c sum_q c_q f*_q, plus the particles' m u.
struct Totals { double mass, momentum[3]; };
Totals totals(const PeriodicSettling& scene) {
  using namespace d3q19;
  const std::vector<double> f = scene.lattice().populations();
  const auto& phi = scene.coupling().liquid_fraction_prev();
  const std::size_t n = phi.size();
  Totals t{0, {0, 0, 0}};
  for (std::size_t i = 0; i < n; ++i) {
    double r = 0, jx = 0, jy = 0, jz = 0;
    for (int q = 0; q < Q; ++q) {
      const double v = f[q * n + i];
      r += v, jx += cx[q] * v, jy += cy[q] * v, jz += cz[q] * v;
    }
    t.mass += phi[i] * r, t.momentum[0] += phi[i] * jx, t.momentum[1] += phi[i] * jy, t.momentum[2] += phi[i] * jz;
  }
  const Particles& p = scene.particles();
  for (std::size_t k = 0; k < p.size(); ++k)
    t.momentum[0] += p.mass * p.ux[k], t.momentum[1] += p.mass * p.uy[k], t.momentum[2] += p.mass * p.uz[k];
  return t;
}

struct BoxRun {
  double max_mass_drift = 0, final_mass_drift = 0;  // |M / M0 - 1|, M / M0 - 1
  double max_momentum = 0, final_momentum_x = 0;    // |P - P0| / (total mass u_inf), (P - P0)_x / (...)
  double max_sum_mismatch = 0;                      // |the solver's momentum sum - ours| / (total mass u_inf)
};
// The base case (d = Delta, lambda = 1.5 d) at u_inf_lattice 0.02 (the overlap limit it was measured
// at), with liquid and particles started at offset * u_inf along (1, 0.6, -0.3).
BoxRun run_base_case(std::vector<std::string> overrides, double duration, double offset = 0.0) {
  overrides.push_back("numerics.u_inf_lattice=0.02");
  auto spec = test::spec_with(overrides);
  auto lu = derive_lattice_units(spec);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  if (offset != 0.0) scene.shift_velocity(offset * lu.u_inf, 0.6 * offset * lu.u_inf, -0.3 * offset * lu.u_inf);
  const double M = scene.particles().mass * double(scene.particles().size());
  const Totals t0 = totals(scene);
  const double scale = (t0.mass + M) * lu.u_inf;
  BoxRun r;
  const auto steps = std::llround(duration * lu.steps_per_time_unit);
  const auto every = std::llround(lu.steps_per_time_unit);  // once per d/u_inf
  for (long i = 1; i <= steps; ++i) {
    scene.step();
    EXPECT_TRUE(scene.failure().empty()) << scene.failure();
    if (i % every && i != steps) continue;
    const Totals t = totals(scene);
    r.final_mass_drift = t.mass / t0.mass - 1.0;
    r.max_mass_drift = std::max(r.max_mass_drift, std::abs(r.final_mass_drift));
    for (int a = 0; a < 3; ++a) r.max_momentum = std::max(r.max_momentum, std::abs(t.momentum[a] - t0.momentum[a]) / scale);
    r.final_momentum_x = (t.momentum[0] - t0.momentum[0]) / scale;
    if (i % lu.sample_interval == 0) {
      const Sample s = scene.sample();  // the solver's sum, relative to the same initial momentum
      r.max_sum_mismatch = std::max(r.max_sum_mismatch, std::abs(s.momentum[0] - r.final_momentum_x));
    }
  }
  return r;
}
}  // namespace

// 200 d/u_inf (10,000 steps), with and without an offset of 0.5 u_inf. Bound 1e-4 (issue 21): the
// remedy restores the mass every step, so what remains is one step's drift (~1e-6); without it the
// drift is +0.7-0.8% over 150 d/u_inf (bench/model_ab.sh), 70x the bound. Momentum: 1e-3 of total
// mass x u_inf is the box moving at 0.1% of u_inf, two orders below the slip (0.15-0.2).
TEST(Momentum, LiquidMassAndMomentumFromThePopulationsStayPut) {
  for (double offset : {0.0, 0.5}) {
    const BoxRun on = run_base_case({}, 200, offset);
    std::printf("[momentum] offset %.1f u_inf: mass drift max %.2e, final %.2e; momentum max %.2e; sum mismatch %.2e\n",
                offset, on.max_mass_drift, on.final_mass_drift, on.max_momentum, on.max_sum_mismatch);
    EXPECT_LT(on.max_mass_drift, 1e-4) << "offset " << offset;
    EXPECT_LT(on.max_momentum, 1e-3) << "offset " << offset;
    // The solver's recorded sum is the populations' to round-off: ~3500 cells of O(1) values summed
    // in another order, relative to total mass x u_inf = 0.02 * 8300: 1e-10 is ~1e5 ulps of margin.
    EXPECT_LT(on.max_sum_mismatch, 1e-10) << "offset " << offset;
  }
}

TEST(Momentum, LiquidMassDriftsWithoutTheMassRemedy) {
  const BoxRun off = run_base_case({"physics.mass_remedy=none"}, 200);
  std::printf("[momentum] no mass remedy: mass drift final %.2e\n", off.final_mass_drift);
  EXPECT_GT(std::abs(off.final_mass_drift), 1e-3);  // measured +0.7-0.8% over 150 d/u_inf: 10x the test's bound
}

TEST(Momentum, DriftIsThereWithoutTheMomentumRemedy) {
  const BoxRun off = run_base_case({"physics.momentum_remedy=none"}, 40);
  // PHYSICS.md Sec. 5: a steady drift in -x carrying the box to several u_inf within a few hundred
  // d/u_inf; after 40 d/u_inf it must exceed 0.1 u_inf (measured ~1 u_inf), i.e. 100x the bound above
  EXPECT_LT(off.final_momentum_x, -0.1);
  EXPECT_LT(off.max_mass_drift, 1e-4);  // the mass remedy does not depend on the momentum's
}

// The logged correction is the one applied: a row of one step logs the impulse of that step's body
// force beyond eq. 5's g phi (rho_s - rho), on that step's liquid volume (sum phi_c), over total mass
// x u_inf. Before the fix it logged the correction computed for the next step.
TEST(Momentum, LoggedCorrectionIsTheImpulseAppliedInTheStep) {
  auto spec = test::spec_with({"run.sample_every=0.0001"});  // a row every step
  auto lu = derive_lattice_units(spec);
  ASSERT_EQ(lu.sample_interval, 1);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  double liquid0 = 0;
  for (double v : scene.coupling().liquid_fraction()) liquid0 += v;
  const double M = liquid0 + scene.particles().mass * double(scene.particles().size());
  const double eq5 = lu.g * lu.solids_fraction * (lu.rho_s - 1.0);
  int nonzero = 0;
  for (int i = 0; i < 300; ++i) {
    scene.step();
    double volume = 0;
    for (double v : scene.coupling().liquid_fraction_prev()) volume += v;  // this step's phi_c
    const double applied = (scene.last_body_force()[0] - eq5) * volume / (M * lu.u_inf);
    const Sample s = scene.sample();
    // (eq5 + c) - eq5 recovers c to a few ulps of eq5 (c is ~1e-7 of it); the next step's correction,
    // which the former code logged, differs from this one by ~1e-8 of eq5
    const double ulps = 8e-16 * eq5 * volume / (M * lu.u_inf);
    ASSERT_NEAR(s.momentum_correction_x, applied, ulps) << "step " << i + 1;
    nonzero += applied != 0.0;
  }
  EXPECT_GT(nonzero, 290);  // the remedy acts every step but the first
}
