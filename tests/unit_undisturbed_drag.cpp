// physics.drag.velocity (issue 22): the key, the self-response helpers, and the undisturbed drag's
// exchange: the liquid takes exactly the impulse the particles lose, as with the interpolated velocity.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "coupling/coupling.hpp"
#include "coupling/self_response.hpp"
#include "scene_helpers.hpp"

using namespace slurry;

TEST(DragVelocity, KeyParsesAndRefusesOtherValues) {
  EXPECT_FALSE(test::spec_with({}).drag_undisturbed);  // default: interpolated (the paper)
  EXPECT_TRUE(test::spec_with({"physics.drag.velocity=undisturbed"}).drag_undisturbed);
  const std::string m = test::spec_error_message([] { test::spec_with({"physics.drag.velocity=disturbed"}); });
  EXPECT_NE(m.find("physics.drag.velocity"), std::string::npos) << m;
  EXPECT_NE(m.find("'disturbed'"), std::string::npos) << m;
  EXPECT_NE(m.find("interpolated, undisturbed"), std::string::npos) << m;
}

TEST(SelfResponse, TableAndHelpers) {
  // the table's nodes come back exactly; outside it, the edge values; uniform mapping: none
  EXPECT_NEAR(dilute_self_response(1.0, 1.5, 1.0), 0.16588, 1e-12);
  EXPECT_NEAR(dilute_self_response(0.75, 1.0, 0.25), 0.10811 * 0.5, 1e-12);
  EXPECT_EQ(dilute_self_response(0.5, 1.0, 1.0), dilute_self_response(0.75, 1.0, 1.0));
  EXPECT_EQ(dilute_self_response(1.0, INFINITY, 1.0), 0.0);
  const double mid = dilute_self_response(1.25, 1.5, 1.0);
  EXPECT_GT(mid, dilute_self_response(1.0, 1.5, 1.0));
  EXPECT_LT(mid, dilute_self_response(1.5, 1.5, 1.0));
  // Oseen reduction: 1 at rest, falling, Oseen's 1/Re far out
  EXPECT_EQ(oseen_reduction(0.0), 1.0);
  EXPECT_GT(oseen_reduction(1.0), oseen_reduction(5.0));
  EXPECT_NEAR(oseen_reduction(80.0) * 80.0, oseen_reduction(40.0) * 40.0, 1e-12);
  // the disturbance's width: the lattice's own w0 for a point force, the kernel's lambda for a wide one
  EXPECT_EQ(disturbance_width(0.0), kLatticeDisturbanceWidth);
  EXPECT_NEAR(disturbance_width(30.0) / 30.0, 1.0, 1e-3);
  // a lone particle keeps the dilute fraction; neighbours screen it; never 0.9 or more
  EXPECT_NEAR(self_fraction(0.05, 10.0, 0.1, 0.0), 0.5, 1e-12);
  EXPECT_LT(self_fraction(0.05, 10.0, 0.1, 0.3), 0.25);
  EXPECT_LT(self_fraction(1.0, 10.0, 0.1, 0.0), kMaxSelfFraction + 1e-15);
  // the exclusion hole: a narrow kernel's overlap lies mostly inside |r| < d, a wide one's mostly outside
  EXPECT_GT(exclusion_weight(MappingKernel(1.0), 1.0), 0.4);
  EXPECT_LT(exclusion_weight(MappingKernel(3.0), 1.0), 0.1);
}

// The base case after 20 steps in each mode: the impulse the spread force gives the liquid (the sum
// over cells of f phi_c) is exactly the drag the particles took; the correction is logged in one mode only.
TEST(DragVelocity, UndisturbedKeepsTheImpulseEquality) {
  test::ThreadGuard one(1);
  for (bool undisturbed : {false, true}) {
    auto spec = test::spec_with({undisturbed ? "physics.drag.velocity=undisturbed" : "physics.drag.velocity=interpolated"});
    const LatticeUnits lu = derive_lattice_units(spec);
    PeriodicSettling scene(spec, lu);
    scene.initialise();
    for (int s = 0; s < 20; ++s) scene.step();
    const auto& c = scene.coupling();
    const double sum_drag = std::accumulate(c.drag_x.begin(), c.drag_x.end(), 0.0);
    double liquid = 0, mag = 0;
    const auto& phic = c.liquid_fraction();
    for (std::int64_t i = 0; i < lu.n_cells; ++i) liquid += c.force_x()[i] * phic[i], mag += std::abs(c.force_x()[i] * phic[i]);
    EXPECT_NEAR(liquid, -sum_drag, 1e-12 * mag) << (undisturbed ? "undisturbed" : "interpolated");
    if (undisturbed) EXPECT_GT(scene.coupling().mean_self_fraction(), 0.0);
    else EXPECT_EQ(scene.coupling().mean_self_fraction(), 0.0);
  }
}

// The logged correction is summed per particle in id order: 1 and 2 threads give the same bytes, as
// every other recorded quantity does (the particles' dynamics too).
TEST(DragVelocity, SelfCorrectionSameBytesForAnyThreadCount) {
  auto run = [](int threads) {
    test::ThreadGuard t(threads);
    auto spec = test::spec_with({"physics.drag.velocity=undisturbed"});
    const LatticeUnits lu = derive_lattice_units(spec);
    PeriodicSettling scene(spec, lu);
    scene.initialise();
    std::vector<double> c;
    for (int s = 0; s < 12; ++s) scene.step(), c.push_back(scene.coupling().mean_self_fraction());
    c.push_back(scene.particles().ux[0]);
    return c;
  };
  const auto one = run(1), two = run(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) EXPECT_EQ(one[i], two[i]) << "entry " << i;
  EXPECT_GT(one[0], 0.0);
}
