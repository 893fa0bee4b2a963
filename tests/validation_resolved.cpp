// The resolved coupling (physics.coupling: resolved, issue 20): Stokes drag of simple-cubic arrays
// against Zick & Homsy (1982), conservation of mass and momentum with moving spheres, the same bytes
// for any thread count, and the spec's refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "periodic_images.hpp"
#include "scene_helpers.hpp"

using namespace slurry;

namespace {
// One sphere in a periodic cube of L cells at solids fraction phi: d = (6 phi / pi)^(1/3) L cells
// (a real value, so that the cube is a whole number of cells at the exact phi).
RunSpec array_spec(double phi, int L, double re_inf, std::vector<std::string> extra = {}) {
  const double d = std::cbrt(6.0 * phi / M_PI) * L;
  std::vector<std::string> o = {"physics.coupling=resolved", "suspension.box_shape=[1, 1, 1]",
                                fmt::format("numerics.d_over_dx={:.17g}", d),
                                fmt::format("suspension.d_over_nx={:.17g}", d / L),
                                fmt::format("suspension.solids_fraction={:.17g}", phi), fmt::format("suspension.re_inf={}", re_inf),
                                fmt::format("numerics.u_inf_lattice={:.6g}", 0.05 / d),  // nu = u d / Re = 1 / Re: tau 3.5 at Re 0.05
                                "physics.contacts=false", "physics.lubrication=false", "physics.rotation=true"};
  o.insert(o.end(), extra.begin(), extra.end());
  return test::spec_with(o);
}
}  // namespace

struct ArrayCase { double phi; int L; double k_zick_homsy; };
void PrintTo(const ArrayCase& c, std::ostream* os) { *os << "phi " << c.phi << " L " << c.L; }
class ZickHomsy : public ::testing::TestWithParam<ArrayCase> {};

// K = F / (3 pi mu d U) with U the superficial slip: in the settling scene the liquid's body force
// plays the mean pressure gradient, so F is the sphere's whole net weight (rho_s - rho) g V_p, and
// with g from eq. A1, K = (1 + 0.15 Re_inf^0.687) / us. Re_inf = 0.05: Stokes flow (the inertial
// correction of K at the slip's Re ~ 0.01 is below 0.1%). One time unit d/u_inf is 8-22 viscous
// times L^2/nu of the cube, so the second half of a run of 1 d/u_inf is steady to 1e-5.
// Tolerances: at d ~ 12 Delta the 3% (the retraction of the markers, 0.42 Delta, was fitted
// at phi = 0.125, L = 20; phi = 0.216 is not fitted). The convergence in d/Delta is shown, and held:
// at d ~ 8 Delta the diffuse boundary adds drag (measured +3.7% / +5.0%), 7%; at d ~ 16 Delta 3%
// (measured -1.1% / -1.3%; at 12: +0.1% / +0.6%).
TEST_P(ZickHomsy, DragOfASimpleCubicArray) {
  const ArrayCase c = GetParam();
  const RunSpec spec = array_spec(c.phi, c.L, 0.05);
  const LatticeUnits lu = derive_lattice_units(spec);
  ASSERT_EQ(lu.n_particles, 1);
  ASSERT_NEAR(lu.solids_fraction, c.phi, 1e-9);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  const long steps = std::lround(1.0 * lu.steps_per_time_unit), every = steps / 40;
  double sum = 0;
  int n = 0;
  for (long s = 1; s <= steps; ++s) {
    scene.step(s % every == 0);
    if (s % every == 0 && s > steps / 2) sum += scene.sample().us, ++n;
  }
  ASSERT_TRUE(scene.failure().empty()) << scene.failure();
  const double K = (1.0 + 0.15 * std::pow(0.05, 0.687)) / (sum / n), err = K / c.k_zick_homsy - 1.0;
  std::printf("Zick-Homsy phi %.3f d %.2f Delta (L %d): K %.4f against %.3f (%+.2f%%)\n", c.phi, lu.d, c.L, K,
              c.k_zick_homsy, 100 * err);
  const double tol = lu.d < 10 ? 0.07 : 0.03;
  EXPECT_LT(std::abs(err), tol) << "K " << K;
}

// Zick & Homsy (1982), Table 2, simple cubic: K = 4.292 at phi = 0.125, 7.442 at 0.216; and the dilute
// limit, one sphere of d = 12 Delta in a cube of 45 cells (phi = 0.01), against Hasimoto's (1959)
// series K = 1 / (1 - 1.7601 phi^(1/3) + phi - 1.5593 phi^2) = 1.585 (its next terms are O(phi^(8/3)),
// ~1e-5 here).
INSTANTIATE_TEST_SUITE_P(Resolutions, ZickHomsy,
                         ::testing::Values(ArrayCase{0.01, 45, 1.0 / (1.0 - 1.7601 * std::cbrt(0.01) + 0.01 - 1.5593e-4)},
                                           ArrayCase{0.125, 13, 4.292}, ArrayCase{0.125, 20, 4.292},
                                           ArrayCase{0.125, 26, 4.292}, ArrayCase{0.216, 11, 7.442},
                                           ArrayCase{0.216, 16, 7.442}, ArrayCase{0.216, 21, 7.442}),
                         [](const ::testing::TestParamInfo<ArrayCase>& i) {
                           return fmt::format("phi{}_L{}", int(std::lround(i.param.phi * 1000)), i.param.L);
                         });

namespace {
// A few spheres settling, colliding and lubricated in a small box of the paper's shape.
RunSpec moving_spheres(std::vector<std::string> extra = {}) {
  std::vector<std::string> o = {"physics.coupling=resolved", "numerics.d_over_dx=8", "suspension.d_over_nx=0.25",
                                "suspension.solids_fraction=0.25", "physics.rotation=true"};
  o.insert(o.end(), extra.begin(), extra.end());
  return test::spec_with(o);
}
}  // namespace

// No mass source in resolved mode: the lattice's sum of rho is conserved to round-off (1e-13 over
// 400 steps: ~1e-16 a step on 8192 cells). The total momentum (lattice, which holds the liquid inside
// the spheres, plus the spheres' excess mass) is zero: the body force and the net weights cancel by
// construction and the boundary force gives the liquid what it takes from the spheres; the remedy
// corrects only round-off, so the momentum stays at round-off of the total (1e-12 of M u_inf).
TEST(ResolvedConservation, MassAndMomentumWithMovingSpheres) {
  const RunSpec spec = moving_spheres({"physics.momentum_remedy=none"});
  const LatticeUnits lu = derive_lattice_units(spec);
  ASSERT_GE(lu.n_particles, 4);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  double max_speed = 0;
  for (int s = 1; s <= 400; ++s) {
    scene.step(s % 50 == 0);
    if (s % 50 != 0) continue;
    const Sample row = scene.sample();
    EXPECT_NEAR(row.liquid_mass, 1.0, 1e-13) << "step " << s;
    for (int a = 0; a < 3; ++a) EXPECT_LT(std::abs(row.momentum[a]), 1e-12) << "axis " << a << " step " << s;
    max_speed = std::max(max_speed, std::abs(row.mean_upx));
  }
  ASSERT_TRUE(scene.failure().empty()) << scene.failure();
  EXPECT_GT(max_speed, 0.05) << "the spheres should be settling";
}

// Interpolation per sphere, spreading by z slabs in two colours in a fixed order: any thread count
// gives the same bytes (4 slabs of 16 cells along z at d = 8 Delta, 61 spheres).
TEST(ResolvedCoupling, SameBytesForAnyThreadCount) {
  const RunSpec spec = moving_spheres({"suspension.box_shape=[1, 1, 2]", "suspension.d_over_nx=0.25"});
  const auto one = test::run_scene(spec, 1, 60), two = test::run_scene(spec, 2, 60);
  ASSERT_TRUE(one.failure.empty()) << one.failure;
  ASSERT_EQ(one.values.size(), two.values.size());
  EXPECT_EQ(0, std::memcmp(one.values.data(), two.values.data(), one.values.size() * sizeof(double)));
  EXPECT_EQ(one.ids, two.ids);
}

TEST(ResolvedSpec, RefusesEachModesOutOfRangeDiameter) {
  auto msg = test::spec_error_message([] { derive_lattice_units(test::spec_with({"numerics.d_over_dx=4"})); });
  EXPECT_NE(msg.find("numerics.d_over_dx = 4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("[0.75, 2]"), std::string::npos) << msg;
  msg = test::spec_error_message(
      [] { derive_lattice_units(test::spec_with({"physics.coupling=resolved", "numerics.d_over_dx=2"})); });
  EXPECT_NE(msg.find("[8, 24]"), std::string::npos) << msg;
}

TEST(ResolvedSpec, BoxShapeNamesTheSideThatIsNotWhole) {
  const auto lu = derive_lattice_units(test::spec_with({"suspension.box_shape=[1, 1, 1]", "suspension.d_over_nx=0.05"}));
  EXPECT_EQ(lu.nx, 20);
  EXPECT_EQ(lu.ny, 20);
  EXPECT_EQ(lu.nz, 20);
  auto msg = test::spec_error_message(
      [] { derive_lattice_units(test::spec_with({"suspension.box_shape=[3, 1, 1]", "suspension.d_over_nx=0.05"})); });
  EXPECT_NE(msg.find("ny = 6.66667 cells"), std::string::npos) << msg;
  msg = test::spec_error_message([] { test::spec_with({"suspension.box_shape=[1, 1]"}); });
  EXPECT_NE(msg.find("suspension.box_shape"), std::string::npos) << msg;
  EXPECT_NE(msg.find("three numbers"), std::string::npos) << msg;
  msg = test::spec_error_message([] { test::spec_with({"suspension.box_shape=[1, -1, 1]"}); });
  EXPECT_NE(msg.find("(0.0, 64.0]"), std::string::npos) << msg;
}

// One sphere of d = 8 Delta settling at Re_inf 1.85 in a periodic cube of 12 d, against eq. A1 (the
// Schiller-Naumann u_inf the lattice's gravity is derived from). The periodic images slow a sphere by
namespace {
// One sphere of d Delta settling at Re_inf in a periodic cube of L d: its mean speed over the last
// third of `duration` d/u_inf, over u_inf (eq. A1: Schiller-Naumann, so 1 for a sphere alone).
double lone_sphere_speed(double d, double L, double re_inf, double duration) {
  const double phi = (M_PI / 6.0) / (L * L * L);
  const RunSpec spec = test::spec_with({"physics.coupling=resolved", "suspension.box_shape=[1, 1, 1]",
                                        fmt::format("numerics.d_over_dx={}", d), fmt::format("suspension.d_over_nx={:.17g}", 1.0 / L),
                                        fmt::format("suspension.solids_fraction={:.17g}", phi * 1.0000001),
                                        fmt::format("suspension.re_inf={}", re_inf), "physics.contacts=false",
                                        "physics.lubrication=false", "physics.rotation=true"});
  const LatticeUnits lu = derive_lattice_units(spec);
  EXPECT_EQ(lu.n_particles, 1);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  const long steps = std::lround(duration * lu.steps_per_time_unit), every = std::lround(0.5 * lu.steps_per_time_unit);
  double sum = 0;
  int n = 0;
  for (long s = 1; s <= steps; ++s) {
    scene.step(s % every == 0);
    if (s % every == 0 && s > 2 * steps / 3) sum += scene.sample().us / (1.0 - lu.solids_fraction), ++n;
  }
  EXPECT_TRUE(scene.failure().empty()) << scene.failure();
  return sum / n;
}
}  // namespace

// The box factor at finite Re (tests/periodic_images.hpp): the images' Oseenlets, summed like
// Hasimoto's Stokeslets, reproduce his sums in Stokes flow (-3.78306 / L for a cube, 2.8373 x 4/3;
// -0.16250 / d for the 48 x 24 x 24 d cell by Ewald summation, BoxFactor.HasimotoEwaldSum), to the
// 1e-5 of the extrapolation in the regularisation width.
TEST(BoxFactor, OseenImagesAreHasimotosInStokesFlow) {
  EXPECT_NEAR(test::periodic_oseen_s(1, 1, 1, 0.0), -3.78306, 2e-5);
  EXPECT_NEAR(test::periodic_oseen_s(12, 12, 12, 0.0) * 12, -3.78306, 2e-5);
  EXPECT_NEAR(test::periodic_oseen_s(48, 24, 24, 0.0), -0.16250, 2e-5);
  // At Re_inf 1.85 the wake of the image straight upstream carries liquid along with the sphere:
  // the factor of a cube of 12 d is 1.0245 where Hasimoto's series gives 0.882.
  std::printf("Oseen box factor, cube of 9 / 12 / 16 d at Re_inf 1.85: %.4f / %.4f / %.4f\n",
              test::oseen_box_factor(9, 9, 9, 1.85), test::oseen_box_factor(12, 12, 12, 1.85),
              test::oseen_box_factor(16, 16, 16, 1.85));
}

// The periodicity correction at Re_inf 1.85, at d = 8 Delta: the speed in a cube of 9 d over that in
// a cube of 12 d against the ratio of their Oseen box factors, 1.0060 / 1.0245 = 0.982; the drag's
// resolution error at d = 8 (+3.7% in the Stokes arrays above) cancels in the ratio. Measured
// (2026-12-24): 0.968 / 0.991 = 0.977 (and in cubes of 6 / 16 d: 0.900 / 0.999, against Oseen
// 0.955 / 1.034). 1.5%: three times the 0.5% measured at 9 d, below the 2.5% by which the Oseen sum
// misses at 6 d, where the neighbours sit in each other's near field. ~70 s on one thread.
TEST(ResolvedLoneSphere, BoxFactorAtReynolds185FollowsTheOseenImages) {
  const double u9 = lone_sphere_speed(8, 9, 1.85, 30), u12 = lone_sphere_speed(8, 12, 1.85, 30);
  const double f9 = test::oseen_box_factor(9, 9, 9, 1.85), f12 = test::oseen_box_factor(12, 12, 12, 1.85);
  std::printf("lone sphere d = 8 Delta, Re_inf 1.85: %.4f u_inf in a cube of 9 d, %.4f in 12 d; ratio %.4f, Oseen %.4f\n",
              u9, u12, u9 / u12, f9 / f12);
  EXPECT_NEAR(u9 / u12, f9 / f12, 0.015);
}

// A lone sphere at Re_inf 1.85 against Schiller-Naumann (eq. A1: u_inf) times the periodic box
// factor, at d = 12 Delta (the drag's resolution error there: +0.1% in the Stokes arrays above), in a
// cube of 9 d (Oseen factor 1.0060): the 3%. Hasimoto's Stokes factor (0.842) does not apply
// at this Re. Measured (2026-12-24): 0.9836 u_inf, -2.2% (at d = 8 Delta 0.9682: the resolution
// error). 30 d/u_inf (steady to 0.2% after 20); ~4 min on one thread, so SLURRY_LONG=1 only.
TEST(ResolvedLoneSphere, SettlesAtSchillerNaumannTimesTheOseenBoxFactor) {
  if (!test::long_run()) GTEST_SKIP() << "SLURRY_LONG=1 runs it (d = 12 Delta, ~4 min)";
  const double u = lone_sphere_speed(12, 9, 1.85, 30), f = test::oseen_box_factor(9, 9, 9, 1.85);
  std::printf("lone sphere d = 12 Delta, Re_inf 1.85, cube of 9 d: %.4f u_inf, Schiller-Naumann x Oseen box factor %.4f (%+.2f%%)\n",
              u, f, 100 * (u / f - 1));
  EXPECT_NEAR(u / f, 1.0, 0.03);
}
