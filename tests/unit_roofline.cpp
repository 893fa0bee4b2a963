// The bench's roofline probe and its stream19 equivalent (bench/roofline.hpp) do the same arithmetic
// on the same cells: after the same number of sweeps every value is equal, bit for bit, each cell
// was updated once per sweep, and the probe touches the 19 arrays' cells and nothing between them.
// Their speed is the bench's business.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "roofline.hpp"
#include "scene_helpers.hpp"

using slurry::bench::RooflineProbe;
using slurry::bench::StreamUpdate19;

namespace {
// n not a multiple of 8: both tails run; the shares of 2 threads start inside a cache line
void expect_same(std::int64_t n, int threads, int sweeps) {
  const slurry::test::ThreadGuard guard(threads);
  RooflineProbe probe(n);
  StreamUpdate19 reference(n);
  for (int s = 0; s < sweeps; ++s) probe.sweep(), reference.sweep();
  for (int q = 0; q < 19; ++q) {
    ASSERT_EQ(std::memcmp(probe.array(q), reference.array(q), n * sizeof(double)), 0) << "array " << q;
    double expected = 1.0 + q;  // the value both start from, times the factor per sweep
    for (int s = 0; s < sweeps; ++s) expected *= slurry::bench::kUpdateFactor;
    // every cell once per sweep (the two share their loop body: this, not the memcmp, checks it)
    for (std::int64_t i = 0; i < n; ++i) ASSERT_EQ(probe.array(q)[i], expected) << "array " << q << ", cell " << i;
    // the padding between the arrays is left alone (zero-filled huge-page buffer)
    if (q < 18)
      for (std::int64_t i = n; i < probe.stride(); ++i) ASSERT_EQ(probe.array(q)[i], 0.0) << "pad of array " << q;
  }
}
}  // namespace

TEST(Roofline, ProbeAndStream19EquivalentAgreeOneThread) { expect_same(1003, 1, 3); }
TEST(Roofline, ProbeAndStream19EquivalentAgreeTwoThreads) { expect_same(4099, 2, 5); }
TEST(Roofline, WholeCacheLines) { expect_same(4096, 2, 2); }
TEST(Roofline, ThreeThreadsSplitWithARemainder) { expect_same(8 * 1001 + 5, 3, 2); }
