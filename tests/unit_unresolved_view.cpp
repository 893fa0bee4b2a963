// The resolved us_seen's filter (coupling/unresolved_view.hpp): the resolved liquid coarse-grained onto
// cells of side ~d and interpolated with the mapping kernel is what the unresolved coupling itself
// interpolates from that coarse field; cells without liquid do not count; a uniform liquid is seen
// exactly, on any coarse spacing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "coupling/coupling.hpp"
#include "coupling/unresolved_view.hpp"

using namespace slurry;

namespace {

// Spheres of diameter d (fine cells) at random positions in the fine box n.
Particles random_spheres(int count, double d, const int n[3], unsigned seed) {
  Particles p;
  p.diameter = d;
  for (int a = 0; a < 3; ++a) p.box[a] = n[a];
  p.resize(count, false);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < count; ++k) p.x[k] = n[0] * u(rng), p.y[k] = n[1] * u(rng), p.z[k] = n[2] * u(rng);
  return p;
}

}  // namespace

// With d a whole number of fine cells the coarse cells tile the fine ones. A fine field constant on
// each coarse cell (random values, liquid everywhere) coarse-grains to those values, and the view
// must then give, particle by particle, Coupling::interpolate's u_seen on the coarse grid (spheres of
// diameter 1 coarse cell, lambda in coarse cells), for local and uniform mapping (with liquid in
// every cell the mean liquid velocity is the cells' mean). Tolerance 1e-13: the two sum the same
// weights in different orders.
TEST(UnresolvedView, IsTheUnresolvedInterpolationOfTheCoarseField) {
  const double d = 8;
  const int n[3] = {48, 32, 40}, nc[3] = {6, 4, 5};
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> coarse(std::size_t(nc[0]) * nc[1] * nc[2]);
  for (auto& v : coarse) v = u(rng);
  const LatticeGrid fine{n[0], n[1], n[2]}, grid{nc[0], nc[1], nc[2]};
  std::vector<double> ux(fine.n()), liquid(fine.n(), 1.0);
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) ux[fine.index(i, j, k)] = coarse[grid.index(i / 8, j / 8, k / 8)];
  const Particles p = random_spheres(40, d, n, 3);
  Particles pc = p;  // the same spheres on the coarse grid
  pc.diameter = 1;
  for (int a = 0; a < 3; ++a) pc.box[a] = nc[a];
  for (std::size_t k = 0; k < p.size(); ++k) pc.x[k] = p.x[k] / d, pc.y[k] = p.y[k] / d, pc.z[k] = p.z[k] / d;
  const std::vector<double> zero(coarse.size(), 0.0);
  for (double lambda_over_d : {1.0, 1.5, 2.0, double(INFINITY)}) {
    UnresolvedView view(fine, d, lambda_over_d);
    ASSERT_EQ(view.coarse_cells(0), nc[0]);
    std::vector<double> seen;
    view.velocity_x(p, liquid, ux.data(), seen);
    Coupling c(grid, lambda_over_d, 0.9);
    c.map_solids_fraction(pc);
    c.interpolate(pc, coarse, zero, zero);
    for (std::size_t k = 0; k < p.size(); ++k) EXPECT_NEAR(seen[k], c.u_seen_x[k], 1e-13) << "lambda/d " << lambda_over_d << ", sphere " << k;
  }
}

// Fine cells without liquid (inside the spheres) carry any velocity and must not change what is seen;
// half-liquid cells count half. A coarse cell whose fine cells are half solid (velocity 1e3) and half
// liquid (velocity 1) averages to 1 with liquid weighting; a uniform liquid is seen exactly for any
// coarse spacing, here 50 / round(50 / 8.3) = 8.33 fine cells with split cells at the faces.
TEST(UnresolvedView, WeighsByTheLiquidAndSeesAUniformLiquidExactly) {
  {
    const double d = 8;
    const int n[3] = {32, 32, 32};
    const LatticeGrid fine{n[0], n[1], n[2]};
    std::vector<double> ux(fine.n()), liquid(fine.n());
    for (std::int64_t i = 0; i < fine.n(); ++i) {
      const bool solid = (i % 2) == 0;
      liquid[i] = solid ? 0.0 : 1.0, ux[i] = solid ? 1e3 : 1.0;
    }
    const Particles p = random_spheres(10, d, n, 5);
    for (double lambda_over_d : {1.0, 3.0, double(INFINITY)}) {
      UnresolvedView view(fine, d, lambda_over_d);
      std::vector<double> seen;
      view.velocity_x(p, liquid, ux.data(), seen);
      for (double s : seen) EXPECT_NEAR(s, 1.0, 1e-12) << "lambda/d " << lambda_over_d;
    }
  }
  const double d = 8.3;
  const int n[3] = {50, 42, 34};
  const LatticeGrid fine{n[0], n[1], n[2]};
  std::vector<double> ux(fine.n(), 0.25), liquid(fine.n());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  for (auto& l : liquid) l = u(rng);
  const Particles p = random_spheres(10, d, n, 9);
  UnresolvedView view(fine, d, 1.5);
  EXPECT_EQ(view.coarse_cells(0), 6);
  EXPECT_NEAR(view.coarse_spacing(0), 50.0 / 6.0, 1e-15);
  std::vector<double> seen;
  view.velocity_x(p, liquid, ux.data(), seen);
  for (double s : seen) EXPECT_NEAR(s, 0.25, 1e-14);
}
