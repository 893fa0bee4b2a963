// Lubrication of all pairs together (issue 21): the three-sphere chain against the scheme's own
// exact solution and the matrix exponential, independence of the pair order, the same bytes for any
// thread count, and a loaded column of touching spheres that does not sink in.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "particles/contacts.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/packing.hpp"
#include "scene_helpers.hpp"
#include "compare.hpp"

using namespace slurry;

namespace {
// The base case's lattice units at u_inf_lattice 0.02 (d = Delta), where the saturated damping is
// g = 1.095 per step: mass, viscosity, stiffness, and the net weight (1 - phi)(rho_s - rho) g V_p.
const LatticeUnits& base_case() {
  static const LatticeUnits lu = derive_lattice_units(test::spec_with({"numerics.u_inf_lattice=0.02"}));
  return lu;
}
const double kD = base_case().d, kMass = base_case().particle_mass, kNu = base_case().nu;
const double kStiffness = base_case().contact_stiffness;
const double kNetWeight = (1.0 - base_case().solids_fraction) * (base_case().rho_s - 1.0) * base_case().g * M_PI / 6.0;

// n spheres along x, centres `dist` apart, at y = z = 5 in a 20 x 10 x 10 periodic box.
Particles line(int n, double dist) {
  Particles p;
  p.diameter = kD, p.mass = kMass;
  p.box[0] = 20, p.box[1] = p.box[2] = 10;
  p.resize(n, false);
  for (int k = 0; k < n; ++k) p.x[k] = 3.0 + k * dist, p.y[k] = p.z[k] = 5.0;
  return p;
}

double pair_damping(const Lubrication& lub, double gap) { return 2.0 * lub.coefficient(gap, kD) / kMass; }

// The base case's packing (2310 spheres in 24 x 12 x 12 d, phi 0.35; scale 2: the box x 8, 18480
// spheres) with random velocities O(1e-3).
Particles moving_packing(unsigned seed, int scale = 1) {
  Particles p;
  p.diameter = 1.0, p.mass = 0.5;
  p.box[0] = 24.0 * scale, p.box[1] = p.box[2] = 12.0 * scale;
  build_random_packing(p, std::size_t(2310) * scale * scale * scale, seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (std::size_t k = 0; k < p.size(); ++k) p.ux[k] = u(rng), p.uy[k] = u(rng), p.uz[k] = u(rng);
  return p;
}
using test::same_bytes;
}  // namespace

// Three spheres in a line at the saturated gap (g = 2 c dt / m = 1.095 per step at the base case),
// the middle one moving at v along the line, the outer two at rest, no other force. The scheme's own
// solution, by symmetry lambda = (a, -a) in (1/beta + 1 + 1/2) a = -(1 + gamma/beta) v: the outer
// spheres end at -a/2, the middle at v + a. The matrix exponential of the coupled ODE gives
// 1/3 (1,1,1) - 1/3 exp(-3 g/2) (1,-2,1) = 0.269 / 0.462 / 0.269; the sweep this replaces gave an
// asymmetric answer (the first-swept neighbour a quarter too fast).
TEST(Lubrication, ThreeSphereChainMatchesTheSchemesExactSolutionSymmetrically) {
  Particles p = line(3, 1.005);  // gap 0.005 d: saturated
  const Lubrication lub{kNu};
  const double g = pair_damping(lub, 0.005);
  ASSERT_NEAR(g, base_case().lubrication_damping, 1e-12);  // slurry info's lubrication_damping: 1.095
  const double v = 0.01;
  p.ux = {0.0, v, 0.0};
  NeighbourSearch ns(1.1);
  const auto pairs = ns.find_pairs(p);
  ASSERT_EQ(pairs.size(), 2u);
  lub(p, pairs, 1.0);
  const double phi = -std::expm1(-g) / g, inv_beta = phi / (1 - phi), gb = (phi - std::exp(-g)) / (1 - phi);
  const double a = -(1 + gb) * v / (inv_beta + 1.5);
  // Round-off: the 2 x 2 system is solved by CG in two iterations to a few ulps (CG is exact in n
  // steps), so 1e-14 v is ample and far below the 4% gap to the exponential.
  EXPECT_NEAR(p.ux[0], -0.5 * a, 1e-14 * v);
  EXPECT_NEAR(p.ux[1], v + a, 1e-14 * v);
  EXPECT_NEAR(p.ux[2], -0.5 * a, 1e-14 * v);
  EXPECT_NEAR(p.ux[0], p.ux[2], 1e-15 * v);                        // symmetric: no pair goes first
  EXPECT_NEAR(p.ux[0] + p.ux[1] + p.ux[2], v, 1e-15 * v);          // momentum
  // Against the matrix exponential: the coupled implicit step damps the (1,-2,1) mode by
  // 0.166 instead of exp(-3 g / 2) = 0.194; within 0.02 v of it (the sweep was off by ~0.07 v).
  const double em = std::exp(-1.5 * g);
  EXPECT_NEAR(p.ux[1] / v, 1.0 / 3 + 2.0 / 3 * em, 0.02);
  EXPECT_NEAR(p.ux[0] / v, 1.0 / 3 - 1.0 / 3 * em, 0.02);
  EXPECT_GT(lub.stats().iterations, 0);
  EXPECT_EQ(lub.stats().pairs, 2);
}

// A dense packing with overlaps and start-of-step velocities apart from the current ones: the pairs
// in reversed and in shuffled order give the same velocities to round-off. Velocities O(1e-3); with
// CG run to 1e-14 of |rhs| different orders change only the sums' rounding, so 1e-15 (1e-12 of the
// velocities) would flag any real order dependence (the sweep differed by ~1e-4).
TEST(Lubrication, ReversedAndShuffledPairOrdersGiveTheSameVelocities) {
  std::mt19937_64 rng(5);
  const Particles p0 = moving_packing(5);
  std::vector<double> u0x = p0.ux, u0y = p0.uy, u0z = p0.uz;
  for (std::size_t k = 0; k < p0.size(); ++k) u0x[k] *= 0.7, u0y[k] += 1e-5, u0z[k] -= 2e-5;
  NeighbourSearch ns(1.1);
  const std::vector<Pair> pairs = ns.find_pairs(p0);
  Lubrication lub{0.05};
  lub.tolerance = 1e-14;  // the order enters only through where CG stops: converge to round-off
  Particles ref = p0;
  lub(ref, pairs, 1.0, u0x, u0y, u0z);
  ASSERT_GT(lub.stats().pairs, 500);
  ASSERT_GT(lub.stats().iterations, 3);  // a coupled system, not isolated pairs
  EXPECT_LE(lub.stats().residual, 1e-14);
  double change = 0;
  for (std::size_t k = 0; k < p0.size(); ++k) change = std::max(change, std::abs(ref.ux[k] - p0.ux[k]));
  ASSERT_GT(change, 1e-5);  // it did act
  std::vector<Pair> reversed(pairs.rbegin(), pairs.rend()), shuffled = pairs;
  std::shuffle(shuffled.begin(), shuffled.end(), rng);
  for (const auto* order : {&reversed, &shuffled}) {
    Particles q = p0;
    lub(q, *order, 1.0, u0x, u0y, u0z);
    for (std::size_t k = 0; k < p0.size(); ++k) {
      EXPECT_NEAR(q.ux[k], ref.ux[k], 1e-15) << k;
      EXPECT_NEAR(q.uy[k], ref.uy[k], 1e-15) << k;
      EXPECT_NEAR(q.uz[k], ref.uz[k], 1e-15) << k;
    }
  }
}

// The scene's path (the search's active pairs): the same bytes for 1 and 2 threads, and the same
// velocities as the plain pair list to round-off. The box x 8 (~38,000 lubricated pairs), above the
// size from which the solve runs in parallel (lubrication.cpp).
TEST(Lubrication, SearchPathGivesTheSameBytesForOneAndTwoThreads) {
  const test::ThreadGuard guard;
  const Particles p0 = moving_packing(7, 2);
  const std::vector<double> u0x(p0.size(), 0.0), u0y = u0x, u0z = u0x;
  Lubrication lub{0.05};
  lub.tolerance = 1e-14;  // the plain list below drops no pair but is another list: compare at round-off
  std::vector<Particles> out;
  for (int th : {1, 2}) {
    omp_set_num_threads(th);
    NeighbourSearch ns(1.1, 0.2);
    Particles q = p0;
    ns.update(q, true);
    lub(q, ns, 1.0, u0x, u0y, u0z);
    EXPECT_GT(lub.stats().pairs, 20000) << "the parallel path";
    out.push_back(q);
  }
  EXPECT_TRUE(same_bytes(out[0].ux, out[1].ux) && same_bytes(out[0].uy, out[1].uy) && same_bytes(out[0].uz, out[1].uz));
  NeighbourSearch plain(1.1);
  Particles q = p0;
  lub(q, plain.find_pairs(q), 1.0, u0x, u0y, u0z);
  for (std::size_t k = 0; k < p0.size(); ++k) EXPECT_NEAR(q.ux[k], out[0].ux[k], 1e-15) << k;
}

// A column of 6 touching spheres along -x (gravity), the bottom one held, soft-sphere contacts and
// saturated lubrication at the base case's parameters, from touching at rest. Static solution: the
// contact below sphere k carries the net weight of the 6 - k spheres above it, so the bottom contact
// is compressed by 5 W / k = 5 x 0.0079 d. The column must settle there (no sinking: the plain
// splitting that damps the contact's push with the rest sinks further every step) and never pass
// it by more than the first compression's overshoot of an undamped spring (2x static).
TEST(Lubrication, LoadedColumnOfTouchingSpheresDoesNotSinkIn) {
  const int n = 6;
  Particles p = line(n, kD);
  const Lubrication lub{kNu};
  const SoftSphereContact contact{kStiffness};
  NeighbourSearch ns(1.1, 0.2);
  const double static_bottom = (n - 1) * kNetWeight / kStiffness / kD;
  // the net weight over the stiffness, in d, is what slurry info reports as weight_overlap_d
  ASSERT_NEAR(kNetWeight / kStiffness / kD, base_case().weight_overlap, 1e-12);
  double max_overlap = 0, late_max = 0;
  const int steps = 4000;
  for (int t = 0; t < steps; ++t) {
    const std::vector<double> u0x = p.ux, u0y = p.uy, u0z = p.uz;
    std::fill(p.fx.begin(), p.fx.end(), -kNetWeight);
    std::fill(p.fy.begin(), p.fy.end(), 0.0), std::fill(p.fz.begin(), p.fz.end(), 0.0);
    ns.update(p, false);
    const double ov = contact(p, ns);
    for (int k = 0; k < n; ++k) p.ux[k] += p.fx[k] / kMass, p.uy[k] += p.fy[k] / kMass, p.uz[k] += p.fz[k] / kMass;
    // The bottom sphere is held (a wall): at rest before the lubrication and after it. (Zeroing it
    // only after would let the lubrication see it pushed down by the contact and pull sphere 1 after it.)
    p.ux[0] = p.uy[0] = p.uz[0] = 0.0;
    lub(p, ns, 1.0, u0x, u0y, u0z);
    p.ux[0] = p.uy[0] = p.uz[0] = 0.0;
    for (int k = 0; k < n; ++k) p.x[k] = wrap(p.x[k] + p.ux[k], p.box[0]);
    max_overlap = std::max(max_overlap, ov);
    if (t >= steps - 500) late_max = std::max(late_max, ov);
  }
  std::printf("[lubrication] column of %d: bottom overlap static %.5f d, largest %.5f d, last 500 steps %.5f d\n", n,
              static_bottom, max_overlap, late_max);
  // Settled within 2% of the static compression (the contact's period is 10 steps; 4000 steps at the
  // lubrication's damping leave no oscillation), and never beyond twice it.
  EXPECT_NEAR(late_max, static_bottom, 0.02 * static_bottom);
  EXPECT_LT(max_overlap, 2.0 * static_bottom);
}

// Resolved coupling: the law acts below one grid spacing only, as the unresolved law minus its value
// there (the lattice resolves the gap's flow above it): zero at and above s_c, continuous at s_c,
// the same 1/s singularity, and the same saturation at d/100.
TEST(Lubrication, BelowTheGridScaleOnlyWithACutOffGap) {
  const double d = 12.0, nu = 0.3;
  Lubrication unresolved{nu}, resolved{nu};
  resolved.cutoff_gap = 1.0;
  EXPECT_EQ(resolved.coefficient(1.0, d), 0.0);
  EXPECT_EQ(resolved.coefficient(1.5, d), 0.0);
  EXPECT_LT(resolved.coefficient(0.999999, d), 1e-4 * resolved.coefficient(0.5, d));  // continuous at s_c
  EXPECT_GT(unresolved.coefficient(1.0, d), 0.0);  // d/10 = 1.2 Delta: the unresolved law still acts at 1 Delta
  // the difference of the two laws is the constant 3/8 pi nu d^2 (1/s_c - 10/d) wherever both act
  const double shift = 3.0 / 8.0 * M_PI * nu * d * d * (1.0 / 1.0 - 10.0 / d);
  for (double s : {0.05, 0.2, 0.5, 0.9})
    EXPECT_NEAR(unresolved.coefficient(s, d) - resolved.coefficient(s, d), shift, 1e-9 * shift) << "s " << s;
  EXPECT_EQ(resolved.coefficient(0.0, d), resolved.coefficient(0.01 * d, d));  // saturated
}
