// Spatial storage order (particles/spatial_order.hpp): a sort only permutes the particles, in cell
// order (z slowest), stably, carrying every per-particle array and the id with it; a whole scene
// gives the same bytes for 1 and 2 threads across sorts.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <numeric>
#include <vector>

#include "io/spec.hpp"
#include "particles/packing.hpp"
#include "particles/spatial_order.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/periodic_settling.hpp"

using namespace slurry;

namespace {
std::int64_t cell_key(const Particles& p, std::size_t k) {
  const auto nx = std::int64_t(std::ceil(p.box[0])), ny = std::int64_t(std::ceil(p.box[1]));
  return (std::int64_t(p.z[k]) * ny + std::int64_t(p.y[k])) * nx + std::int64_t(p.x[k]);
}
Particles sample_particles() {
  Particles p;
  p.diameter = 1.0, p.mass = 0.5;
  p.box[0] = 17, p.box[1] = 9, p.box[2] = 11;
  build_random_packing(p, 500, 3);
  p.wx.resize(p.size()), p.wy.resize(p.size()), p.wz.resize(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) {  // every array distinct per particle
    p.ux[k] = 1e-3 * k, p.uy[k] = -2e-3 * k, p.uz[k] = 3e-3 * k, p.fx[k] = 0.1 * k, p.fy[k] = 0.2 * k;
    p.fz[k] = 0.3 * k, p.wx[k] = 4.0 * k, p.wy[k] = 5.0 * k, p.wz[k] = 6.0 * k;
  }
  return p;
}
}  // namespace

TEST(SpatialOrder, PermutesEveryArrayIntoStableCellOrder) {
  const Particles p0 = sample_particles();
  ASSERT_EQ(p0.id.size(), p0.size());
  Particles p = p0;
  SpatialOrder order;
  order.sort(p);
  ASSERT_EQ(p.size(), p0.size());
  std::vector<bool> seen(p.size(), false);
  std::size_t moved = 0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const std::int64_t o = p.id[k];  // the particle now at k was at o (ids start as 0..N-1)
    ASSERT_GE(o, 0);
    ASSERT_LT(o, std::int64_t(p.size()));
    EXPECT_FALSE(seen[o]) << "id " << o << " twice";
    seen[o] = true;
    moved += std::int64_t(k) != o;
    for (auto m : {&Particles::x, &Particles::y, &Particles::z, &Particles::ux, &Particles::uy, &Particles::uz,
                   &Particles::fx, &Particles::fy, &Particles::fz, &Particles::wx, &Particles::wy, &Particles::wz})
      EXPECT_EQ(0, std::memcmp(&(p.*m)[k], &(p0.*m)[o], sizeof(double)));
    if (k > 0) {
      EXPECT_LE(cell_key(p, k - 1), cell_key(p, k)) << "not in cell order at " << k;
      if (cell_key(p, k - 1) == cell_key(p, k)) EXPECT_LT(p.id[k - 1], p.id[k]) << "tie not stable at " << k;
    }
  }
  EXPECT_GT(moved, p.size() / 2);  // a random packing is far from cell order: the sort did something
  Particles again = p;
  order.sort(again);  // sorted input: the identity
  EXPECT_EQ(again.id, p.id);
  EXPECT_EQ(0, std::memcmp(again.x.data(), p.x.data(), p.size() * sizeof(double)));
}

TEST(SpatialOrder, ParticlesFilledByHandGetIdsAndModulesThatAreOffStayEmpty) {
  Particles p;
  p.box[0] = p.box[1] = p.box[2] = 4;
  p.x = {3.5, 0.5}, p.y = {0.5, 0.5}, p.z = {0.5, 0.5};
  p.ux = p.uy = p.uz = p.fx = p.fy = p.fz = {1.0, 2.0};
  SpatialOrder().sort(p);
  EXPECT_EQ(p.id, (std::vector<std::int64_t>{1, 0}));
  EXPECT_EQ(p.x, (std::vector<double>{0.5, 3.5}));
  EXPECT_EQ(p.ux, (std::vector<double>{2.0, 1.0}));
  EXPECT_TRUE(p.wx.empty());  // no rotation: nothing allocated
}

// The base-case box (24 x 12 x 12 cells, contacts and lubrication on, 10 layers of search cells, so
// the coloured lubrication sweep runs in parallel), 160 steps: 3 sorts after the first. 1 and 2
// threads must give the same bytes: the storage order, the state, and the liquid.
TEST(SpatialOrder, SceneGivesTheSameBytesForOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  const RunSpec spec = parse_run_spec("scene: periodic_settling\n", {"physics.rotation=true"}, "test");
  const LatticeUnits lu = derive_lattice_units(spec);
  ASSERT_EQ(lu.nz, 12);
  std::vector<double> state[2];
  std::vector<std::int64_t> ids[2];
  for (int th : {1, 2}) {
    omp_set_num_threads(th);
    PeriodicSettling scene(spec, lu);
    scene.initialise();
    for (int s = 0; s < 160; ++s) scene.step();
    ASSERT_TRUE(scene.failure().empty()) << scene.failure();
    const Particles& p = scene.particles();
    for (const auto* v : {&p.x, &p.y, &p.z, &p.ux, &p.uy, &p.uz, &p.wx, &p.wy, &p.wz, &scene.lattice().ux()})
      state[th - 1].insert(state[th - 1].end(), v->begin(), v->end());
    ids[th - 1] = p.id;
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(ids[0], ids[1]);
  std::vector<std::int64_t> iota(ids[0].size());
  std::iota(iota.begin(), iota.end(), 0);
  EXPECT_NE(ids[0], iota);  // the storage order did change
  ASSERT_EQ(state[0].size(), state[1].size());
  EXPECT_EQ(0, std::memcmp(state[0].data(), state[1].data(), state[0].size() * sizeof(double)));
}
