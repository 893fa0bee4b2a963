// WorkSplit (solver/parallel/work_split.hpp): shares move toward the faster thread, each thread count
// keeps its own, and a whole scene gives the same bytes for any particle and lattice splits.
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
  // busy times below the 10 ms that end a window early (see SharesOfLargeWorkAdaptAtOnce)
  w.record(0, 1e-3), w.record(1, 2e-3);  // thread 1 took twice as long for the same share
  for (int c = 0; c < 9; ++c) w.adapt(2);  // the first 9 calls of a window only collect
  EXPECT_EQ(w.begin(1, 2, 1000), 500);
  w.adapt(2);
  // speeds 0.5 and 0.25 per second; half way from 1/2 toward 2/3: 0.25 + 1/3
  EXPECT_NEAR(w.share(0), 0.25 + 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(w.share(1), 1.0 - (0.25 + 1.0 / 3.0), 1e-12);
  EXPECT_EQ(w.begin(1, 2, 1200), 700);
  for (int c = 0; c < 10; ++c) w.adapt(2);  // nothing measured since: unchanged
  EXPECT_NEAR(w.share(0), 0.25 + 1.0 / 3.0, 1e-12);
  w.record(0, 1e-3), w.record(1, 1.005e-3);  // finishing times 0.5% apart: noise
  for (int c = 0; c < 10; ++c) w.adapt(2);  // less than 1% to move: left alone
  EXPECT_NEAR(w.share(0), 0.25 + 1.0 / 3.0, 1e-12);
  for (int window = 0; window < 6; ++window) {  // a stalled thread: halved each window down to the floor
    w.record(0, 1e-3), w.record(1, 1e3);
    w.adapt(2);  // over 10 ms of busy time: the window ends at this call
  }
  // floored at 1 / (4 T) = 0.125 before normalising, so between 0.125 / 1.125 and 0.125 (without
  // the floor it would be below 0.013 after 6 halvings)
  EXPECT_GE(w.share(1), 0.125 / 1.125 - 1e-12);
  EXPECT_LE(w.share(1), 0.125 + 1e-12);
  const double floored = w.share(1);
  w.adapt(3);  // another thread count, the first time: equal
  EXPECT_EQ(w.begin(1, 3, 300), 100);
  EXPECT_EQ(w.begin(3, 3, 300), 300);
  w.adapt(2);  // back to 2 threads: their shares as they were left
  EXPECT_EQ(w.share(1), floored);
  w.set_shares({}, false);  // forgotten: equal again
  w.adapt(2);
  EXPECT_EQ(w.begin(1, 2, 1000), 500);
}

// A window ends early once one thread has summed 10 ms of busy time (a large lattice step), so
// that work measured in few long calls adapts within a few calls; short calls wait for 10.
TEST(WorkSplit, SharesOfLargeWorkAdaptAtOnce) {
  WorkSplit w;
  w.adapt(2);
  w.record(0, 4e-3), w.record(1, 8e-3);
  w.adapt(2);  // 8 ms: not yet
  EXPECT_EQ(w.share(0), 0.5);
  w.record(0, 4e-3), w.record(1, 8e-3);
  w.adapt(2);  // 16 ms: moved half way toward 2/3 at the second call
  EXPECT_NEAR(w.share(0), 0.25 + 1.0 / 3.0, 1e-12);
}

// The base-case box (all particle modules, a sort every 50 steps): 2
// threads with particle shares 0.2/0.8 and 0.8/0.2, each with lattice shares 0.2/0.8 and 0.8/0.2
// (a thread's lattice planes then differ from its particles' planes), and both adapting, give the
// bytes of 1 thread after 120 steps.
TEST(WorkSplit, SceneGivesTheSameBytesForAnySplit) {
  const RunSpec spec = test::spec_with({});
  const std::vector<double> one = test::run_scene(spec, 1, 120).values;
  WorkSplit& w = WorkSplit::instance();
  WorkSplit& wl = WorkSplit::lattice();
  for (const std::vector<double>& cum : {std::vector<double>{0, 0.2, 1}, std::vector<double>{0, 0.8, 1}})
    for (const std::vector<double>& cum_l : {std::vector<double>{0, 0.2, 1}, std::vector<double>{0, 0.8, 1}}) {
      w.set_shares(cum, true), wl.set_shares(cum_l, true);
      const std::vector<double> two = test::run_scene(spec, 2, 120).values;
      ASSERT_EQ(two.size(), one.size());
      EXPECT_EQ(0, std::memcmp(two.data(), one.data(), one.size() * sizeof(double)))
          << "particle share " << cum[1] << ", lattice share " << cum_l[1];
    }
  w.set_shares({0, 0.5, 1}, false), wl.set_shares({0, 0.5, 1}, false);
  const std::vector<double> adapting = test::run_scene(spec, 2, 120).values;
  EXPECT_EQ(0, std::memcmp(adapting.data(), one.data(), one.size() * sizeof(double))) << "adapting";
  w.set_shares({}, false), wl.set_shares({}, false);
}
