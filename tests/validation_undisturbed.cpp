// Issue 22: physics.drag.velocity: undisturbed. The lattice's own response alpha (the table of
// coupling/self_response.cpp, re-measured here) and a lone sphere settling at u_inf times the
// periodic box's factor, against the interpolated mode's known bias.
#include <gtest/gtest.h>

#include <cstdlib>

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
