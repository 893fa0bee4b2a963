// The two builds of the lattice's row kernels (baseline AVX2 and AVX-512, lattice_rows.inc) give the
// same bytes: populations, fields and sums after odd and even step counts, single phase and with every
// source, on grids whose rows fill whole vectors (nx = 8 K: AVX-512's aligned rows, one block a row
// at nx 8) and on ones that AVX-512 runs unaligned, 8 cells a vector and a remainder by the per-cell
// loop (nx 13, 21: one and two vectors a row; nx 9: parity 0's 7 inner cells all in the remainder),
// and with the kernels mixed per parity; with the Smagorinsky model; and walled, with and without
// it (the tank's). Skipped where the CPU has no AVX-512.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "lattice/lattice.hpp"
#include "lattice/walls.hpp"

using namespace slurry;
using K = Lattice::Kernels;

namespace {
struct Fields {
  std::vector<double> phic, prev, fx, fy, fz;
  explicit Fields(std::int64_t n) : phic(n), prev(n), fx(n), fy(n), fz(n) {
    for (std::int64_t i = 0; i < n; ++i) {
      const double t = double(i);
      phic[i] = 0.6 + 0.1 * std::sin(0.37 * t), prev[i] = phic[i] - 1e-4 * std::cos(0.11 * t);
      fx[i] = 1e-5 * std::sin(0.05 * t), fy[i] = 2e-6 * std::cos(0.21 * t), fz[i] = -3e-6;
    }
  }
  LatticeSources sources(bool phi) const {
    LatticeSources s;
    s.body_force[0] = 1e-6, s.body_force[2] = -2e-7;
    s.force_x = fx.data(), s.force_y = fy.data(), s.force_z = fz.data();
    if (phi) s.liquid_fraction = phic.data(), s.liquid_fraction_prev = prev.data(), s.mass_correction = 3e-9;
    return s;
  }
};

struct StepResult {
  std::vector<double> f, rho, ux;
  LatticeSums sums;
};

StepResult run(LatticeGrid g, K p0, K p1, int steps, bool sources, bool phi, double smagorinsky = 0.0, bool walls = false) {
  Lattice lat(g, 0.53, 0.1875);
  lat.select_kernels(p0, p1);
  if (walls) {  // the tank's: no-slip on x and y and the floor, free-slip lid (the mass source's mirror image at each)
    BoxWalls w;
    for (int a = 0; a < 3; ++a) w.low[a] = w.high[a] = WallKind::no_slip;
    w.high[2] = WallKind::free_slip;
    lat.set_walls(w);
  }
  lat.set_smagorinsky(smagorinsky);
  const Fields fields(g.n());
  std::vector<double> r(g.n()), a(g.n()), b(g.n(), 0.0), c(g.n());
  for (std::int64_t i = 0; i < g.n(); ++i) r[i] = 1.0 + 1e-3 * std::sin(0.3 * i), a[i] = 0.01 * std::cos(0.2 * i), c[i] = -0.004;
  lat.initialise_fields(r, a, b, c);
  const LatticeSources s = sources ? fields.sources(phi) : LatticeSources{};
  for (int t = 0; t < steps; ++t) lat.step(s, t + 1 == steps || t % 3 == 0);
  return {lat.populations(), {lat.rho().begin(), lat.rho().end()}, {lat.ux().begin(), lat.ux().end()}, lat.sums()};
}

void expect_same_bytes(const StepResult& x, const StepResult& y) {
  ASSERT_EQ(x.f.size(), y.f.size());
  EXPECT_EQ(std::memcmp(x.f.data(), y.f.data(), x.f.size() * sizeof(double)), 0) << "populations";
  EXPECT_EQ(std::memcmp(x.rho.data(), y.rho.data(), x.rho.size() * sizeof(double)), 0) << "rho";
  EXPECT_EQ(std::memcmp(x.ux.data(), y.ux.data(), x.ux.size() * sizeof(double)), 0) << "ux";
  EXPECT_EQ(std::memcmp(&x.sums, &y.sums, sizeof(LatticeSums)), 0) << "sums";
}

class LatticeIsa : public ::testing::TestWithParam<LatticeGrid> {
 protected:
  void SetUp() override {
    if (!Lattice::avx512_available()) GTEST_SKIP() << "no AVX-512 on this CPU: one build of the kernels only";
  }
};
}  // namespace

TEST_P(LatticeIsa, SinglePhaseSameBytes) {
  for (int steps : {1, 2, 7})
    expect_same_bytes(run(GetParam(), K::avx2, K::avx2, steps, false, false),
                      run(GetParam(), K::avx512, K::avx512, steps, false, false));
}

// The Smagorinsky rates (per-cell sqrt and divisions, IEEE-rounded in both builds) change nothing.
TEST_P(LatticeIsa, SmagorinskySameBytes) {
  for (int steps : {1, 2, 7})
    for (bool phi : {false, true})
      expect_same_bytes(run(GetParam(), K::avx2, K::avx2, steps, true, phi, 0.15),
                        run(GetParam(), K::avx512, K::avx512, steps, true, phi, 0.15));
}

TEST_P(LatticeIsa, EverySourceSameBytes) {
  for (int steps : {1, 2, 7}) {
    const StepResult base = run(GetParam(), K::avx2, K::avx2, steps, true, true);
    expect_same_bytes(base, run(GetParam(), K::avx512, K::avx512, steps, true, true));
    expect_same_bytes(base, run(GetParam(), K::avx2, K::avx512, steps, true, true));  // the builds mixed per parity
    expect_same_bytes(run(GetParam(), K::avx2, K::avx2, steps, true, false),
                      run(GetParam(), K::avx512, K::avx2, steps, true, false));
  }
}

// Walls on every axis (the phi_c gradient's mirror images at the rows' ends and the y, z walls),
// with the Smagorinsky model as well (the tank's step).
TEST_P(LatticeIsa, WalledSameBytes) {
  if (GetParam().nx < 3 || GetParam().ny < 3 || GetParam().nz < 3) GTEST_SKIP() << "a walled axis needs 3 planes";
  for (int steps : {1, 2, 7})
    for (double smagorinsky : {0.0, 0.15})
      expect_same_bytes(run(GetParam(), K::avx2, K::avx2, steps, true, true, smagorinsky, true),
                        run(GetParam(), K::avx512, K::avx512, steps, true, true, smagorinsky, true));
}

TEST_P(LatticeIsa, StateDiffersFromInitial) {  // the runs above compare something that moves
  const StepResult a = run(GetParam(), K::avx512, K::avx512, 0, true, true), b = run(GetParam(), K::avx512, K::avx512, 2, true, true);
  EXPECT_NE(std::memcmp(a.f.data(), b.f.data(), a.f.size() * sizeof(double)), 0);
}

INSTANTIATE_TEST_SUITE_P(Grids, LatticeIsa,
                         ::testing::Values(LatticeGrid{16, 6, 5}, LatticeGrid{13, 4, 3}, LatticeGrid{24, 3, 4}, LatticeGrid{8, 3, 2},
                                           LatticeGrid{1, 4, 4}, LatticeGrid{2, 3, 3}, LatticeGrid{21, 4, 3},
                                           LatticeGrid{9, 3, 3}));

TEST(LatticeKernels, AskingForMissingAvx512IsRefused) {
  LatticeGrid g{8, 2, 2};
  Lattice lat(g, 0.6, 0.1875);
  if (Lattice::avx512_available()) {
    lat.select_kernels(K::avx512, K::avx2);
    EXPECT_EQ(lat.kernels(0), K::avx512);
    EXPECT_EQ(lat.kernels(1), K::avx2);
  } else {
    EXPECT_THROW(lat.select_kernels(K::avx512, K::avx512), std::invalid_argument);
  }
}
