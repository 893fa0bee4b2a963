// Issue 22: physics.drag.velocity: undisturbed. The lattice's own response alpha (the table of
// coupling/self_response.cpp, re-measured here) and a lone sphere settling at u_inf times the
// periodic box's factor, against the interpolated mode's known bias.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "coupling/self_response.hpp"
#include "scene_helpers.hpp"

using namespace slurry;

namespace {
struct AlphaCase { double d, lambda_over_d; };
// the five sub-cell positions the table's A averages
constexpr double kOffsets[5][3] = {{0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}, {0.25, 0.8, 0.1}, {0.5, 0.0, 0.25}, {0.9, 0.35, 0.6}};
int box_cells(const AlphaCase& c) { return std::max(24, 2 * int(std::ceil(4.0 * c.lambda_over_d * c.d))); }
}  // namespace

class SelfResponseTable : public ::testing::TestWithParam<AlphaCase> {};

// Regenerates the table: run with --gtest_filter='*SelfResponseTable*' and read the printed alpha.
using test::long_run;

// The default suite re-measures four entries (a few seconds each); SLURRY_LONG=1 all sixteen.
TEST_P(SelfResponseTable, MatchesTheCompiledTable) {
  const auto c = GetParam();
  const bool subset = (c.d == 0.75 && c.lambda_over_d == 1) || (c.d == 1 && c.lambda_over_d == 1.5) ||
                      (c.d == 1.5 && c.lambda_over_d == 2) || (c.d == 2 && c.lambda_over_d == 1);
  if (!subset && !long_run()) GTEST_SKIP() << "SLURRY_LONG=1 re-measures the whole table";
  test::ThreadGuard one(1);
  double A = 0, lo = 1e9, hi = -1e9, alo = 1e9, ahi = -1e9;
  long steps = 0;
  for (const auto& off : kOffsets) {
    const auto m = measure_self_response(c.d, c.lambda_over_d, 1.0, box_cells(c), off);
    const double a = m.alpha / std::sqrt(m.e2);
    A += a / 5, steps += m.steps;
    lo = std::min(lo, m.alpha), hi = std::max(hi, m.alpha), alo = std::min(alo, a), ahi = std::max(ahi, a);
  }
  std::printf("A d/Delta %.2f lambda/d %.2f L %d: %.5f (A %.5f..%.5f, alpha %.5f..%.5f over the positions, %ld steps)\n",
              c.d, c.lambda_over_d, box_cells(c), A, alo, ahi, lo, hi, steps);
  EXPECT_NEAR(dilute_self_response(c.d, c.lambda_over_d, 1.0) / A, 1.0, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Grid, SelfResponseTable,
                         ::testing::Values(AlphaCase{0.75, 1}, AlphaCase{0.75, 1.5}, AlphaCase{0.75, 2}, AlphaCase{0.75, 3},
                                           AlphaCase{1, 1}, AlphaCase{1, 1.5}, AlphaCase{1, 2}, AlphaCase{1, 3},
                                           AlphaCase{1.5, 1}, AlphaCase{1.5, 1.5}, AlphaCase{1.5, 2}, AlphaCase{1.5, 3},
                                           AlphaCase{2, 1}, AlphaCase{2, 1.5}, AlphaCase{2, 2}, AlphaCase{2, 3}),
                         [](const auto& info) {
                           return fmt::format("d{}_l{}", int(info.param.d * 100), int(info.param.lambda_over_d * 10));
                         });

namespace {
// One sphere in a periodic box of box_d x box_d/2 x box_d/2 d (N = 1), rho_s/rho 4, no contacts or
// lubrication (nothing to touch), the lattice velocity auto (0.05: only tau's floor could bind).
// Settles for `duration` d/u_inf; returns its slip over u_inf averaged over the second half.
double lone_sphere_slip(double d, double lambda_over_d, double re_inf, const char* velocity, double box_d = 48,
                        double duration = 40) {
  const double phi = (M_PI / 6.0) / (box_d * box_d * box_d / 4.0);  // one particle
  auto spec = test::spec_with({fmt::format("numerics.d_over_dx={}", d), fmt::format("numerics.lambda_over_d={}", lambda_over_d),
                               fmt::format("suspension.d_over_nx={:.17g}", 1.0 / box_d),
                               fmt::format("suspension.solids_fraction={:.17g}", phi * 1.0000001),
                               fmt::format("suspension.re_inf={}", re_inf), "physics.contacts=false",
                               "physics.lubrication=false", std::string("physics.drag.velocity=") + velocity});
  const auto lu = derive_lattice_units(spec);
  EXPECT_EQ(lu.n_particles, 1);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  const long steps = std::lround(duration * lu.steps_per_time_unit), every = std::max(1L, steps / 200);
  double sum = 0;
  int n = 0;
  for (long s = 1; s <= steps; ++s) {
    scene.step(s % every == 0);
    if (s % every == 0) {
      const Sample row = scene.sample();
      if (s > steps / 2) sum += row.us / (1.0 - lu.solids_fraction), ++n;
    }
  }
  EXPECT_TRUE(scene.failure().empty()) << scene.failure();
  return sum / n;
}
}  // namespace

struct LoneCase { double d, lambda_over_d, re_inf; };
class LoneSphere : public ::testing::TestWithParam<LoneCase> {};

namespace {
// 8 pi mu R_xx: the regular part at the origin of the periodic Stokeslet of an Lx x Ly x Lz cell (zero mean
// flow), by Hasimoto's Ewald split with parameter xi (the result does not depend on it).
double periodic_stokeslet_regular_xx(double Lx, double Ly, double Lz, double xi) {
  const double V = Lx * Ly * Lz, sp = std::sqrt(M_PI);
  double s = 0;
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      for (int k = -3; k <= 3; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double x = i * Lx, y = j * Ly, z = k * Lz, r = std::sqrt(x * x + y * y + z * z), e = std::exp(-xi * xi * r * r);
        const double A = std::erfc(xi * r) / r + 2 * xi / sp * (2 * xi * xi * r * r - 3) * e;
        const double B = std::erfc(xi * r) / (r * r * r) + 2 * xi / sp * (1 - 2 * xi * xi * r * r) * e / (r * r);
        s += A + B * x * x;
      }
  for (int i = -10; i <= 10; ++i)
    for (int j = -10; j <= 10; ++j)
      for (int k = -10; k <= 10; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double kx = 2 * M_PI * i / Lx, ky = 2 * M_PI * j / Ly, kz = 2 * M_PI * k / Lz, k2 = kx * kx + ky * ky + kz * kz;
        const double q = k2 / (4 * xi * xi);
        s += (1 - kx * kx / k2) * 8 * M_PI / k2 * (1 + q + 2 * q * q) * std::exp(-q) / V;
      }
  return s - 8 * xi / sp;
}
}  // namespace

// The box factor f of the 48 x 24 x 24 d box (one sphere settling along the long axis), measured on the
// sphere itself (LoneSphere.BoxFactor: boxes of 24, 48 and 96 d, both modes, f(48) = u48/(2 u96 - u48)):
// 0.941-0.954 at Re_inf 0.1, 0.991-0.994 at 1.85, 0.998 at 10. At Re 0.1 the test takes Hasimoto's Stokes factor
// of this box, U/U_0 = 1 + (3/4) a S = 0.939 (a = d/2, S = 8 pi mu R_xx = -0.16250/d the regular part of
// the periodic Stokeslet for the 2:1:1 cell by Ewald summation; -3.78306/L for a cube, the classical
// 1 - 2.8373 a/L; the O(a^3/V) term is 1e-5; BoxFactor.HasimotoEwaldSum); at Re 1.85 and 10 the Oseen length d/Re_inf is far below
// the 24 d cross-section and the images are screened.
double box_factor(double re) {
  if (re < 1) return 1 + 0.75 * 0.5 * periodic_stokeslet_regular_xx(48, 24, 24, 3.0 / 24);  // d = 1, Hasimoto (0.939)
  return re < 5 ? 0.992 : 0.998;  // measured (LoneSphere.BoxFactor)
}
// The issue's measurement of the interpolated mode (Re_inf 1.85, 40 d/u_inf), [d/Delta][lambda/d 1, 1.5, 3].
double issue_interpolated(double d, double l) {
  const int i = d < 0.9 ? 0 : d < 1.5 ? 1 : 2, j = l < 1.2 ? 0 : l < 2 ? 1 : 2;
  constexpr double t[3][3] = {{1.176, 1.151, 1.082}, {1.205, 1.169, 1.085}, {1.278, 1.199, 1.094}};
  return t[i][j];
}
// The default suite runs this subset; SLURRY_LONG=1 runs the whole grid (about 3 minutes on one thread).
bool in_default_subset(const LoneCase& c) {
  return (c.re_inf == 1.85 && (c.d <= 1.0 || c.lambda_over_d <= 1.5)) ||
         (c.re_inf != 1.85 && c.d == 0.75 && c.lambda_over_d <= 1.5);
}

// Undisturbed: within the issue's bound of u_inf f, 2% at Re_inf 1.85 and 3% at 0.1 and 10, at every point
// (the largest errors measured: -1.8% and +1.6% at d = 2 Delta, Re 1.85; docs/method.md). Interpolated: the
// issue's measurement (Re 1.85), biased high everywhere, and farther from u_inf f than undisturbed up to
// Re 1.85 (at Re 10 the interpolated mode's own error is already small).
TEST_P(LoneSphere, SettlesAtUinfTimesTheBoxFactor) {
  const auto c = GetParam();
  if (!in_default_subset(c) && !long_run()) GTEST_SKIP() << "SLURRY_LONG=1 runs the full grid";
  test::ThreadGuard one(1);
  const double und = lone_sphere_slip(c.d, c.lambda_over_d, c.re_inf, "undisturbed");
  const double interp = lone_sphere_slip(c.d, c.lambda_over_d, c.re_inf, "interpolated");
  const double f = box_factor(c.re_inf);
  std::printf("lone d/Delta %.2f lambda/d %.1f Re %.2f: undisturbed %.4f interpolated %.4f (/ f: %.4f %.4f)\n", c.d,
              c.lambda_over_d, c.re_inf, und, interp, und / f, interp / f);
  const double tol = c.re_inf == 1.85 ? 0.02 : 0.03;
  EXPECT_NEAR(und / f, 1.0, tol);
  EXPECT_GT(interp, 1.0);  // biased high: the particle's own force drags the liquid it sees along
  if (c.re_inf == 1.85) EXPECT_NEAR(interp, issue_interpolated(c.d, c.lambda_over_d), 0.02);
  if (c.re_inf < 5) EXPECT_LT(std::abs(und - f), std::abs(interp - f));
  RecordProperty("undisturbed", std::to_string(und));
  RecordProperty("interpolated", std::to_string(interp));
}

INSTANTIATE_TEST_SUITE_P(Grid, LoneSphere,
                         ::testing::Values(LoneCase{0.75, 1, 1.85}, LoneCase{0.75, 1.5, 1.85}, LoneCase{0.75, 3, 1.85},
                                           LoneCase{1, 1, 1.85}, LoneCase{1, 1.5, 1.85}, LoneCase{1, 3, 1.85},
                                           LoneCase{2, 1, 1.85}, LoneCase{2, 1.5, 1.85}, LoneCase{2, 3, 1.85},
                                           LoneCase{0.75, 1, 0.1}, LoneCase{0.75, 1.5, 0.1}, LoneCase{0.75, 3, 0.1},
                                           LoneCase{1, 1, 0.1}, LoneCase{1, 1.5, 0.1}, LoneCase{1, 3, 0.1},
                                           LoneCase{2, 1, 0.1}, LoneCase{2, 1.5, 0.1}, LoneCase{2, 3, 0.1},
                                           LoneCase{0.75, 1, 10}, LoneCase{0.75, 1.5, 10}, LoneCase{0.75, 3, 10},
                                           LoneCase{1, 1, 10}, LoneCase{1, 1.5, 10}, LoneCase{1, 3, 10},
                                           LoneCase{2, 1, 10}, LoneCase{2, 1.5, 10}, LoneCase{2, 3, 10}),
                         [](const auto& info) {
                           return fmt::format("d{}_l{}_re{}", int(info.param.d * 100), int(info.param.lambda_over_d * 10),
                                              int(info.param.re_inf * 100));
                         });

// alpha, measured on the liquid velocity (j + f/2)/rho, does not depend on tau (the table's tau = 1).
TEST(SelfResponse, IsIndependentOfTau) {
  test::ThreadGuard one(1);
  const double off[3] = {0.25, 0.8, 0.1};
  const double a1 = measure_self_response(1.0, 1.0, 1.0, 24, off).alpha;
  for (double tau : {0.6, 1.7}) {
    const double a = measure_self_response(1.0, 1.0, tau, 24, off).alpha;
    std::printf("alpha at tau %.2f: %.5f, at tau 1: %.5f\n", tau, a, a1);
    EXPECT_NEAR(a / a1, 1.0, 0.02) << "tau " << tau;
  }
}

// The frozen particle in a stream (SLURRY_LONG=1, prints): the force's response with the stream's own
// response through the particle's volume removed, in cubes of 24 and 48 cells and in the lone-sphere
// box's shape (48 x 24 x 24 cells at d = Delta); g_iso against the static isolated alpha. Its g is about
// twice the moving particle's at Re 1.85-10 (docs/method.md), so oseen_reduction is not taken from it.
TEST(SelfResponse, OseenReductionFrozen) {
  if (!long_run()) GTEST_SKIP();
  test::ThreadGuard one(1);
  const double off[3] = {0.25, 0.8, 0.1};
  for (double re : {0.1, 0.5, 1.85, 5.0, 10.0})
    for (auto [L, st] : {std::pair{24, 1}, std::pair{24, 2}, std::pair{48, 1}}) {
      const double tau = 0.5 + 3.0 * 0.04 / re;
      const auto m0 = measure_self_response(1.0, 1.0, tau, L, off, 2e-5, 40000, 0.0, st);
      const auto m = measure_self_response(1.0, 1.0, tau, L, off, 2e-5, 60000, re, st);
      std::printf("box %dx%d Re %.2f: alpha0 %.5f (box %.5f) alpha_box(Re) %.5f g_box %.4f g_iso %.4f\n", st * L, L, re,
                  m0.alpha, m0.alpha_box, m.alpha_box, m.alpha_box / m0.alpha_box, m.alpha_box / m0.alpha);
    }
}

// The box factor measured on the settling sphere itself (SLURRY_LONG=1): the slip in boxes of 48 and 96 d
// (d = 0.75 Delta, lambda = 3 d, both modes), f(48) = u(48) / u(inf) with u(inf) = 2 u(96) - u(48).
TEST(LoneSphere, BoxFactor) {
  if (!long_run()) GTEST_SKIP();
  test::ThreadGuard one(1);
  for (double re : {0.1, 1.85, 10.0})
    for (const char* v : {"interpolated", "undisturbed"}) {
      const double u48 = lone_sphere_slip(0.75, 3.0, re, v, 48), u96 = lone_sphere_slip(0.75, 3.0, re, v, 96);
      const double u24 = lone_sphere_slip(0.75, 3.0, re, v, 24);
      std::printf("box factor Re %.2f %s: u24 %.4f u48 %.4f u96 %.4f f48 %.4f\n", re, v, u24, u48, u96, u48 / (2 * u96 - u48));
    }
}

// Regenerates the table of oseen_reduction (SLURRY_LONG=1): bisection on g until the lone sphere's slip,
// extrapolated in 1/L from boxes of 48 and 96 d to the isolated sphere, is u_inf.
TEST(LoneSphere, CalibrateOseenReduction) {
  if (!long_run()) GTEST_SKIP();
  test::ThreadGuard one(1);
  for (double re : {0.1, 0.5, 1.85, 5.0, 10.0}) {
    double lo = 0.0, hi = 1.2;
    for (int it = 0; it < 10; ++it) {
      const double g = 0.5 * (lo + hi);
      set_oseen_reduction_override(g);
      const double u48 = lone_sphere_slip(0.75, 3.0, re, "undisturbed", 48);
      const double u96 = lone_sphere_slip(0.75, 3.0, re, "undisturbed", 96);
      (2 * u96 - u48 > 1.0 ? lo : hi) = g;  // too fast: more correction
    }
    set_oseen_reduction_override(-1);
    std::printf("oseen calibration Re %.2f (Re_w %.4f): g %.4f\n", re, re * disturbance_width(2.25) / 0.75, 0.5 * (lo + hi));
  }
}

// Does the dilute alpha hold in a dense suspension? A frozen packing (d = Delta, the base case's box and
// viscosity), the neighbours resisting with their drag (SLURRY_LONG=1, prints).
TEST(SelfResponse, DenseFrozenPacking) {
  if (!long_run()) GTEST_SKIP();
  test::ThreadGuard one(1);
  const LatticeUnits base = derive_lattice_units(test::spec_with({}));  // the base case's box and viscosity
  for (double phi : {0.3, 0.35, 0.5})
    for (double l : {1.0, 1.5, 3.0}) {
      const std::size_t N = std::size_t(std::llround(phi * double(base.n_cells) / (M_PI / 6)));
      const auto r = measure_dense_self_response(1.0, l, base.nu, base.nx, N, 1, 3);
      std::printf("dense phi %.2f lambda/d %.1f: alpha %.5f (dilute %.5f) c %.3f, model c %.3f, phi_seen %.3f\n", phi, l,
                  r.alpha, r.alpha_dilute, r.c, r.c_model, r.phi_seen);
    }
}


// The Stokes box factor the tests and docs quote: a cube gives Hasimoto's 1 - 2.8373 a/L (S L = -3.78306);
// the lone-sphere box (48 x 24 x 24 d, settling along the long axis) S = -0.16250/d, U/U_0 = 1 + (3/4)(d/2) S.
TEST(BoxFactor, HasimotoEwaldSum) {
  for (double xi : {2.5, 3.5}) EXPECT_NEAR(periodic_stokeslet_regular_xx(1, 1, 1, xi), -kStokesletImagesCube, 1e-5);
  EXPECT_NEAR(periodic_stokeslet_regular_xx(2, 1, 1, 3.0), -kStokesletImagesLong211, 1e-5);  // self_response's images
  const double S = periodic_stokeslet_regular_xx(48, 24, 24, 3.0 / 24);
  EXPECT_NEAR(S, -0.16250, 1e-5);
  EXPECT_NEAR(1 + 0.75 * 0.5 * S, 0.9391, 1e-4);
}
