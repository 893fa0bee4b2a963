// Soft-sphere contact and lubrication (paper Sec. 2.5, PHYSICS.md Sec. 6).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "particles/contacts.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/particles.hpp"

using namespace slurry;

namespace {
// Two particles on the x axis of a large periodic box, centres separated by `dist`, moving towards
// each other with relative speed v (each at v/2).
Particles pair_on_axis(double d, double m, double dist, double v) {
  Particles p;
  p.diameter = d, p.mass = m;
  p.box[0] = p.box[1] = p.box[2] = 20.0 * d;
  p.resize(2, false);
  p.x[0] = 10.0 * d - 0.5 * dist, p.x[1] = 10.0 * d + 0.5 * dist;
  p.y[0] = p.y[1] = p.z[0] = p.z[1] = 10.0 * d;
  p.ux[0] = 0.5 * v, p.ux[1] = -0.5 * v;
  return p;
}
}  // namespace

TEST(SoftSphereContact, HeadOnCollisionIsElasticWithAnalyticDurationAndOverlap) {
  const double d = 1.0, m = M_PI / 6.0 * 2.5;  // rho_s = 2.5 (the mass cancels in the dimensionless checks)
  const double tc = 10.0, k = M_PI * M_PI * m / (tc * tc), dt = 1.0;
  const double v = 0.002 * d;  // approach speed per step
  Particles p = pair_on_axis(d, m, d + 3 * v, v);
  const SoftSphereContact contact{k};
  NeighbourSearch ns(1.5 * d);
  double max_overlap = 0;
  int steps_in_contact = 0;
  for (int t = 0; t < 200; ++t) {
    for (auto* f : {&p.fx, &p.fy, &p.fz}) f->assign(2, 0.0);
    const double ov = contact(p, ns.find_pairs(p));
    max_overlap = std::fmax(max_overlap, ov);
    if (ov > 0) ++steps_in_contact;
    for (int i = 0; i < 2; ++i) {  // symplectic Euler
      p.ux[i] += p.fx[i] / m * dt, p.uy[i] += p.fy[i] / m * dt, p.uz[i] += p.fz[i] / m * dt;
      p.x[i] = wrap(p.x[i] + p.ux[i] * dt, p.box[0]);
    }
  }
  const double v_after = p.ux[1] - p.ux[0];  // separating: positive
  const double e = v_after / v;
  // Relative coordinate: reduced mass m/2 on spring k: omega = sqrt(2 k / m) = sqrt(2) pi / t_c, so the
  // contact lasts pi / omega = t_c / sqrt(2) and the maximum overlap is v / omega = v t_c / (sqrt(2) pi).
  // (For a particle on a fixed wall, or with m taken as the reduced mass, these would be t_c and v t_c / pi.)
  const double omega = std::sqrt(2.0 * k / m);
  const double duration = M_PI / omega, overlap_ref = v / omega / d;
  std::printf("[contacts] e = %.6f, steps in contact %d (analytic %.3f), max overlap %.4e d (analytic %.4e d)\n", e,
              steps_in_contact, duration, max_overlap, overlap_ref);
  // Symplectic Euler conserves a shadow energy; the force switching on/off between steps costs
  // O(omega dt)^2 / 24 ~ 1% at most, hence the 1% tolerance of the brief.
  EXPECT_NEAR(e, 1.0, 0.01);
  EXPECT_NEAR(p.ux[0] + p.ux[1], 0.0, 1e-18);  // equal and opposite forces: momentum stays zero
  // Contact is sampled once per step: the count differs from the duration by at most one step.
  EXPECT_LE(std::abs(steps_in_contact - duration), 1.0);
  // Overlap is sampled at discrete times and symplectic Euler perturbs the amplitude by O(omega dt / 2):
  // 10% of the analytic value.
  EXPECT_NEAR(max_overlap, overlap_ref, 0.1 * overlap_ref);
  EXPECT_LT(max_overlap, 1e-2);  // the paper's figure
}

TEST(SoftSphereContact, NoForceWithoutOverlapAndEqualOpposite) {
  const double d = 1.0;
  Particles p = pair_on_axis(d, 1.0, 1.001 * d, 0.0);
  NeighbourSearch ns(1.5 * d);
  const SoftSphereContact contact{3.0};
  EXPECT_EQ(contact(p, ns.find_pairs(p)), 0.0);
  EXPECT_EQ(p.fx[0], 0.0);
  EXPECT_EQ(p.fx[1], 0.0);
  p.x[1] = p.x[0] + 0.99 * d;
  const double ov = contact(p, ns.find_pairs(p));
  EXPECT_NEAR(ov, 0.01, 1e-12);           // overlap / d
  EXPECT_NEAR(p.fx[1], 3.0 * 0.01, 1e-12);  // F = k delta, pushes j (on the +x side) along +x
  EXPECT_NEAR(p.fx[0], -3.0 * 0.01, 1e-12);
}

TEST(Lubrication, CoefficientFollowsTheCutOffSaturatedLaw) {
  for (double d : {0.75, 1.0, 2.0}) {
    const double nu = 0.13, rho = 1.7;
    const Lubrication lub{nu, rho};
    auto ref = [&](double s) { return 3.0 / 8.0 * M_PI * nu * rho * d * d * (1.0 / s - 10.0 / d); };
    for (double f : {0.011, 0.02, 0.05, 0.09, 0.0999})
      EXPECT_NEAR(lub.coefficient(f * d, d), ref(f * d), 1e-12 * ref(0.01 * d)) << "s/d " << f;
    for (double f : {0.1, 0.1000001, 0.15, 1.0}) EXPECT_EQ(lub.coefficient(f * d, d), 0.0) << "s/d " << f;
    // Saturated below 0.01 d at 3/8 pi nu rho d^2 * 90/d = 33.75 pi nu rho d.
    const double sat = 33.75 * M_PI * nu * rho * d;
    for (double f : {0.01, 0.005, 1e-4, 0.0, -0.002})
      EXPECT_NEAR(lub.coefficient(f * d, d), sat, 1e-12 * sat) << "s/d " << f;
    // Continuous at the cut-off: c -> 0 as s -> 0.1 d.
    EXPECT_LT(lub.coefficient(0.0999999 * d, d), 1e-5 * sat);
  }
}

TEST(Lubrication, ExactPairwiseDecayAndMomentumConservation) {
  const double d = 1.0, m = 0.9, nu = 0.05, dt = 1.0;
  Particles p;
  p.diameter = d, p.mass = m;
  p.box[0] = p.box[1] = p.box[2] = 10;
  p.resize(2, false);
  // Oblique pair at gap s = 0.03 d with arbitrary 3-D velocities (tangential parts must be untouched).
  const double n[3] = {0.6, -0.48, 0.64};  // unit vector
  const double dist = 1.03 * d;
  p.x[0] = 5, p.y[0] = 5, p.z[0] = 5;
  p.x[1] = 5 + dist * n[0], p.y[1] = 5 + dist * n[1], p.z[1] = 5 + dist * n[2];
  p.ux = {0.01, -0.02}, p.uy = {-0.003, 0.007}, p.uz = {0.002, -0.011};
  NeighbourSearch ns(1.2 * d);
  const auto pairs = ns.find_pairs(p);
  ASSERT_EQ(pairs.size(), 1u);
  const Pair c = pairs[0];
  auto rel = [&](double* vr, double t[3]) {
    const double dv[3] = {p.ux[c.j] - p.ux[c.i], p.uy[c.j] - p.uy[c.i], p.uz[c.j] - p.uz[c.i]};
    *vr = dv[0] * c.nx + dv[1] * c.ny + dv[2] * c.nz;
    t[0] = dv[0] - *vr * c.nx, t[1] = dv[1] - *vr * c.ny, t[2] = dv[2] - *vr * c.nz;
  };
  double vr0, t0[3], vr1, t1[3];
  rel(&vr0, t0);
  const double P0[3] = {p.ux[0] + p.ux[1], p.uy[0] + p.uy[1], p.uz[0] + p.uz[1]};
  const Lubrication lub{nu};
  lub(p, pairs, dt);
  rel(&vr1, t1);
  const double coeff = 3.0 / 8.0 * M_PI * nu * d * d * (1.0 / (0.03 * d) - 10.0 / d);
  const double expected = vr0 * std::exp(-2.0 * coeff * dt / m);
  // velocities O(1e-2): round-off of a few operations is ~1e-18
  EXPECT_NEAR(vr1, expected, 1e-15) << "decay factor " << std::exp(-2.0 * coeff * dt / m);
  EXPECT_GT(std::abs(vr0 - vr1), 1e-4);  // it did damp
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(t1[a], t0[a], 1e-16);  // radial force only
  EXPECT_NEAR(p.ux[0] + p.ux[1], P0[0], 1e-17);
  EXPECT_NEAR(p.uy[0] + p.uy[1], P0[1], 1e-17);
  EXPECT_NEAR(p.uz[0] + p.uz[1], P0[2], 1e-17);
}

TEST(Lubrication, StiffHeadOnApproachStaysStable) {
  // Extremes of PHYSICS.md Sec. 6: Re_inf = 0.1, u_inf = 0.05, nu = u_inf d / Re_inf, d = 0.75 and 2,
  // rho_s = rho (lightest particles: largest c dt / m).
  const double Re = 0.1, u_inf = 0.05, dt = 1.0;
  for (double d : {0.75, 2.0}) {
    const double nu = u_inf * d / Re, m = M_PI * d * d * d / 6.0;
    const Lubrication lub{nu};
    const double s0 = 0.05 * d;
    const double a0 = 2.0 * lub.coefficient(s0, d) * dt / m;  // decay exponent per step at the start gap
    ASSERT_GT(a0, 5.0) << "test must be in the stiff regime (explicit Euler unstable for a > 2)";
    Particles p = pair_on_axis(d, m, d + s0, u_inf);
    NeighbourSearch ns(1.2 * d);
    double vr_prev = -u_inf, min_gap = s0;
    for (int t = 0; t < 50; ++t) {
      const auto& pairs = ns.find_pairs(p);
      ASSERT_EQ(pairs.size(), 1u);
      lub(p, pairs, dt);
      const double vr = p.ux[1] - p.ux[0];
      EXPECT_LE(vr, 0.0) << "sign flip at step " << t;             // no overshoot: still approaching or at rest
      EXPECT_LE(std::abs(vr), std::abs(vr_prev)) << "step " << t;  // monotone decay
      EXPECT_NEAR(p.ux[0] + p.ux[1], 0.0, 1e-18);                  // momentum
      vr_prev = vr;
      for (int i = 0; i < 2; ++i) p.x[i] = wrap(p.x[i] + p.ux[i] * dt, p.box[0]);
      min_gap = std::fmin(min_gap, (p.x[1] - p.x[0]) - d);
    }
    // c(s) grows as s shrinks, so every step damps by at least exp(-a0): the total travel is bounded by
    // u_inf dt e^{-a0} / (1 - e^{-a0}); the gap stays positive without any contact force.
    const double travel_bound = u_inf * dt * std::exp(-a0) / (1.0 - std::exp(-a0));
    std::printf("[lubrication] d = %.2f nu = %.3f: c dt/m = %.1f, gap %.6e d -> min %.6e d (bound %.3e d)\n", d, nu,
                a0 / 2, s0 / d, min_gap / d, (s0 - travel_bound) / d);
    EXPECT_GT(min_gap, 0.0);
    // 1e-12 d: positions are O(10 d), each of 50 updates rounds by ~1e-15 * 10 d.
    EXPECT_GE(min_gap, s0 - travel_bound - 1e-12 * d);
  }
}
