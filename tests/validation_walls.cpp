// Walls of the lattice core (lattice/walls.hpp): plane Poiseuille and Couette flow between no-slip
// walls, a free-slip face, and the walls' bookkeeping (mass, restart across parities, threads).
// The channel: y walled (solid plane y = 0, fluid y = 1 .. H, half-way walls at y = 1/2 and
// H + 1/2: width H), x and z periodic. Lattice units throughout (Delta = dt = rho = 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include <omp.h>

#include "lattice/lattice.hpp"
#include "lattice/walls.hpp"
#include "scene_helpers.hpp"

using namespace slurry;

namespace {
constexpr int kNx = 8, kNz = 4;

BoxWalls channel(WallKind low, WallKind high) {
  BoxWalls w;
  w.low[1] = low, w.high[1] = high;
  return w;
}

// Steps a channel of width H from rest (or from u0(y)) for `steps` and returns u_x(y) of the last
// collision at y = 1 .. H (x = z = 0), checking that the profile is the same in every column.
std::vector<double> run_channel(int H, double tau, double magic, const BoxWalls& walls, double g, int steps,
                                Lattice* out = nullptr) {
  const LatticeGrid grid{kNx, H + 1, kNz};
  Lattice lat(grid, tau, magic);
  lat.set_walls(walls);
  LatticeSources src;
  src.body_force[0] = g;
  {
    test::ThreadGuard one(1);  // a few hundred cells: threads only add barriers (and thrash on busy cores)
    for (int t = 0; t < steps; ++t) lat.step(src);
  }
  std::vector<double> u(H + 1, 0.0);
  for (int y = 1; y <= H; ++y) {
    u[y] = lat.ux()[grid.index(0, y, 0)];
    for (int z = 0; z < kNz; ++z)
      for (int x = 0; x < kNx; ++x) EXPECT_EQ(lat.ux()[grid.index(x, y, z)], u[y]) << "column " << x << ", " << z;
  }
  if (out) *out = std::move(lat);
  return u;
}

// Largest |u - exact| over the fluid cells, relative to the largest exact speed.
template <class F>
double rel_error(const std::vector<double>& u, int H, F exact) {
  double e = 0, m = 0;
  for (int y = 1; y <= H; ++y) e = std::max(e, std::abs(u[y] - exact(y - 0.5))), m = std::max(m, std::abs(exact(y - 0.5)));
  return e / m;
}

int settle_steps(int H, double tau) { return int(8.0 * H * H / ((tau - 0.5) / 3.0)); }  // 8 viscous times H^2/nu
}  // namespace

// Poiseuille flow u = g/(2 nu) eta (H - eta), eta the distance from the low wall. With the TRT magic
// parameter 3/16 half-way bounce-back puts the wall exactly mid-way for any tau (Ginzburg, Verhaeghe &
// d'Humieres 2008), so the parabola is the lattice's exact steady state: the bound is the residual
// of the approach to steady state after 8 viscous times (e^-8 pi^2 ~ 1e-34 for the slowest mode)
// and round-off, not a discretisation error.
TEST(Walls, PoiseuilleIsExactWithMagicThreeSixteenths) {
  for (double tau : {0.6, 0.8, 1.5}) {
    const int H = 12;
    const double g = 1e-6, nu = (tau - 0.5) / 3.0;
    const auto u = run_channel(H, tau, 3.0 / 16.0, channel(WallKind::no_slip, WallKind::no_slip), g, settle_steps(H, tau));
    const double e = rel_error(u, H, [&](double eta) { return g / (2 * nu) * eta * (H - eta); });
    std::printf("[walls] Poiseuille H = %d, tau = %.2f, magic 3/16: max rel. error %.2e (dimensionless)\n", H, tau, e);
    EXPECT_LT(e, 1e-9);
  }
}

// With another magic parameter the wall is not mid-way: the steady solution of half-way
// bounce-back in TRT is the parabola plus a uniform slip u_s = g (16 Lambda - 3) / (24 nu) (the
// closed form of Ginzburg & d'Humieres 2003 for the bounce-back Poiseuille solution, which these runs
// reproduce to round-off for Lambda 0.1-1 and tau 0.8-1.2), so the relative error is
// (16 Lambda - 3) / (3 H^2): second order. Checked both ways: the profile against parabola + u_s to
// 1e-9 (as above: steady-state residual and round-off), and the ratio of the plain errors at H and
// 2H against 4 to within 5% (the largest exact speed on cells is not the centre line's: 3.9-4.1).
TEST(Walls, PoiseuilleConvergesAtSecondOrder) {
  const double tau = 0.8, magic = 0.25, g = 1e-7, nu = (tau - 0.5) / 3.0;
  const double slip = g * (16 * magic - 3) / (24 * nu);
  double prev = 0;
  for (int H : {8, 16, 32}) {
    const auto u = run_channel(H, tau, magic, channel(WallKind::no_slip, WallKind::no_slip), g, settle_steps(H, tau));
    const double e = rel_error(u, H, [&](double eta) { return g / (2 * nu) * eta * (H - eta); });
    const double e_slip = rel_error(u, H, [&](double eta) { return g / (2 * nu) * eta * (H - eta) + slip; });
    std::printf("[walls] Poiseuille H = %d, tau = %.2f, magic 1/4: max rel. error %.3e, against parabola + slip %.1e (dimensionless)\n",
                H, tau, e, e_slip);
    EXPECT_LT(e_slip, 1e-9);
    if (prev > 0) {
      EXPECT_NEAR(prev / e, 4.0, 0.2) << "H = " << H;
    }
    prev = e;
  }
  for (double lam : {0.1, 0.5, 1.0})  // the slip's form over the magic parameter, at another tau
    for (double t2 : {0.6, 1.2}) {
      const double n2 = (t2 - 0.5) / 3.0, s2 = g * (16 * lam - 3) / (24 * n2);
      const auto u = run_channel(16, t2, lam, channel(WallKind::no_slip, WallKind::no_slip), g, settle_steps(16, t2));
      EXPECT_LT(rel_error(u, 16, [&](double eta) { return g / (2 * n2) * eta * (16 - eta) + s2; }), 1e-9)
          << "magic " << lam << ", tau " << t2;
    }
}

// Couette flow: the high wall moves at U along x, the low one rests. The linear profile
// u = U eta / H is the exact steady state of bounce-back with the moving-wall term (any magic
// parameter: the profile has no curvature for the wall offset to act on); bound as for Poiseuille.
TEST(Walls, CouetteIsExact) {
  for (double magic : {3.0 / 16.0, 0.25}) {
    const int H = 10;
    const double tau = 0.9, U = 1e-3;
    BoxWalls w = channel(WallKind::no_slip, WallKind::no_slip);
    w.high_velocity[1][0] = U;
    const auto u = run_channel(H, tau, magic, w, 0.0, settle_steps(H, tau));
    const double e = rel_error(u, H, [&](double eta) { return U * eta / H; });
    std::printf("[walls] Couette H = %d, magic %.4f: max rel. error %.2e (dimensionless)\n", H, magic, e);
    EXPECT_LT(e, 1e-9);
  }
}

// A free-slip (specular) high face over a no-slip low one: half of a Poiseuille channel of width
// 2H, u = g/nu eta (H - eta/2). Specular reflection sets the shear to zero at the face to second
// order; with the magic 3/16 the no-slip side is exact and so is the free face: specular reflection
// makes the lattice solution the mirror image of itself about the face, i.e. the full channel's of
// width 2H, which is exact (above). Bound as for Poiseuille.
TEST(Walls, FreeSlipFaceIsHalfAChannel) {
  const double tau = 0.8, g = 1e-7, nu = (tau - 0.5) / 3.0;
  for (int H : {8, 16}) {
    const auto u = run_channel(H, tau, 3.0 / 16.0, channel(WallKind::no_slip, WallKind::free_slip), g, settle_steps(2 * H, tau));
    const double e = rel_error(u, H, [&](double eta) { return g / nu * eta * (H - 0.5 * eta); });
    std::printf("[walls] free-slip top, H = %d: max rel. error %.2e (dimensionless)\n", H, e);
    EXPECT_LT(e, 1e-9);
  }
}

// The walls conserve the liquid's mass (bounce-back returns every population; the moving wall's
// terms cancel over a plane), the solid planes' scratch values stay finite, a restart from the
// canonical populations at either parity continues with the same bytes, and so does any thread count.
TEST(Walls, MassRestartAndThreads) {
  const int H = 9;
  BoxWalls w;
  w.low[1] = w.high[1] = WallKind::no_slip;
  w.low[2] = WallKind::no_slip, w.high[2] = WallKind::free_slip;  // a tank's section: walls on y, floor and lid on z
  w.high_velocity[1][0] = 2e-3;
  const LatticeGrid grid{kNx, H + 1, H + 1};
  auto fluid_mass = [&](const Lattice& l) {
    double m = 0;
    for (int z = 1; z <= H; ++z)
      for (int y = 1; y <= H; ++y)
        for (int x = 0; x < kNx; ++x) m += l.rho()[grid.index(x, y, z)];
    return m;
  };
  auto make = [&] {
    Lattice l(grid, 0.7, 3.0 / 16.0);
    l.set_walls(w);
    return l;
  };
  LatticeSources src;
  src.body_force[0] = 1e-6, src.body_force[2] = -3e-7;
  Lattice a = make();
  a.step(src);
  const double m0 = fluid_mass(a);
  for (int t = 0; t < 999; ++t) a.step(src);
  EXPECT_NEAR(fluid_mass(a) / m0, 1.0, 1e-13);  // round-off over 1000 steps of ~1e3 cells
  for (double f : a.populations()) ASSERT_TRUE(std::isfinite(f));
  for (int parity : {1, 0}) {  // a restart after an odd and after an even number of steps
    Lattice b = make();
    for (int t = 0; t < 10 + parity; ++t) b.step(src);
    Lattice c = make();
    c.set_populations(b.populations());
    for (int t = 0; t < 7; ++t) b.step(src), c.step(src);
    EXPECT_EQ(b.populations(), c.populations()) << "restart after a step of parity " << 1 - parity;
  }
  const test::ThreadGuard restore;
  omp_set_num_threads(1);
  Lattice one = make();
  for (int t = 0; t < 21; ++t) one.step(src);
  omp_set_num_threads(std::max(2, restore.saved));
  Lattice two = make();
  for (int t = 0; t < 21; ++t) two.step(src);
  EXPECT_EQ(one.populations(), two.populations());
}

// Bad walls are refused with the axis named.
TEST(Walls, RefusesAWallOnOneFaceOnly) {
  BoxWalls w;
  w.low[0] = WallKind::no_slip;
  EXPECT_THROW(WallLinks(LatticeGrid{8, 8, 8}, 1024, w), std::invalid_argument);
  BoxWalls n;
  n.low[2] = n.high[2] = WallKind::no_slip;
  n.low_velocity[2][2] = 1e-3;
  EXPECT_THROW(WallLinks(LatticeGrid{8, 8, 8}, 1024, n), std::invalid_argument);
}

namespace {
// Steady Poiseuille flow with the Smagorinsky model: the shear stress (nu0 + C^2 |u'|) u' =
// g (H/2 - eta) gives u' = (sqrt(nu0^2 + 4 C^2 s) - nu0) / (2 C^2), s = g (H/2 - eta), whose integral
// from the wall is closed: u = (P(s0) - P(s)) / g with P(s) = (-nu0 s + (nu0^2 + 4 C^2 s)^1.5 /
// (6 C^2)) / (2 C^2), s0 = g H / 2 (symmetric about the centre line).
double smagorinsky_poiseuille(double eta, int H, double g, double nu0, double C) {
  const double c2 = C * C;
  auto P = [&](double s) { return (-nu0 * s + std::pow(nu0 * nu0 + 4 * c2 * s, 1.5) / (6 * c2)) / (2 * c2); };
  const double e = std::min(eta, H - eta);
  return (P(g * H / 2) - P(g * (H / 2.0 - e))) / g;
}

// Channel with the Smagorinsky constant C, started from the profile `u0`, after `steps`.
template <class F>
std::vector<double> run_smagorinsky(int H, double tau, double C, double g, int steps, F u0) {
  const LatticeGrid grid{4, H + 1, 2};
  Lattice lat(grid, tau, 3.0 / 16.0);
  lat.set_walls(channel(WallKind::no_slip, WallKind::no_slip));
  lat.set_smagorinsky(C);
  std::vector<double> rho(grid.n(), 1.0), ux(grid.n(), 0.0), zero(grid.n(), 0.0);
  for (int z = 0; z < grid.nz; ++z)
    for (int y = 1; y <= H; ++y)
      for (int x = 0; x < grid.nx; ++x) ux[grid.index(x, y, z)] = u0(y - 0.5);
  lat.initialise_fields(rho, ux, zero, zero);
  LatticeSources src;
  src.body_force[0] = g;
  {
    test::ThreadGuard one(1);  // as in run_channel
    for (int t = 0; t < steps; ++t) lat.step(src);
  }
  std::vector<double> u(H + 1, 0.0);
  for (int y = 1; y <= H; ++y) u[y] = lat.ux()[grid.index(0, y, 0)];
  return u;
}
}  // namespace

// The Smagorinsky model against the closed-form profile above, at tau0 = 0.51 (nu0 = 1/300) and
// C = 0.5, where the eddy viscosity is up to ~half the molecular one near the walls: the profile is
// 12-31% slower than without the model (H 48-12). The lattice's largest error against the closed form is
// below 2e-3 of the peak at H = 12 and falls toward second order: measured ratios 2.7 (H 12 -> 24)
// and 3.5 (24 -> 48); the closed form's stress-rate relation has a kink on the centre line (u' ~
// xi |xi| terms, where |S| -> 0) and the largest error moves between the wall and the centre, so
// the order is checked on the finest pair (3.5 +- 0.7: above the 2.0 of first order). The runs start
// from the closed form and run 6 of the slowest mode's decay times H^2 / (pi^2 nu_eff) (converged:
// 24 give the same errors to 3 digits).
TEST(Walls, SmagorinskyPoiseuilleMatchesTheClosedForm) {
  const double tau = 0.51, C = 0.5, nu0 = (tau - 0.5) / 3.0;
  std::vector<double> err;
  for (int H : {12, 24, 48}) {
    const double g = 0.04 * 8 * nu0 / (H * H);  // plain Poiseuille would peak at 0.04 (lattice units)
    auto exact = [&](double eta) { return smagorinsky_poiseuille(eta, H, g, nu0, C); };
    const int steps = int(6 * H * H / (9.87 * 1.5 * nu0));
    const auto u = run_smagorinsky(H, tau, C, g, steps, exact);
    const double e = rel_error(u, H, exact);
    const double plain = rel_error(u, H, [&](double eta) { return g / (2 * nu0) * eta * (H - eta); });
    std::printf("[walls] Smagorinsky Poiseuille H = %d, C = %.2f, tau0 = %.2f: max rel. error %.3e; "
                "plain parabola off by %.3f (dimensionless)\n", H, C, tau, e, plain);
    EXPECT_GT(plain, 0.1);  // the model matters here: the test can tell it from the plain lattice
    EXPECT_LT(e, 2e-3);
    if (!err.empty()) EXPECT_LT(e, err.back() / 2.0) << "H = " << H;
    err.push_back(e);
  }
  EXPECT_NEAR(err[1] / err[2], 3.5, 0.7);
}

// C = 0 is the plain step to the byte (the periodic box pays nothing), and C is range-checked.
TEST(Walls, SmagorinskyOffIsThePlainStep) {
  const LatticeGrid grid{8, 6, 5};
  Lattice a(grid, 0.7, 0.1875), b(grid, 0.7, 0.1875);
  b.set_smagorinsky(0.0);
  std::vector<double> rho(grid.n(), 1.0), ux(grid.n()), zero(grid.n(), 0.0);
  for (std::int64_t i = 0; i < grid.n(); ++i) ux[i] = 1e-3 * std::sin(0.3 * double(i));
  a.initialise_fields(rho, ux, zero, zero), b.initialise_fields(rho, ux, zero, zero);
  for (int t = 0; t < 5; ++t) a.step(LatticeSources{}), b.step(LatticeSources{});
  EXPECT_EQ(a.populations(), b.populations());
  EXPECT_THROW(b.set_smagorinsky(-0.1), std::invalid_argument);
  EXPECT_THROW(b.set_smagorinsky(1.5), std::invalid_argument);
}

namespace {
// A box walled on all three axes (the tank's: no-slip sides and floor, free-slip lid) with a moving
// liquid and a phi_c field: the populations of the liquid cells after `steps`.
std::vector<double> liquid_after(const std::vector<double>* phic, const std::vector<double>* phic_prev, int steps) {
  const LatticeGrid grid{9, 8, 10};
  BoxWalls w;
  for (int a = 0; a < 3; ++a) w.low[a] = w.high[a] = WallKind::no_slip;
  w.high[2] = WallKind::free_slip;
  Lattice lat(grid, 0.8, 3.0 / 16.0);
  lat.set_walls(w);
  lat.initialise(1.0, 0.01, -0.02, 0.015);  // every cell moving: the wall cells' normal velocity is not 0
  LatticeSources src;
  if (phic) src.liquid_fraction = phic->data(), src.liquid_fraction_prev = phic_prev->data();
  for (int t = 0; t < steps; ++t) lat.step(src);
  std::vector<double> out;
  const std::vector<double> f = lat.populations();
  for (int q = 0; q < 19; ++q)
    for (int z = 1; z < grid.nz; ++z)
      for (int y = 1; y < grid.ny; ++y)
        for (int x = 1; x < grid.nx; ++x) out.push_back(f[q * grid.n() + grid.index(x, y, z)]);
  return out;
}
std::vector<double> phic_field(double solid_value, double amplitude, double shift) {
  const LatticeGrid grid{9, 8, 10};
  std::vector<double> p(grid.n());
  for (int z = 0; z < grid.nz; ++z)
    for (int y = 0; y < grid.ny; ++y)
      for (int x = 0; x < grid.nx; ++x)
        p[grid.index(x, y, z)] = x == 0 || y == 0 || z == 0 ? solid_value
                                 : 0.7 + amplitude * std::sin(0.9 * x + 0.5 * y - 0.7 * z + shift);
  return p;
}
}  // namespace

// The mass source's grad phi_c at a wall (issue 23): the solid plane's phi_c (1: no particle maps
// volume there) is not read; the liquid cell's own value, its mirror image across the wall, stands
// in. (1) With phi_c uniform in the liquid and steady, the mass source vanishes at every liquid cell,
// next to the walls too, so the step is the single-phase one to round-off (reading the solid
// plane's 1 instead gave the wall cells a source of ~(0.3/2)(u_n/0.7) ~ 2e-3 of rho a step).
// (2) Whatever the solid plane holds, the liquid's populations are the same bytes.
TEST(Walls, MassSourceReadsNoSolidPlane) {
  const test::ThreadGuard one(1);
  const auto uniform = phic_field(1.0, 0.0, 0.0);
  const auto plain = liquid_after(nullptr, nullptr, 6), with_phi = liquid_after(&uniform, &uniform, 6);
  double worst = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) worst = std::max(worst, std::abs(with_phi[i] - plain[i]));
  EXPECT_LT(worst, 1e-15);  // populations ~0.02-0.3: a few ulps
  const auto now1 = phic_field(1.0, 0.1, 0.0), before1 = phic_field(1.0, 0.1, 0.2);
  const auto now2 = phic_field(0.25, 0.1, 0.0), before2 = phic_field(0.4, 0.1, 0.2);
  EXPECT_EQ(liquid_after(&now1, &before1, 6), liquid_after(&now2, &before2, 6));
}
