// WorkSplit (solver/parallel/work_split.hpp): shares move toward the faster thread, and a whole
// scene gives the same bytes for any split of the work between 2 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <cstring>
#include <vector>

#include "io/spec.hpp"
#include "parallel/work_split.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/periodic_settling.hpp"

using namespace slurry;

TEST(WorkSplit, SharesMoveHalfWayTowardEqualFinishingTimes) {
  WorkSplit w;
  w.adapt(2);  // first call for 2 threads: equal shares
  EXPECT_EQ(w.begin(1, 2, 1000), 500);
  w.record(0, 1.0), w.record(1, 2.0);  // thread 1 took twice as long for the same share
  for (int c = 0; c < 9; ++c) w.adapt(2);  // the first 9 calls of a window only collect
  EXPECT_EQ(w.begin(1, 2, 1000), 500);
  w.adapt(2);
  // speeds 0.5 and 0.25 per second; half way from 1/2 toward 2/3: 0.25 + 1/3
  EXPECT_NEAR(w.share(0), 0.25 + 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(w.share(1), 1.0 - (0.25 + 1.0 / 3.0), 1e-12);
  EXPECT_EQ(w.begin(1, 2, 1200), 700);
  for (int c = 0; c < 10; ++c) w.adapt(2);  // nothing measured since: unchanged
  EXPECT_NEAR(w.share(0), 0.25 + 1.0 / 3.0, 1e-12);
  w.record(0, 1.0), w.record(1, 1.005);  // finishing times 0.5% apart: noise
  for (int c = 0; c < 10; ++c) w.adapt(2);  // less than 1% to move: left alone
  EXPECT_NEAR(w.share(0), 0.25 + 1.0 / 3.0, 1e-12);
  w.record(0, 1.0), w.record(1, 1e9);  // a stalled thread keeps at least 1/(4 T)
  for (int c = 0; c < 10; ++c) w.adapt(2);
  EXPECT_GE(w.share(1), 0.125 / (1.0 + 0.125) - 1e-12);
  w.adapt(3);  // another thread count: equal again
  EXPECT_EQ(w.begin(1, 3, 300), 100);
  EXPECT_EQ(w.begin(3, 3, 300), 300);
}

// The base-case box (all particle modules, the coloured lubrication, a sort every 50 steps): 2
// threads with shares 0.2/0.8, 0.8/0.2 and adapting give the bytes of 1 thread after 120 steps.
TEST(WorkSplit, SceneGivesTheSameBytesForAnySplit) {
  const int saved = omp_get_max_threads();
  const RunSpec spec = parse_run_spec("scene: periodic_settling\n", {}, "test");
  const LatticeUnits lu = derive_lattice_units(spec);
  auto run = [&](int threads) {
    omp_set_num_threads(threads);
    PeriodicSettling scene(spec, lu);
    scene.initialise();
    for (int s = 0; s < 120; ++s) scene.step();
    std::vector<double> state;
    const Particles& p = scene.particles();
    for (const auto* v : {&p.x, &p.y, &p.z, &p.ux, &p.uy, &p.uz, &scene.lattice().ux(), &scene.lattice().rho()})
      state.insert(state.end(), v->begin(), v->end());
    return state;
  };
  const std::vector<double> one = run(1);
  WorkSplit& w = WorkSplit::instance();
  for (const std::vector<double>& cum : {std::vector<double>{0, 0.2, 1}, std::vector<double>{0, 0.8, 1}}) {
    w.set_shares(cum, true);
    const std::vector<double> two = run(2);
    ASSERT_EQ(two.size(), one.size());
    EXPECT_EQ(0, std::memcmp(two.data(), one.data(), one.size() * sizeof(double))) << "share " << cum[1];
  }
  w.set_shares({0, 0.5, 1}, false);
  const std::vector<double> adapting = run(2);
  EXPECT_EQ(0, std::memcmp(adapting.data(), one.data(), one.size() * sizeof(double))) << "adapting";
  omp_set_num_threads(saved);
}
