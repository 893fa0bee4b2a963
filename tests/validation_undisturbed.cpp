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
// the three sub-cell positions the table averages
constexpr double kOffsets[3][3] = {{0.5, 0.5, 0.5}, {0.0, 0.0, 0.0}, {0.25, 0.8, 0.1}};
int box_cells(const AlphaCase& c) { return std::max(24, 2 * int(std::ceil(4.0 * c.lambda_over_d * c.d))); }
}  // namespace

class SelfResponseTable : public ::testing::TestWithParam<AlphaCase> {};

// Regenerates the table: run with --gtest_filter='*SelfResponseTable*' and read the printed alpha.
TEST_P(SelfResponseTable, MatchesTheCompiledTable) {
  const auto c = GetParam();
  test::ThreadGuard one(1);
  double mean = 0, lo = 1e9, hi = -1e9, box = 0;
  long steps = 0;
  for (const auto& off : kOffsets) {
    const auto m = measure_self_response(c.d, c.lambda_over_d, 1.0, box_cells(c), off);
    mean += m.alpha / 3, box += m.alpha_box / 3, steps += m.steps;
    lo = std::min(lo, m.alpha), hi = std::max(hi, m.alpha);
  }
  std::printf("alpha d/Delta %.2f lambda/d %.2f L %d: %.5f (sub-cell %.5f..%.5f, in the box %.5f, %ld steps)\n", c.d,
              c.lambda_over_d, box_cells(c), mean, lo, hi, box, steps);
  EXPECT_NEAR(dilute_self_response(c.d, c.lambda_over_d) / mean, 1.0, 0.01);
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

// Stokes periodic-box factor of the 48 x 24 x 24 d box (one sphere, settling along the long axis):
// U/U_0 = 1 + (3/4) a S with a = d/2 and S = 8 pi mu R_xx = -0.16250/d the regular part of the periodic
// Stokeslet at the origin (Hasimoto's Ewald sum for the rectangular cell; -3.78306/L for a cube, i.e.
// the classical 1 - 2.8373 a/L); the O(a^3/V) term is ~1e-5. Finite Re screens the images (Oseen
// length d/Re_inf against the 24 d cross-section), so at Re 1.85 and 10 the true factor lies between
// this and 1.
constexpr double kBoxFactor = 0.9391;
// The issue's measurement of the interpolated mode (Re_inf 1.85, 40 d/u_inf), [d/Delta][lambda/d 1, 1.5, 3].
double issue_interpolated(double d, double l) {
  const int i = d < 0.9 ? 0 : d < 1.5 ? 1 : 2, j = l < 1.2 ? 0 : l < 2 ? 1 : 2;
  constexpr double t[3][3] = {{1.176, 1.151, 1.082}, {1.205, 1.169, 1.085}, {1.278, 1.199, 1.094}};
  return t[i][j];
}
// The default suite runs this subset; SLURRY_LONG=1 runs the whole grid (about 3 minutes on one thread).
bool in_default_subset(const LoneCase& c) {
  return (c.re_inf == 1.85 && c.d <= 1.0) || (c.re_inf == 1.85 && c.d == 2.0 && c.lambda_over_d == 1.5) ||
         (c.re_inf != 1.85 && c.d == 0.75 && c.lambda_over_d == 1.5);
}

// What holds today (issue 22 is not closed by it): the interpolated mode reproduces the issue's bias,
// and the undisturbed mode is closer to u_inf times the box factor at every point. The issue's 2% (3%
// at Re 0.1 and 10) is not met: docs/method.md, "Undisturbed velocity", has the table.
TEST_P(LoneSphere, UndisturbedIsCloserToTheBoxFactorThanInterpolated) {
  const auto c = GetParam();
  const char* env = std::getenv("SLURRY_LONG");
  if (!in_default_subset(c) && !(env && std::string(env) == "1")) GTEST_SKIP() << "SLURRY_LONG=1 runs the full grid";
  test::ThreadGuard one(1);
  const double und = lone_sphere_slip(c.d, c.lambda_over_d, c.re_inf, "undisturbed");
  const double interp = lone_sphere_slip(c.d, c.lambda_over_d, c.re_inf, "interpolated");
  std::printf("lone d/Delta %.2f lambda/d %.1f Re %.2f: undisturbed %.4f interpolated %.4f\n", c.d, c.lambda_over_d,
              c.re_inf, und, interp);
  EXPECT_GT(interp, 1.0);  // biased high: the particle's own force drags the liquid it sees along
  if (c.re_inf == 1.85) EXPECT_NEAR(interp, issue_interpolated(c.d, c.lambda_over_d), 0.02);
  EXPECT_LT(std::abs(und - kBoxFactor), std::abs(interp - kBoxFactor));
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

// The Oseen reduction g = alpha(Re)/alpha(0) of the response: the frozen particle in a stream at the
// slip Reynolds number Re = V d/nu (V = 0.04 Delta/Delta_t, tau from it), same box, one sub-cell position.
struct OseenCase { double d, lambda_over_d, re; };
class SelfResponseOseen : public ::testing::TestWithParam<OseenCase> {};
TEST_P(SelfResponseOseen, ReductionFollowsTheFit) {
  const auto c = GetParam();
  test::ThreadGuard one(1);
  const AlphaCase a{c.d, c.lambda_over_d};
  const double off[3] = {0.25, 0.8, 0.1};
  const double tau = 0.5 + 3.0 * 0.04 * c.d / c.re;
  const auto m0 = measure_self_response(c.d, c.lambda_over_d, tau, box_cells(a), off);
  const auto m = measure_self_response(c.d, c.lambda_over_d, tau, box_cells(a), off, 2e-5, 40000, c.re);
  const double g = m.alpha_box / m0.alpha_box;
  std::printf("oseen d/Delta %.2f lambda/d %.1f Re %.2f Re_lambda %.3f tau %.4f: g %.4f, volume gain %.4f, static alpha_box %.5f (%ld steps)\n",
              c.d, c.lambda_over_d, c.re, c.re * c.lambda_over_d, tau, g, m.volume_gain, m0.alpha_box, m.steps);
  EXPECT_NEAR(oseen_reduction(c.re) / g, 1.0, 0.15);
}
INSTANTIATE_TEST_SUITE_P(Grid, SelfResponseOseen,
                         ::testing::Values(OseenCase{1, 1, 0.1}, OseenCase{1, 1, 0.5}, OseenCase{1, 1, 1.85}, OseenCase{1, 1, 5},
                                           OseenCase{1, 1, 10}, OseenCase{1, 3, 0.1}, OseenCase{1, 3, 0.5},
                                           OseenCase{1, 3, 1.85}, OseenCase{1, 3, 5}, OseenCase{1, 3, 10},
                                           OseenCase{2, 1.5, 1.85}, OseenCase{0.75, 1.5, 10}),
                         [](const auto& info) {
                           return fmt::format("d{}_l{}_re{}", int(info.param.d * 100), int(info.param.lambda_over_d * 10),
                                              int(info.param.re * 100));
                         });
