// The liquid sums the lattice step computes (LatticeSums: mass and momentum of the post-collision
// populations, with the halves of the force and of the mass source the collision's rho, u do not
// carry; largest |u|^2) and the steps that do not write the rho, u fields: the populations and the
// sums are the same bytes with and without the fields, the sums agree with a plain sum over the
// populations they describe (and, without a mass source, over the fields), and they do not depend
// on the thread count.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "lattice/d3q19.hpp"
#include "lattice/lattice.hpp"
#include "compare.hpp"

using namespace slurry;

namespace {
constexpr double kMagic = 0.1875;

using test::same_bytes;
bool same_sums(const LatticeSums& a, const LatticeSums& b) { return std::memcmp(&a, &b, sizeof(LatticeSums)) == 0; }

// A liquid in motion with a non-uniform phi_c, a changing phi_c and a field force: every term of the
// sums and of the kernel is exercised.
struct Case {
  LatticeGrid g;
  std::vector<double> rho, ux, uy, uz, phic, prev, fx, fy, fz;
  explicit Case(LatticeGrid grid) : g(grid) {
    const auto n = g.n();
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (std::int64_t i = 0; i < n; ++i) {
      rho.push_back(1.0 + 0.01 * u(rng)), ux.push_back(0.02 * u(rng)), uy.push_back(0.02 * u(rng));
      uz.push_back(0.02 * u(rng)), phic.push_back(0.7 + 0.2 * u(rng)), prev.push_back(phic.back() + 1e-3 * u(rng));
      fx.push_back(1e-5 * u(rng)), fy.push_back(1e-5 * u(rng)), fz.push_back(1e-5 * u(rng));
    }
  }
  LatticeSources sources() const {
    LatticeSources s;
    s.body_force[0] = 2e-6, s.body_force[1] = -1e-6, s.body_force[2] = 5e-7;
    s.force_x = fx.data(), s.force_y = fy.data(), s.force_z = fz.data();
    s.liquid_fraction = phic.data(), s.liquid_fraction_prev = prev.data();
    return s;
  }
};

// The sums of LatticeSums written out plainly, in cell index order.
LatticeSums flat_sums(const Lattice& lat, const LatticeSources& s, LatticeSums& magnitude) {
  LatticeSums t;
  magnitude = LatticeSums{};
  for (std::size_t i = 0; i < lat.rho().size(); ++i) {
    const double p = s.liquid_fraction[i], r = lat.rho()[i];
    const double u[3] = {lat.ux()[i], lat.uy()[i], lat.uz()[i]};
    const double F[3] = {s.body_force[0] + s.force_x[i], s.body_force[1] + s.force_y[i], s.body_force[2] + s.force_z[i]};
    t.mass += p * r;
    magnitude.mass += std::abs(p * r);
    for (int a = 0; a < 3; ++a) {
      t.momentum[a] += p * r * u[a] + 0.5 * p * F[a];
      magnitude.momentum[a] += std::abs(p * r * u[a]) + std::abs(0.5 * p * F[a]);
    }
    t.max_speed_sq = std::fmax(t.max_speed_sq, u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  }
  return t;
}
}  // namespace

// With the mass source (and the remedy's mass correction): the sums are those of the post-collision
// populations, sum phi_c sum_q f*_q and sum phi_c sum_q c_q f*_q, written out plainly here.
TEST(LatticeSums, AgreeWithAPlainSumOverThePostCollisionPopulations) {
  using namespace d3q19;
  const Case c({10, 7, 6});
  LatticeSources s = c.sources();
  s.mass_correction = 3e-4;
  Lattice lat(c.g, 0.6, kMagic);
  lat.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  for (int t = 0; t < 5; ++t) lat.step(s);
  const std::vector<double> f = lat.populations();
  const std::size_t n = c.phic.size();
  LatticeSums ref, mag;
  for (std::size_t i = 0; i < n; ++i) {
    const double p = c.phic[i];
    for (int q = 0; q < Q; ++q) {
      const double v = p * f[q * n + i];
      ref.mass += v, mag.mass += std::abs(v);
      const int cq[3] = {cx[q], cy[q], cz[q]};
      for (int a = 0; a < 3; ++a) ref.momentum[a] += cq[a] * v, mag.momentum[a] += std::abs(cq[a] * v);
    }
  }
  // Another summation order and another (algebraically equal) grouping of the collision's terms:
  // 420 cells x 19 terms, so ~1e4 eps of the magnitudes; 1e-12 leaves a factor 4 of margin, while
  // the halves of the source the sums add (S ~ 1e-3 per cell here) are 1e-4 of the mass.
  EXPECT_NEAR(lat.sums().mass, ref.mass, 1e-12 * mag.mass);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(lat.sums().momentum[a], ref.momentum[a], 1e-12 * mag.momentum[a]) << a;
}

// Without a mass source the sums are those of the collision's fields with the other half force.
TEST(LatticeSums, AgreeWithAPlainSumOverTheFields) {
  const Case c({10, 7, 6});
  LatticeSources s = c.sources();
  s.mass_source = false;
  Lattice lat(c.g, 0.6, kMagic);
  lat.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  for (int t = 0; t < 5; ++t) lat.step(s);
  LatticeSums mag;
  const LatticeSums ref = flat_sums(lat, s, mag);
  // Only the summation order differs (per plane, then over planes): 420 terms, so the difference
  // is bounded by ~420 eps times the sum of magnitudes; 1e-13 of it is ~1000 eps with margin.
  EXPECT_NEAR(lat.sums().mass, ref.mass, 1e-13 * mag.mass);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(lat.sums().momentum[a], ref.momentum[a], 1e-13 * mag.momentum[a]) << a;
  EXPECT_EQ(lat.sums().max_speed_sq, ref.max_speed_sq);  // a max is exact
  EXPECT_GT(lat.sums().max_speed_sq, 0.0);
  // and field_sums, the same code over the fields, gives the step's sums bit for bit
  EXPECT_TRUE(same_sums(lat.field_sums(s), lat.sums()));
}

TEST(LatticeSums, StepsWithoutTheFieldsGiveTheSameBytes) {
  // nx = 13: the rows of the fields start at every offset modulo 32 B, the buffer at one
  for (const LatticeGrid g : {LatticeGrid{12, 6, 5}, LatticeGrid{13, 5, 7}, LatticeGrid{3, 4, 2}}) {
  SCOPED_TRACE(g.nx);
  const Case c(g);
  const LatticeSources s = c.sources();
  Lattice with(c.g, 0.6, kMagic), without(c.g, 0.6, kMagic);
  with.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  without.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  for (int t = 0; t < 7; ++t) {  // both AA step kinds
    with.step(s, true), without.step(s, t == 6);  // the last step writes the fields
    EXPECT_TRUE(same_sums(with.sums(), without.sums())) << "step " << t;
    EXPECT_TRUE(same_bytes(with.populations(), without.populations())) << "step " << t;
    EXPECT_EQ(without.fields_current(), t == 6);
    EXPECT_TRUE(with.fields_current());
  }
  EXPECT_TRUE(same_bytes(with.rho(), without.rho()) && same_bytes(with.ux(), without.ux()) &&
              same_bytes(with.uz(), without.uz()));
  }
}

TEST(LatticeSums, WeightsWithoutMassSource) {
  // mass_source = false: phi_c weighs the sums but the kernel runs without the source, as with no phi_c
  const Case c({8, 6, 6});
  LatticeSources weighted = c.sources(), plain = c.sources();
  weighted.mass_source = false, weighted.liquid_fraction_prev = nullptr;
  plain.liquid_fraction = plain.liquid_fraction_prev = nullptr;
  Lattice a(c.g, 0.6, kMagic), b(c.g, 0.6, kMagic);
  a.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  b.initialise_fields(c.rho, c.ux, c.uy, c.uz);
  for (int t = 0; t < 3; ++t) a.step(weighted), b.step(plain);
  EXPECT_TRUE(same_bytes(a.populations(), b.populations()));
  LatticeSums mag;
  const LatticeSums ref = flat_sums(a, weighted, mag);
  EXPECT_NEAR(a.sums().mass, ref.mass, 1e-13 * mag.mass);
  EXPECT_GT(std::abs(a.sums().mass - b.sums().mass), 0.05 * b.sums().mass);  // phi_c ~ 0.7 weighs it
}

TEST(LatticeSums, OneAndTwoThreadsGiveTheSameBytes) {
  const Case c({9, 8, 11});
  const LatticeSources s = c.sources();
  LatticeSums sums[2];
  std::vector<double> f[2];
  const int threads = omp_get_max_threads();
  for (int th : {1, 2}) {
    omp_set_num_threads(th);
    Lattice lat(c.g, 0.6, kMagic);
    lat.initialise_fields(c.rho, c.ux, c.uy, c.uz);
    for (int t = 0; t < 5; ++t) lat.step(s, t % 2 == 0);
    sums[th - 1] = lat.sums(), f[th - 1] = lat.populations();
  }
  omp_set_num_threads(threads);
  EXPECT_TRUE(same_sums(sums[0], sums[1]));
  EXPECT_TRUE(same_bytes(f[0], f[1]));
}
