// Spatial storage order (particles/spatial_order.hpp): a sort only permutes the particles, in cell
// order (z slowest), stably, carrying every per-particle array and the id with it; a whole scene
// gives the same bytes for 1 and 2 threads across sorts.
#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <numeric>
#include <unistd.h>
#include <vector>

#include "io/h5archive.hpp"
#include "particles/packing.hpp"
#include "particles/spatial_order.hpp"
#include "scene_helpers.hpp"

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

// The base-case box (24 x 12 x 12 cells, contacts and lubrication on), 160 steps: 3 sorts after the first. 1 and 2
// threads must give the same bytes: the storage order, the state, and the liquid.
TEST(SpatialOrder, SceneGivesTheSameBytesForOneAndTwoThreads) {
  const RunSpec spec = test::spec_with({"physics.rotation=true"});
  const LatticeUnits lu = derive_lattice_units(spec);
  ASSERT_EQ(lu.nz, 12);
  const test::SceneState one = test::run_scene(spec, 1, 160), two = test::run_scene(spec, 2, 160);
  ASSERT_TRUE(one.failure.empty()) << one.failure;
  EXPECT_EQ(one.ids, two.ids);
  std::vector<std::int64_t> iota(one.ids.size());
  std::iota(iota.begin(), iota.end(), 0);
  EXPECT_NE(one.ids, iota);  // the storage order did change
  ASSERT_EQ(one.values.size(), two.values.size());
  EXPECT_EQ(0, std::memcmp(one.values.data(), two.values.data(), one.values.size() * sizeof(double)));
}

// Restart files: `pid` round-trips; a file without it (earlier versions) loads with storage order =
// id order; a `pid` that is not a permutation of 0..N-1, or of the wrong length, is a corrupt file.
TEST(SpatialOrder, RestartPidRoundTripsAndIsChecked) {
  namespace fs = std::filesystem;
  const RunSpec spec = test::spec_with({"suspension.d_over_nx=0.083333333333333333"});
  const LatticeUnits lu = derive_lattice_units(spec);
  PeriodicSettling a(spec, lu);
  a.initialise();
  for (int s = 0; s < 60; ++s) a.step();  // sorted at steps 0 and 50
  const fs::path dir = fs::temp_directory_path() / ("slurry_pid_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const std::string f1 = (dir / "a.h5").string();
  {
    io::H5Writer w(f1, "slurry-restart", 1);
    a.save(w);
    w.commit();
  }
  const io::H5Reader r1(f1, "slurry-restart", 1);
  PeriodicSettling b(spec, lu);
  b.load(r1);
  EXPECT_EQ(b.particles().id, a.particles().id);
  EXPECT_EQ(b.particles().x, a.particles().x);
  // the same file with `pid` left out or replaced
  auto copy = [&](const std::string& name, const std::vector<std::int64_t>* pid) {
    const std::string path = (dir / name).string();
    io::H5Writer w(path, "slurry-restart", 1);
    for (const std::string& ds : r1.names()) {
      if (ds == "pid") {
        if (pid) w.put_i64("pid", *pid);
      } else if (ds == "step" || ds == "clipped_since_row") {
        w.put_i64(ds, r1.get_i64(ds));
      } else {
        w.put(ds, r1.get_f64(ds));
      }
    }
    w.commit();
    return path;
  };
  PeriodicSettling c(spec, lu);
  c.load(io::H5Reader(copy("no_pid.h5", nullptr), "slurry-restart", 1));
  std::vector<std::int64_t> iota(a.particles().size());
  std::iota(iota.begin(), iota.end(), 0);
  EXPECT_EQ(c.particles().id, iota);
  EXPECT_EQ(c.particles().x, a.particles().x);  // the stored order, taken as id order
  std::vector<std::int64_t> twice = a.particles().id;
  twice[1] = twice[0];
  std::vector<std::int64_t> out_of_range = a.particles().id;
  out_of_range[0] = std::int64_t(out_of_range.size());
  std::vector<std::int64_t> short_list(a.particles().id.begin(), a.particles().id.end() - 1);
  int k = 0;
  for (const auto* bad : {&twice, &out_of_range, &short_list}) {
    PeriodicSettling d(spec, lu);
    const io::H5Reader r(copy("bad" + std::to_string(k++) + ".h5", bad), "slurry-restart", 1);
    EXPECT_THROW(d.load(r), io::CorruptFile) << "bad pid " << k;
  }
  fs::remove_all(dir);
}
