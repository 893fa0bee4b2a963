// Dense random packing (PHYSICS.md Sec. 7): phi = 0.5 in the base-case box, overlaps, bounds, seeding.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "particles/packing.hpp"
#include "particles/particles.hpp"

using namespace slurry;

namespace {
Particles base_box() {
  Particles p;
  p.diameter = 1.0;
  p.box[0] = 24, p.box[1] = 12, p.box[2] = 12;
  return p;
}
std::size_t n_for_phi(double phi, const Particles& p) {
  const double V = p.box[0] * p.box[1] * p.box[2];
  return static_cast<std::size_t>(std::lround(phi * V * 6.0 / (M_PI * std::pow(p.diameter, 3))));
}
// Largest overlap / d over all pairs, brute force with minimum image (independent of the cell list).
double brute_force_max_overlap(const Particles& p) {
  double worst = 0;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const double dx = min_image(p.x[j] - p.x[i], p.box[0]);
      const double dy = min_image(p.y[j] - p.y[i], p.box[1]);
      const double dz = min_image(p.z[j] - p.z[i], p.box[2]);
      worst = std::fmax(worst, p.diameter - std::sqrt(dx * dx + dy * dy + dz * dz));
    }
  return worst / p.diameter;
}
bool bitwise_equal(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
}  // namespace

TEST(Packing, HalfSolidsFractionInBaseBox) {
  Particles p = base_box();
  const std::size_t N = n_for_phi(0.5, p);
  ASSERT_EQ(N, static_cast<std::size_t>(std::lround(0.5 * 3456 * 6 / M_PI)));
  const PackingResult r = build_random_packing(p, N, 42);
  ASSERT_EQ(p.size(), N);
  const double ov = brute_force_max_overlap(p);
  std::printf("[packing] N = %zu (phi = %.4f): max overlap %.3e d (reported %.3e d), %d passes\n", N,
              N * M_PI / 6.0 / 3456.0, ov, r.max_overlap_over_d, r.iterations);
  EXPECT_LT(ov, 1e-3);  // brief's acceptance; the default tolerance asks for 1e-4
  // The reported overlap must be the real one (the cell-list measurement sees every contact pair).
  EXPECT_NEAR(r.max_overlap_over_d, std::fmax(ov, 0.0), 1e-12);
  for (std::size_t i = 0; i < N; ++i) {
    ASSERT_GE(p.x[i], 0.0);
    ASSERT_LT(p.x[i], p.box[0]);
    ASSERT_GE(p.y[i], 0.0);
    ASSERT_LT(p.y[i], p.box[1]);
    ASSERT_GE(p.z[i], 0.0);
    ASSERT_LT(p.z[i], p.box[2]);
    ASSERT_TRUE(std::isfinite(p.x[i] + p.y[i] + p.z[i]));
  }
}

TEST(Packing, ReproducibleForSeedDifferentOtherwise) {
  Particles a = base_box(), b = base_box(), c = base_box();
  const std::size_t N = n_for_phi(0.4, a);  // lighter packing keeps this test fast
  build_random_packing(a, N, 7);
  build_random_packing(b, N, 7);
  build_random_packing(c, N, 8);
  EXPECT_TRUE(bitwise_equal(a.x, b.x) && bitwise_equal(a.y, b.y) && bitwise_equal(a.z, b.z));
  // A different seed: positions differ (two independent random packings coincide with probability 0).
  std::size_t same = 0;
  for (std::size_t i = 0; i < N; ++i) same += (a.x[i] == c.x[i] && a.y[i] == c.y[i] && a.z[i] == c.z[i]);
  EXPECT_EQ(same, 0u);
  EXPECT_LT(brute_force_max_overlap(c), 1e-3);
}
