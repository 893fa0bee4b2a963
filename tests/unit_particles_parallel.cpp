// Parallel particle paths (issue 4): neighbour search, soft-sphere contacts, lubrication and the
// coupling's plane-owner mapping and spreading give the same bytes for 1 and 2 threads, and the same
// as the serial code.
#include <gtest/gtest.h>

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "coupling/coupling.hpp"
#include "particles/contacts.hpp"
#include "particles/neighbour_search.hpp"
#include "parallel/work_split.hpp"
#include "particles/packing.hpp"
#include "compare.hpp"

using namespace slurry;

namespace {
// A packing with overlaps (contacts active): random packing, then every position jittered.
Particles dense_particles(double Lx, double Ly, double Lz, std::size_t n, unsigned seed) {
  Particles p;
  p.diameter = 1.0, p.mass = 0.5;
  p.box[0] = Lx, p.box[1] = Ly, p.box[2] = Lz;
  build_random_packing(p, n, seed);
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  for (std::size_t k = 0; k < p.size(); ++k) {
    p.x[k] = wrap(p.x[k] + u(g), Lx), p.y[k] = wrap(p.y[k] + u(g), Ly), p.z[k] = wrap(p.z[k] + u(g), Lz);
    p.ux[k] = 1e-3 * u(g), p.uy[k] = 1e-3 * u(g), p.uz[k] = 1e-3 * u(g);
    p.fx[k] = -1e-4, p.fy[k] = 0.0, p.fz[k] = 0.0;
  }
  return p;
}

using test::same_bytes;

struct ThreadGuard {
  int saved = omp_get_max_threads();
  ~ThreadGuard() { omp_set_num_threads(saved); }
};
}  // namespace

TEST(ParallelNeighbourSearch, SamePairListForOneAndTwoThreadsAndBruteForce) {
  ThreadGuard guard;
  for (auto box : {std::vector<double>{24, 12, 12}, std::vector<double>{9, 7, 5}, std::vector<double>{2.5, 12, 12}}) {
    const std::size_t n = static_cast<std::size_t>(0.3 * box[0] * box[1] * box[2] / (M_PI / 6.0));
    Particles p = dense_particles(box[0], box[1], box[2], n, 7);
    std::vector<Pair> lists[3];
    std::vector<int> incidence[3];
    // 1 thread, 2 threads with equal shares, 2 threads with shares 0.2 / 0.8 (WorkSplit): the
    // incidence lists are built per thread's particle range
    for (int run : {0, 1, 2}) {
      omp_set_num_threads(run == 0 ? 1 : 2);
      WorkSplit::instance().set_shares(run == 2 ? std::vector<double>{0.0, 0.2, 1.0} : std::vector<double>{}, run == 2);
      NeighbourSearch ns(1.1);
      lists[run] = ns.find_pairs(p);
      incidence[run] = ns.incident();
      WorkSplit::instance().set_shares({}, false);
      // incidence: every pair listed under both particles (2 entries per pair, none twice under one
      // particle, each naming that particle), in increasing pair order
      ASSERT_EQ(ns.incident().size(), 2 * ns.pairs().size());
      ASSERT_EQ(std::size_t(ns.incident_start()[p.size()]), ns.incident().size());
      for (std::size_t i = 0; i < p.size(); ++i)
        for (int e = ns.incident_start()[i]; e < ns.incident_start()[i + 1]; ++e) {
          const Pair& c = ns.pairs()[ns.incident()[e]];
          EXPECT_TRUE(c.i == int(i) || c.j == int(i));
          if (e > ns.incident_start()[i]) EXPECT_LT(ns.incident()[e - 1], ns.incident()[e]);
        }
    }
    ASSERT_GT(lists[0].size(), 0u);
    for (int run : {1, 2}) {
      ASSERT_EQ(lists[0].size(), lists[run].size());
      EXPECT_EQ(std::memcmp(lists[0].data(), lists[run].data(), lists[0].size() * sizeof(Pair)), 0);
      EXPECT_EQ(incidence[0], incidence[run]);
    }
    std::size_t brute = 0;  // the same number of pairs as the O(N^2) search
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        const double dx = min_image(p.x[j] - p.x[i], p.box[0]), dy = min_image(p.y[j] - p.y[i], p.box[1]);
        const double dz = min_image(p.z[j] - p.z[i], p.box[2]);
        if (dx * dx + dy * dy + dz * dz < 1.21) ++brute;
      }
    EXPECT_EQ(lists[0].size(), brute);
  }
}

TEST(ParallelContacts, PerParticleSumEqualsSerialPairLoopForOneAndTwoThreads) {
  ThreadGuard guard;
  const Particles p0 = dense_particles(24, 12, 12, 2310, 3);
  const SoftSphereContact contact{0.37};
  Particles serial = p0;
  NeighbourSearch ns0(1.1);
  const double ov_serial = contact(serial, ns0.find_pairs(serial));
  ASSERT_GT(ov_serial, 0.0);
  for (int th : {1, 2}) {
    omp_set_num_threads(th);
    Particles q = p0;
    NeighbourSearch ns(1.1);
    ns.find_pairs(q);
    EXPECT_EQ(contact(q, ns), ov_serial);
    EXPECT_TRUE(same_bytes(q.fx, serial.fx)) << th << " threads";
    EXPECT_TRUE(same_bytes(q.fy, serial.fy)) << th << " threads";
    EXPECT_TRUE(same_bytes(q.fz, serial.fz)) << th << " threads";
  }
}

// Coupling (map, interpolate, drag, spread) for boxes whose z extent gives 1, 2 and 3 slabs of the
// canonical order: identical fields for 1 and 2 threads, and the volume is conserved.
TEST(ParallelCoupling, PlaneOwnerSpreadingIsThreadCountIndependent) {
  ThreadGuard guard;
  for (int nz : {6, 12, 16}) {
    const LatticeGrid g{24, 12, nz};
    const std::size_t n = static_cast<std::size_t>(0.3 * g.n() / (M_PI / 6.0));
    const Particles p0 = dense_particles(g.nx, g.ny, g.nz, n, 11);
    std::vector<double> ux(g.n()), uy(g.n()), uz(g.n());
    for (std::int64_t i = 0; i < g.n(); ++i) ux[i] = 1e-3 * std::sin(0.1 * i), uy[i] = 1e-4 * std::cos(0.3 * i), uz[i] = 0;
    const DragLaw law{0.05, 1.0, 2.65, false};
    const double accel[3] = {1e-5, 0, 0};
    std::vector<double> phi[2], fx[2], fy[2], fz[2], useen[2];
    for (int th : {1, 2}) {
      omp_set_num_threads(th);
      Particles p = p0;
      Coupling c(g, 1.5, 0.9);
      c.map_solids_fraction(p);
      c.interpolate(p, ux, uy, uz);
      c.apply_drag(p, law, 1.0, accel);
      c.spread_drag();
      phi[th - 1] = c.solids_fraction(), useen[th - 1] = c.u_seen_x;
      fx[th - 1].assign(c.force_x(), c.force_x() + g.n());
      fy[th - 1].assign(c.force_y(), c.force_y() + g.n());
      fz[th - 1].assign(c.force_z(), c.force_z() + g.n());
      double vol = 0;
      for (double v : c.solids_fraction()) vol += v;
      EXPECT_NEAR(vol, double(n) * M_PI / 6.0, 1e-9 * double(n)) << "nz " << nz;
    }
    EXPECT_TRUE(same_bytes(phi[0], phi[1])) << "nz " << nz;
    EXPECT_TRUE(same_bytes(useen[0], useen[1])) << "nz " << nz;
    EXPECT_TRUE(same_bytes(fx[0], fx[1])) << "nz " << nz;
    EXPECT_TRUE(same_bytes(fy[0].data(), fy[1].data(), g.n())) << "nz " << nz;
    EXPECT_TRUE(same_bytes(fz[0].data(), fz[1].data(), g.n())) << "nz " << nz;
  }
}

// Lubrication gives the same bytes for 1 and 2 threads, with start-of-step velocities apart from
// the current ones and aliased to them (the pair-list overload). All lubricated pairs are solved
// together (particles/lubrication.hpp), so the pair order enters only through rounding: order
// independence itself is checked in unit_lubrication.cpp, the physics in unit_contacts.cpp.
TEST(ParallelLubrication, SameBytesForOneAndTwoThreadsInPairOrder) {
  ThreadGuard guard;
  const Particles p0 = dense_particles(24, 12, 12, 2310, 5);
  NeighbourSearch ns(1.1);
  Particles q0 = p0;
  const std::vector<Pair> pairs = ns.find_pairs(q0);
  ASSERT_GT(pairs.size(), 1000u);
  std::vector<double> u0x = p0.ux, u0y = p0.uy, u0z = p0.uz;
  for (std::size_t k = 0; k < p0.size(); ++k) u0x[k] *= 0.7, u0y[k] += 1e-5, u0z[k] -= 2e-5;
  const double nu = 0.05, dt = 1.0;
  const Lubrication lub{nu};
  omp_set_num_threads(1);
  Particles ref = p0, ref_alias = p0;
  lub(ref, pairs, dt, u0x, u0y, u0z);
  lub(ref_alias, pairs, dt);
  ASSERT_FALSE(same_bytes(ref.ux, p0.ux));
  for (int th : {1, 2}) {
    omp_set_num_threads(th);
    Particles q = p0, qa = p0;
    lub(q, pairs, dt, u0x, u0y, u0z);
    lub(qa, pairs, dt);
    EXPECT_TRUE(same_bytes(q.ux, ref.ux) && same_bytes(q.uy, ref.uy) && same_bytes(q.uz, ref.uz)) << th << " threads";
    EXPECT_TRUE(same_bytes(qa.ux, ref_alias.ux) && same_bytes(qa.uy, ref_alias.uy) && same_bytes(qa.uz, ref_alias.uz))
        << th << " threads, u0 = u";
  }
}

// Mapping: phi equals, to the bit, the volume added cell by cell in the canonical order written out
// plainly (particles of the even z slabs, then the odd ones, then the last slab if the count is odd,
// each slab in index order), for 1 to 4 slabs and 1 and 2 threads. lambda = 1.5 (4 cells along x),
// 3 (7) and 6 (13: the coupling visits unwrapped rows as contiguous runs, and the stencil wraps more
// than once in y and z where the box is narrower than 13 cells) cover both row paths.
TEST(ParallelCoupling, MappedVolumeFollowsTheCanonicalOrder) {
  ThreadGuard guard;
  for (double l : {1.5, 3.0, 6.0})
  for (int nz : {4, 6, 12, 16, 20}) {
    const LatticeGrid g{24, 12, nz};
    const std::size_t n = static_cast<std::size_t>(0.3 * g.n() / (M_PI / 6.0));
    const Particles p = dense_particles(g.nx, g.ny, g.nz, n, 13);
    const MappingKernel kernel(l);
    const int W = kernel.width(), groups = std::max(1, nz / W);
    auto start = [&](double x, int n) {
      const int s = static_cast<int>(std::floor(x - l));
      return ((s % n) + n) % n;
    };
    std::vector<std::vector<int>> slab(groups);
    for (std::size_t k = 0; k < n; ++k) slab[std::min(groups - 1, start(p.z[k], nz) / W)].push_back(int(k));
    std::vector<int> order;
    auto append = [&](int s) { order.insert(order.end(), slab[s].begin(), slab[s].end()); };
    const int paired = groups >= 2 && groups % 2 == 1 ? groups - 1 : groups;
    if (groups < 2) append(0);
    else {
      for (int s = 0; s < paired; s += 2) append(s);
      for (int s = 1; s < paired; s += 2) append(s);
      if (paired < groups) append(groups - 1);
    }
    const double vp = M_PI / 6.0;
    std::vector<double> ref(g.n(), 0.0);
    for (int k : order) {
      double wx[32], wy[32], wz[32];
      int sx, sy, sz;
      kernel.weights(p.x[k], sx, wx), kernel.weights(p.y[k], sy, wy), kernel.weights(p.z[k], sz, wz);
      for (int c = 0; c < W; ++c) {
        const double wzs = wz[c] * vp;
        if (wzs == 0.0) continue;
        for (int b = 0; b < W; ++b) {
          const double wyz = wy[b] * wzs;
          if (wyz == 0.0) continue;
          for (int a = 0; a < W; ++a)
            ref[g.index((start(p.x[k], g.nx) + a) % g.nx, (start(p.y[k], g.ny) + b) % g.ny, (start(p.z[k], nz) + c) % nz)] +=
                wx[a] * wyz;
        }
      }
    }
    for (double& v : ref)
      if (v > 0.9) v = 0.9;  // the clip at max_phi
    for (int th : {1, 2}) {
      omp_set_num_threads(th);
      Coupling cp(g, l, 0.9);
      cp.map_solids_fraction(p);
      EXPECT_TRUE(same_bytes(cp.solids_fraction(), ref)) << "lambda " << l << ", nz " << nz << ", " << th << " threads";
    }
  }
}

// Interpolation (eq. 10 weights) against the triple sum over the whole W^3 stencil written out
// plainly, for a narrow stencil (lambda = 1.5: every row through the offset table) and wide ones
// (lambda = 3, 6: unwrapped rows visited by index), with the same bytes for 1 and 2 threads.
TEST(ParallelCoupling, InterpolationMatchesTheTripleSumForNarrowAndWideStencils) {
  ThreadGuard guard;
  const LatticeGrid g{24, 12, 16};
  const Particles p = dense_particles(g.nx, g.ny, g.nz, 600, 21);
  std::vector<double> ux(g.n()), uy(g.n()), uz(g.n());
  for (std::int64_t i = 0; i < g.n(); ++i)
    ux[i] = 1e-3 * std::sin(0.1 * i) + 2e-3, uy[i] = 1e-4 * std::cos(0.3 * i), uz[i] = -5e-4 * std::sin(0.7 * i);
  for (double l : {1.5, 3.0, 6.0}) {
    const MappingKernel kernel(l);
    const int W = kernel.width();
    std::vector<double> seen[2];
    for (int th : {1, 2}) {
      omp_set_num_threads(th);
      Coupling c(g, l, 0.9);
      c.map_solids_fraction(p);
      c.interpolate(p, ux, uy, uz);
      seen[th - 1] = c.u_seen_x;
      seen[th - 1].insert(seen[th - 1].end(), c.phi_seen.begin(), c.phi_seen.end());
      if (th == 2) continue;  // the reference once, at 1 thread; 2 threads must give its bytes
      const std::vector<double>& phi = c.solids_fraction();
      for (std::size_t k = 0; k < p.size(); ++k) {
        double wx[32], wy[32], wz[32];
        int sx, sy, sz;
        kernel.weights(p.x[k], sx, wx), kernel.weights(p.y[k], sy, wy), kernel.weights(p.z[k], sz, wz);
        double ref[4] = {0, 0, 0, 0}, mag = 0;
        for (int cz = 0; cz < W; ++cz)
          for (int b = 0; b < W; ++b)
            for (int a = 0; a < W; ++a) {
              const double w = wx[a] * wy[b] * wz[cz];
              const auto i = g.index(((sx + a) % g.nx + g.nx) % g.nx, ((sy + b) % g.ny + g.ny) % g.ny,
                                     ((sz + cz) % g.nz + g.nz) % g.nz);
              ref[0] += w * ux[i], ref[1] += w * uy[i], ref[2] += w * uz[i], ref[3] += w * phi[i];
              mag += w * (std::abs(ux[i]) + std::abs(uy[i]) + std::abs(uz[i]) + phi[i]);
            }
        // The same terms summed in another order (the weight is formed as wx (wy wz) there): up to
        // 13^3 terms, round-off below 1e-13 of the sum of magnitudes (~1e-16 per addition times a
        // few thousand additions).
        const double tol = 1e-13 * mag;
        ASSERT_NEAR(c.u_seen_x[k], ref[0], tol) << "lambda " << l << " particle " << k;
        ASSERT_NEAR(c.u_seen_y[k], ref[1], tol) << "lambda " << l << " particle " << k;
        ASSERT_NEAR(c.u_seen_z[k], ref[2], tol) << "lambda " << l << " particle " << k;
        ASSERT_NEAR(c.phi_seen[k], ref[3], tol) << "lambda " << l << " particle " << k;
      }
    }
    EXPECT_TRUE(same_bytes(seen[0], seen[1])) << "lambda " << l;
  }
}
