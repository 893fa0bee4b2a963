// WorkSplit (solver/parallel/work_split.hpp): shares move toward the faster thread, and a whole
// scene gives the same bytes for any split of the work between 2 threads.
#include <gtest/gtest.h>

#include <omp.h>

#include <cstring>
#include <vector>

#include "parallel/work_split.hpp"
#include "scene_helpers.hpp"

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
  for (int window = 0; window < 6; ++window) {  // a stalled thread: halved each window down to the floor
    w.record(0, 1.0), w.record(1, 1e9);
    for (int c = 0; c < 10; ++c) w.adapt(2);
  }
  // floored at 1 / (4 T) = 0.125 before normalising, so between 0.125 / 1.125 and 0.125 (without
  // the floor it would be below 0.013 after 6 halvings)
  EXPECT_GE(w.share(1), 0.125 / 1.125 - 1e-12);
  EXPECT_LE(w.share(1), 0.125 + 1e-12);
  w.adapt(3);  // another thread count: equal again
  EXPECT_EQ(w.begin(1, 3, 300), 100);
  EXPECT_EQ(w.begin(3, 3, 300), 300);
}

// The base-case box (all particle modules, the coloured lubrication, a sort every 50 steps): 2
// threads with shares 0.2/0.8, 0.8/0.2 and adapting give the bytes of 1 thread after 120 steps.
TEST(WorkSplit, SceneGivesTheSameBytesForAnySplit) {
  const RunSpec spec = test::spec_with({});
  const std::vector<double> one = test::run_scene(spec, 1, 120).values;
  WorkSplit& w = WorkSplit::instance();
  for (const std::vector<double>& cum : {std::vector<double>{0, 0.2, 1}, std::vector<double>{0, 0.8, 1}}) {
    w.set_shares(cum, true);
    const std::vector<double> two = test::run_scene(spec, 2, 120).values;
    ASSERT_EQ(two.size(), one.size());
    EXPECT_EQ(0, std::memcmp(two.data(), one.data(), one.size() * sizeof(double))) << "share " << cum[1];
  }
  w.set_shares({0, 0.5, 1}, false);
  const std::vector<double> adapting = test::run_scene(spec, 2, 120).values;
  EXPECT_EQ(0, std::memcmp(adapting.data(), one.data(), one.size() * sizeof(double))) << "adapting";
}
