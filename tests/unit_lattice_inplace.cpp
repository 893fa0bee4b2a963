// The in-place (AA pattern) lattice step against the two-array pull step it replaced, kept here as
// the reference: same populations, macroscopic fields and bare velocity after odd and even step
// counts, single phase and with every source; canonical populations() and exact restart of an
// odd-step state; 1 and 2 threads give the same bytes.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "lattice/d3q19.hpp"
#include "lattice/lattice.hpp"
#include "compare.hpp"

using namespace slurry;
using namespace slurry::d3q19;

namespace {
constexpr double kMagic = 0.1875;

// The two-array pull stream-collide step of the previous lattice.cpp, verbatim in its arithmetic.
struct Reference {
  LatticeGrid g;
  double op, om;
  std::vector<double> f, tmp, rho, ux, uy, uz;

  Reference(LatticeGrid grid, double tau, double magic) : g(grid) {
    op = 1.0 / tau;
    om = 1.0 / (0.5 + magic / (tau - 0.5));
  }
  static double equilibrium(int q, double rho, double ux, double uy, double uz, double usq) {
    const double cu = cx[q] * ux + cy[q] * uy + cz[q] * uz;
    return w[q] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
  }
  void initialise_fields(const std::vector<double>& r, const std::vector<double>& a, const std::vector<double>& b,
                         const std::vector<double>& c) {
    const auto n = g.n();
    rho = r, ux = a, uy = b, uz = c;
    f.assign(Q * n, 0.0);
    for (std::int64_t i = 0; i < n; ++i) {
      const double usq = a[i] * a[i] + b[i] * b[i] + c[i] * c[i];
      for (int q = 0; q < Q; ++q) f[q * n + i] = equilibrium(q, r[i], a[i], b[i], c[i], usq);
    }
  }
  void pull(int x, int y, int z, double fl[Q], double& r0, double& jx, double& jy, double& jz) const {
    const auto n = g.n();
    r0 = jx = jy = jz = 0;
    for (int q = 0; q < Q; ++q) {
      const int xs = (x - cx[q] + g.nx) % g.nx, ys = (y - cy[q] + g.ny) % g.ny, zs = (z - cz[q] + g.nz) % g.nz;
      fl[q] = f[q * n + g.index(xs, ys, zs)];
      r0 += fl[q], jx += cx[q] * fl[q], jy += cy[q] * fl[q], jz += cz[q] * fl[q];
    }
  }
  void bare_velocity(std::vector<double>& vx, std::vector<double>& vy, std::vector<double>& vz) const {
    vx.resize(g.n()), vy.resize(g.n()), vz.resize(g.n());
    for (int z = 0; z < g.nz; ++z)
      for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x) {
          double fl[Q], r0, jx, jy, jz;
          pull(x, y, z, fl, r0, jx, jy, jz);
          const auto i = g.index(x, y, z);
          vx[i] = jx / r0, vy[i] = jy / r0, vz[i] = jz / r0;
        }
  }
  void step(const LatticeSources& s) {
    const auto n = g.n();
    const double kp = 1.0 - 0.5 * op, km = 1.0 - 0.5 * om;
    tmp.assign(Q * n, 0.0);
    for (int z = 0; z < g.nz; ++z)
      for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x) {
          const auto i = g.index(x, y, z);
          double fl[Q], feq[Q], r0, jx, jy, jz;
          pull(x, y, z, fl, r0, jx, jy, jz);
          if (s.liquid_fraction && s.mass_source) {  // the remedy, as the lattice applies it: f_q += c w_q rho
            const double dm = s.mass_correction * r0;
            for (int q = 0; q < Q; ++q) fl[q] += w[q] * dm;
            r0 += dm;
          }
          double Fx = s.body_force[0], Fy = s.body_force[1], Fz = s.body_force[2];
          if (s.force_x) Fx += s.force_x[i], Fy += s.force_y[i], Fz += s.force_z[i];
          const double inv = 1.0 / r0;
          const double u = (jx + 0.5 * Fx) * inv, v = (jy + 0.5 * Fy) * inv, ww = (jz + 0.5 * Fz) * inv;
          double S = 0.0;
          if (const double* p = s.liquid_fraction) {
            const int xm = (x + g.nx - 1) % g.nx, xp = (x + 1) % g.nx, ym = (y + g.ny - 1) % g.ny, yp = (y + 1) % g.ny;
            const int zm = (z + g.nz - 1) % g.nz, zp = (z + 1) % g.nz;
            const double gx = 0.5 * (p[g.index(xp, y, z)] - p[g.index(xm, y, z)]);
            const double gy = 0.5 * (p[g.index(x, yp, z)] - p[g.index(x, ym, z)]);
            const double gz = 0.5 * (p[g.index(x, y, zp)] - p[g.index(x, y, zm)]);
            S = -(r0 / p[i]) * (p[i] - s.liquid_fraction_prev[i] + u * gx + v * gy + ww * gz);
          }
          const double r = r0 + 0.5 * S, usq = u * u + v * v + ww * ww, uF = u * Fx + v * Fy + ww * Fz;
          for (int q = 0; q < Q; ++q) feq[q] = equilibrium(q, r, u, v, ww, usq);
          for (int q = 0; q < Q; ++q) {
            const int qb = opposite[q];
            const double fp = 0.5 * (fl[q] + fl[qb]), fm = 0.5 * (fl[q] - fl[qb]);
            const double ep = 0.5 * (feq[q] + feq[qb]), em = 0.5 * (feq[q] - feq[qb]);
            const double cu = cx[q] * u + cy[q] * v + cz[q] * ww, cF = cx[q] * Fx + cy[q] * Fy + cz[q] * Fz;
            const double se = w[q] * (9.0 * cu * cF - 3.0 * uF + S), so = w[q] * (3.0 * cF + 3.0 * S * cu);
            tmp[q * n + i] = fl[q] - op * (fp - ep) - om * (fm - em) + kp * se + km * so;
          }
          rho[i] = r, ux[i] = u, uy[i] = v, uz[i] = ww;
        }
    f.swap(tmp);
  }
};

using test::max_abs_diff;
using test::same_bytes;

// Random but smooth enough initial fields and sources (O(1e-2) velocities, phi_c in [0.5, 0.9]).
struct Case {
  LatticeGrid g;
  std::vector<double> rho, ux, uy, uz, fx, fy, fz, phic, prev;
  explicit Case(LatticeGrid grid, unsigned seed = 7) : g(grid) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> U(-1.0, 1.0);
    const auto n = g.n();
    for (auto* v : {&rho, &ux, &uy, &uz, &fx, &fy, &fz, &phic, &prev}) v->resize(n);
    for (std::int64_t i = 0; i < n; ++i) {
      rho[i] = 1.0 + 0.02 * U(rng), ux[i] = 0.02 * U(rng), uy[i] = 0.02 * U(rng), uz[i] = 0.02 * U(rng);
      fx[i] = 1e-4 * U(rng), fy[i] = 1e-4 * U(rng), fz[i] = 1e-4 * U(rng);
      phic[i] = 0.7 + 0.2 * U(rng), prev[i] = phic[i] + 0.01 * U(rng);
    }
  }
  LatticeSources sources(bool force, bool phi) const {
    LatticeSources s;
    s.body_force[0] = 2e-5, s.body_force[1] = -1e-5, s.body_force[2] = 3e-6;
    if (force) s.force_x = fx.data(), s.force_y = fy.data(), s.force_z = fz.data();
    if (phi) s.liquid_fraction = phic.data(), s.liquid_fraction_prev = prev.data();
    return s;
  }
};

// Populations are O(0.05 .. 0.35): 1e-14 is a few tens of ulps, what a reordered sum and FMA
// contraction can leave after a few steps. A wrong slot or a wrong neighbour shows at O(1e-3).
constexpr double kRoundOff = 1e-14;

void compare_with_reference(LatticeGrid g, bool force, bool phi, double tau, double mass_correction = 0.0) {
  const Case c(g);
  LatticeSources s = c.sources(force, phi);
  s.mass_correction = mass_correction;
  Lattice lat(g, tau, kMagic);
  Reference ref(g, tau, kMagic);
  lat.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  ref.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  const std::vector<double> f0 = ref.f;
  for (int t = 1; t <= 8; ++t) {
    lat.step(s);
    ref.step(s);
    EXPECT_EQ(lat.parity(), t % 2);
    const auto f = lat.populations();
    SCOPED_TRACE(::testing::Message() << g.nx << "x" << g.ny << "x" << g.nz << " force " << force << " phi " << phi
                                      << " tau " << tau << " after " << t << " steps");
    EXPECT_LT(max_abs_diff(f, ref.f), kRoundOff);
    EXPECT_LT(max_abs_diff(lat.rho(), ref.rho), kRoundOff);
    EXPECT_LT(max_abs_diff(lat.ux(), ref.ux), kRoundOff);
    EXPECT_LT(max_abs_diff(lat.uy(), ref.uy), kRoundOff);
    EXPECT_LT(max_abs_diff(lat.uz(), ref.uz), kRoundOff);
    std::vector<double> ax, ay, az, bx, by, bz;
    lat.bare_velocity(ax, ay, az);
    ref.bare_velocity(bx, by, bz);
    EXPECT_LT(max_abs_diff(ax, bx), kRoundOff);
    EXPECT_LT(max_abs_diff(ay, by), kRoundOff);
    EXPECT_LT(max_abs_diff(az, bz), kRoundOff);
    // and the state moved: the comparison is not between two untouched states
    EXPECT_GT(max_abs_diff(f, f0), 1e-4);
  }
}
}  // namespace

TEST(LatticeInPlace, MatchesTwoArrayPullSinglePhase) {
  for (double tau : {0.55, 1.2}) compare_with_reference({13, 6, 5}, false, false, tau);
}

TEST(LatticeInPlace, MatchesTwoArrayPullWithForceField) { compare_with_reference({13, 6, 5}, true, false, 0.7); }

TEST(LatticeInPlace, MatchesTwoArrayPullWithAllSources) {
  for (double tau : {0.55, 1.2}) compare_with_reference({13, 6, 5}, true, true, tau);
}

// The mass remedy (f_q += c w_q rho before the collision, with the mass source): 1e-4 a step moves the
// populations by ~5e-6, far above the round-off bound, so a remedy dropped or misplaced shows.
TEST(LatticeInPlace, MatchesTwoArrayPullWithTheMassRemedy) {
  for (double tau : {0.55, 1.2}) compare_with_reference({13, 6, 5}, true, true, tau, 1e-4);
  compare_with_reference({16, 6, 5}, true, true, 0.8, -1e-4);  // nx = 8 K: the AVX-512 rows where the CPU has them
}

TEST(LatticeInPlace, MatchesTwoArrayPullOnDegenerateBoxes) {
  // rows of 1, 2 and 3 cells (no interior / only interior), one-cell y and z extents
  for (LatticeGrid g : {LatticeGrid{1, 3, 4}, LatticeGrid{2, 3, 2}, LatticeGrid{3, 1, 2}, LatticeGrid{8, 2, 1}})
    compare_with_reference(g, true, true, 0.8);
}

TEST(LatticeInPlace, PopulationsAreCanonicalAndRestartOfOddStepIsExact) {
  const LatticeGrid g{12, 6, 6};
  const Case c(g, 11);
  const LatticeSources s = c.sources(true, true);
  for (int before : {3, 4}) {
    Lattice straight(g, 0.6, kMagic);
    straight.initialise_fields(c.rho, c.ux, c.uy, c.uz);
    for (int t = 0; t < before; ++t) straight.step(s);
    ASSERT_EQ(straight.parity(), before % 2);
    // what a restart file holds, read into a fresh lattice (which starts at parity 0)
    Lattice resumed(g, 0.6, kMagic);
    resumed.set_populations(straight.populations());
    EXPECT_FALSE(resumed.fields_current());  // restart files hold no rho, u: the next step writes them
    EXPECT_EQ(resumed.parity(), 0);
    EXPECT_TRUE(same_bytes(resumed.populations(), straight.populations()));
    std::vector<double> ax, ay, az, bx, by, bz;
    straight.bare_velocity(ax, ay, az);
    resumed.bare_velocity(bx, by, bz);
    EXPECT_TRUE(same_bytes(ax, bx) && same_bytes(ay, by) && same_bytes(az, bz)) << "bare velocity, " << before;
    for (int t = 0; t < 5; ++t) {
      straight.step(s), resumed.step(s);
      EXPECT_EQ(straight.parity() != resumed.parity(), before % 2 == 1);
      EXPECT_TRUE(same_bytes(straight.populations(), resumed.populations())) << before << " + " << t + 1 << " steps";
      EXPECT_TRUE(same_bytes(straight.ux(), resumed.ux()) && same_bytes(straight.rho(), resumed.rho()));
    }
  }
}

// bare_velocity_at, cell by cell in reverse order, gives bare_velocity's bytes at every cell after odd
// and even step counts (the row ends' wrap in x, y and z included), and leaves unlisted cells alone.
TEST(LatticeInPlace, BareVelocityAtListedCellsIsBareVelocity) {
  const LatticeGrid g{13, 5, 4};
  const Case c(g, 3);
  const LatticeSources s = c.sources(true, true);
  Lattice lat(g, 0.6, kMagic);
  lat.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  std::vector<std::int64_t> all;
  for (std::int64_t i = g.n() - 1; i >= 0; --i) all.push_back(i);
  for (int t = 0; t < 4; ++t) {
    lat.step(s);
    std::vector<double> ax, ay, az, bx, by, bz;
    lat.bare_velocity(ax, ay, az);
    lat.bare_velocity_at(all, bx, by, bz);
    EXPECT_TRUE(same_bytes(ax, bx) && same_bytes(ay, by) && same_bytes(az, bz)) << "parity " << lat.parity();
    std::vector<double> cx(g.n(), 7.0), cy(g.n(), 7.0), cz(g.n(), 7.0);
    lat.bare_velocity_at({5}, cx, cy, cz);
    EXPECT_EQ(cx[5], ax[5]);
    EXPECT_EQ(cx[4], 7.0);  // not listed: untouched
  }
}

TEST(LatticeInPlace, SetPopulationsRefusesWrongSize) {
  Lattice lat({4, 4, 4}, 0.6, kMagic);
  EXPECT_THROW(lat.set_populations(std::vector<double>(19 * 64 - 1)), std::invalid_argument);
}

TEST(LatticeInPlace, OneAndTwoThreadsGiveTheSameBytes) {
  const LatticeGrid g{16, 8, 9};
  const Case c(g, 5);
  const LatticeSources s = c.sources(true, true);
  std::vector<double> f[2], u[2], v[2];
  const int threads = omp_get_max_threads();
  for (int th : {1, 2}) {
    omp_set_num_threads(th);
    Lattice lat(g, 0.6, kMagic);
    lat.initialise_fields(c.rho, c.ux, c.uy, c.uz);
    for (int t = 0; t < 7; ++t) lat.step(s);
    std::vector<double> by, bz;
    f[th - 1] = lat.populations(), u[th - 1].assign(lat.ux().begin(), lat.ux().end());
    lat.bare_velocity(v[th - 1], by, bz);
  }
  omp_set_num_threads(threads);
  EXPECT_TRUE(same_bytes(f[0], f[1]));
  EXPECT_TRUE(same_bytes(u[0], u[1]));
  EXPECT_TRUE(same_bytes(v[0], v[1]));
}

// Fields of another grid's size are refused with the sizes named, before anything is read or set.
TEST(LatticeInPlace, InitialiseFieldsRefusesAnotherGridsSize) {
  const LatticeGrid g{8, 4, 4};
  Lattice lat(g, 0.6, kMagic);
  const std::vector<double> ones(g.n(), 1.0), zeros(g.n(), 0.0), short_field(g.n() - 1, 0.0);
  try {
    lat.initialise_fields(ones, zeros, short_field, zeros);
    FAIL() << "a field of n - 1 values was taken";
  } catch (const std::invalid_argument& e) {
    const std::string sizes = std::to_string(g.n() - 1) + " values for a grid of " + std::to_string(g.n()) + " cells";
    EXPECT_NE(std::string(e.what()).find(sizes), std::string::npos) << e.what();
  }
  EXPECT_EQ(lat.rho()[0], 1.0);  // the lattice's own fields untouched (constructed at rest, rho 1)
  EXPECT_NO_THROW(lat.initialise_fields(ones, zeros, zeros, zeros));
}
