// Liquid-fraction sources of eqs. 3-4 on the lattice (PHYSICS.md Sec. 11): reduction to plain LBM,
// rest state with a frozen phi_c, and a Galilean check with a phi_c pattern translating with the liquid.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "coupling/coupling.hpp"
#include "lattice/lattice.hpp"
#include "particles/particles.hpp"
#include "compare.hpp"

using namespace slurry;

namespace {
constexpr double kMagic = 0.1875;

using test::max_abs_diff;
}  // namespace

TEST(LatticeSources, UniformConstantLiquidFractionReducesToPlainLbm) {
  const LatticeGrid g{12, 8, 6};
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> U(-1e-2, 1e-2);
  std::vector<double> rho(g.n()), ux(g.n()), uy(g.n()), uz(g.n());
  for (std::int64_t i = 0; i < g.n(); ++i) rho[i] = 1.0 + 0.1 * U(rng), ux[i] = U(rng), uy[i] = U(rng), uz[i] = U(rng);
  std::vector<double> fx(g.n()), fy(g.n()), fz(g.n());
  for (std::int64_t i = 0; i < g.n(); ++i) fx[i] = 1e-2 * U(rng), fy[i] = 1e-2 * U(rng), fz[i] = 1e-2 * U(rng);
  for (double tau : {0.6, 1.3}) {
    Lattice plain(g, tau, kMagic), two_phase(g, tau, kMagic);
    plain.initialise_fields(rho, ux, uy, uz);
    two_phase.initialise_fields(rho, ux, uy, uz);
    const std::vector<double> phic(g.n(), 0.6);
    LatticeSources a, b;
    a.body_force[0] = b.body_force[0] = 1e-5;
    a.force_x = b.force_x = fx.data(), a.force_y = b.force_y = fy.data(), a.force_z = b.force_z = fz.data();
    b.liquid_fraction = phic.data(), b.liquid_fraction_prev = phic.data();
    for (int t = 0; t < 50; ++t) plain.step(a), two_phase.step(b);
    // d phi_c/dt = 0 and grad phi_c = 0 make the source S vanish; the only admissible difference is
    // round-off from adding zero terms (populations are O(0.3), 1e-15 absolute = a few ulps).
    EXPECT_LT(max_abs_diff(plain.populations(), two_phase.populations()), 1e-15) << "tau " << tau;
    EXPECT_LT(max_abs_diff(plain.ux(), two_phase.ux()), 1e-15);
    EXPECT_LT(max_abs_diff(plain.rho(), two_phase.rho()), 1e-15);
    // and the flow did evolve (the comparison is not between two untouched states)
    EXPECT_GT(max_abs_diff(plain.ux(), ux), 1e-4);
  }
}

TEST(LatticeSources, FrozenNonUniformLiquidFractionKeepsLiquidAtRest) {
  const LatticeGrid g{16, 12, 8};
  std::vector<double> phic(g.n());
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x)
        phic[g.index(x, y, z)] = 0.65 + 0.2 * std::sin(2 * M_PI * x / g.nx) * std::cos(2 * M_PI * y / g.ny) +
                                 0.1 * std::sin(2 * M_PI * z / g.nz);
  Lattice lat(g, 0.7, kMagic);
  lat.initialise(1.0, 0, 0, 0);
  LatticeSources s;
  s.liquid_fraction = phic.data(), s.liquid_fraction_prev = phic.data();
  for (int t = 0; t < 200; ++t) lat.step(s);
  double umax = 0, drho = 0;
  for (std::int64_t i = 0; i < g.n(); ++i) {
    umax = std::fmax(umax, std::sqrt(lat.ux()[i] * lat.ux()[i] + lat.uy()[i] * lat.uy()[i] + lat.uz()[i] * lat.uz()[i]));
    drho = std::fmax(drho, std::abs(lat.rho()[i] - 1.0));
  }
  std::printf("[sources] frozen phi_c, rest: max|u| = %.3e, max|rho-1| = %.3e after 200 steps\n", umax, drho);
  // With u = 0 and d phi_c/dt = 0 the source is identically zero: only round-off may appear.
  EXPECT_LT(umax, 1e-12);
  EXPECT_LT(drho, 1e-12);
}

namespace {
// Liquid uniform at V along x, phi_c(x,y,t) = 0.6 + A sin(kx (x - V t)) (1 + 0.5 cos(ky y)) translating
// at V. Continuum: S = -(rho/phi_c)(d_t phi_c + V d_x phi_c) = 0 and u = V stays. Returns max|u - V|.
double galilean_residual(double V, double A, int nx, double tau, int steps, double* estimate) {
  const LatticeGrid g{nx, 8, 2};
  const double kx = 2 * M_PI / nx, ky = 2 * M_PI / g.ny;
  auto pattern = [&](std::vector<double>& phic, double t) {
    for (int z = 0; z < g.nz; ++z)
      for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x)
          phic[g.index(x, y, z)] = 0.6 + A * std::sin(kx * (x - V * t)) * (1.0 + 0.5 * std::cos(ky * y));
  };
  Lattice lat(g, tau, kMagic);
  lat.initialise(1.0, V, 0, 0);
  std::vector<double> cur(g.n()), prev(g.n());
  pattern(prev, -1.0);  // consistent history: no d phi_c/dt spike at step 0
  double res = 0;
  for (int t = 0; t < steps; ++t) {
    pattern(cur, t);
    LatticeSources s;
    s.liquid_fraction = cur.data(), s.liquid_fraction_prev = prev.data();
    lat.step(s);
    std::swap(cur, prev);
    for (std::int64_t i = 0; i < g.n(); ++i)
      res = std::fmax(res, std::sqrt(std::pow(lat.ux()[i] - V, 2) + std::pow(lat.uy()[i], 2) + std::pow(lat.uz()[i], 2)));
  }
  // Truncation of the discrete source: backward Euler gives d_t phi - (Dt/2) V^2 d_xx phi, the central
  // gradient d_x phi + (Dx^2/6) d_xxx phi, so S_err ~ (1/phi_c)(V^2/2 |d_xx phi| + V/6 |d_xxx phi|).
  // A slowly moving (V << c_s) mass source is balanced by a velocity divergence, d_x u' ~ S_err, so
  // |u'| ~ S_err / kx. The pattern amplitude along x is 1.5 A (the cos(ky y) factor), min phi_c 0.6 - 1.5 A.
  const double amp = 1.5 * A, phimin = 0.6 - amp;
  const double s_err = (0.5 * V * V * amp * kx * kx + V / 6.0 * amp * kx * kx * kx) / phimin;
  *estimate = s_err / kx;
  return res;
}
}  // namespace

TEST(LatticeSources, GalileanTranslatingLiquidFractionPattern) {
  const double V = 0.01, A = 0.1;
  for (double tau : {0.6, 0.9}) {
    double est = 0;
    const double res = galilean_residual(V, A, 32, tau, 200, &est);
    std::printf("[sources] Galilean check tau = %.2f: max|u - V| = %.3e = %.3e V (truncation estimate %.3e, ratio %.2f)\n",
                tau, res, res / V, est, res / est);
    RecordProperty(tau < 0.7 ? "galilean_residual_over_V_tau0.6" : "galilean_residual_over_V_tau0.9",
                   std::to_string(res / V));
    // Acceptance from the brief: the residual stays small against V.
    EXPECT_LT(res, 0.05 * V);
    // It is a truncation error: at most a small multiple of the estimate (the sound-wave transient
    // from the uniform start can double the quasi-static response; 4x leaves margin).
    EXPECT_LT(res, 4.0 * est);
  }
}

TEST(LatticeSources, GalileanResidualConvergesWithResolution) {
  // Truncation error: refining the pattern (nx 16 -> 32, same phase travelled: steps ~ nx) must shrink it.
  const double V = 0.01, A = 0.1;
  double e16 = 0, e32 = 0;
  const double r16 = galilean_residual(V, A, 16, 0.8, 100, &e16);
  const double r32 = galilean_residual(V, A, 32, 0.8, 200, &e32);
  std::printf("[sources] Galilean residual nx=16: %.3e, nx=32: %.3e (ratio %.2f, estimate ratio %.2f)\n", r16, r32,
              r16 / r32, e16 / e32);
  // Estimate scales as kx^2 (V/6 term dominant): ratio 4. Demand at least 2 (first order would give ~2
  // only if the leading term were O(kx)).
  EXPECT_GT(r16 / r32, 2.0);
}

TEST(LatticeSources, GalileanMappedParticlesAtSmallestKernel) {
  // PHYSICS.md Sec. 11: phi_c least smooth at lambda = d = 0.75 Delta. Particles translate at V through
  // liquid moving at V; phi_c is mapped every step by Coupling (d phi_c / dt by backward Euler).
  const LatticeGrid g{18, 9, 9};
  const double V = 0.01, d = 0.75;
  Coupling c(g, d, 0.9);
  Particles p;
  p.diameter = d;
  p.box[0] = g.nx, p.box[1] = g.ny, p.box[2] = g.nz;
  const int N = 60;
  p.resize(N, false);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int k = 0; k < N; ++k) p.x[k] = U(rng) * g.nx, p.y[k] = U(rng) * g.ny, p.z[k] = U(rng) * g.nz;
  Lattice lat(g, 0.6, kMagic);
  lat.initialise(1.0, V, 0, 0);
  // start with a consistent history: map at x - V first
  for (int k = 0; k < N; ++k) p.x[k] = wrap(p.x[k] - V, p.box[0]);
  c.map_solids_fraction(p);
  c.end_step();
  double res = 0, max_dphidt = 0;
  for (int t = 0; t < 200; ++t) {
    for (int k = 0; k < N; ++k) p.x[k] = wrap(p.x[k] + V, p.box[0]);
    c.map_solids_fraction(p);
    for (std::int64_t i = 0; i < g.n(); ++i)
      max_dphidt = std::fmax(max_dphidt, std::abs(c.liquid_fraction()[i] - c.liquid_fraction_prev()[i]));
    LatticeSources s;
    s.liquid_fraction = c.liquid_fraction().data(), s.liquid_fraction_prev = c.liquid_fraction_prev().data();
    lat.step(s);
    c.end_step();
    for (std::int64_t i = 0; i < g.n(); ++i)
      res = std::fmax(res, std::sqrt(std::pow(lat.ux()[i] - V, 2) + std::pow(lat.uy()[i], 2) + std::pow(lat.uz()[i], 2)));
  }
  std::printf("[sources] mapped particles lambda = d = 0.75: max|u - V| = %.3e = %.3e V (max |d phi_c/dt| %.3e)\n",
              res, res / V, max_dphidt);
  RecordProperty("galilean_mapped_residual_over_V", std::to_string(res / V));
  // The brief's acceptance: small against V (5%), here at the roughest phi_c the solver allows.
  EXPECT_LT(res, 0.05 * V);
}
