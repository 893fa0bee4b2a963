// The neighbour search kept as a Verlet list (cut-off 1.1 d plus a skin of 0.2 d, as the scene
// uses it): between searches it must hold every pair a fresh search at the cut-off finds, with the
// same bits, and nothing else that a pair force would act on; it must search again once a particle
// has moved past half the skin; a restart must rebuild the same list.
#include <gtest/gtest.h>

#include <omp.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <algorithm>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "particles/contacts.hpp"
#include "particles/neighbour_search.hpp"
#include "io/h5archive.hpp"
#include "particles/packing.hpp"
#include "particles/spatial_order.hpp"
#include "scene_helpers.hpp"
#include "parallel/work_split.hpp"
#include "compare.hpp"

using namespace slurry;
using test::same_bytes;

namespace {
// The scene's list for the base case (d = Delta = 1, as the packings below), from LatticeUnits,
// the one place that sets it: 1.1 d and a skin of 0.2 d.
const LatticeUnits kBase = derive_lattice_units(test::spec_with({}));
const double kCutoff = kBase.neighbour_cutoff, kSkin = kBase.neighbour_skin;

Particles dense_particles(unsigned seed) {
  Particles p;
  p.diameter = 1.0, p.mass = 0.5;
  p.box[0] = 24, p.box[1] = 12, p.box[2] = 12;
  build_random_packing(p, static_cast<std::size_t>(0.35 * 24 * 12 * 12 / (M_PI / 6.0)), seed);
  return p;
}

// Every particle moves by up to `step` in a random direction.
void jitter(Particles& p, std::mt19937_64& g, double step) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t k = 0; k < p.size(); ++k) {
    double dx = u(g), dy = u(g), dz = u(g);
    const double s = step * u(g) / std::sqrt(dx * dx + dy * dy + dz * dz);
    p.x[k] = wrap(p.x[k] + s * dx, p.box[0]), p.y[k] = wrap(p.y[k] + s * dy, p.box[1]);
    p.z[k] = wrap(p.z[k] + s * dz, p.box[2]);
  }
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The listed pairs a pair force acts on (finite dist) must be exactly the fresh search's, bit for bit.
void expect_same_active_pairs(const std::vector<Pair>& list, const std::vector<Pair>& fresh) {
  std::map<std::pair<int, int>, Pair> active;
  for (const Pair& c : list)
    if (std::isfinite(c.dist)) active.emplace(std::make_pair(c.i, c.j), c);
  ASSERT_EQ(active.size(), fresh.size());
  for (const Pair& c : fresh) {
    const auto it = active.find({c.i, c.j});
    ASSERT_NE(it, active.end()) << "pair " << c.i << " " << c.j << " at " << c.dist << " is not in the list";
    const Pair& l = it->second;
    EXPECT_TRUE(same_bits(l.dist, c.dist) && same_bits(l.nx, c.nx) && same_bits(l.ny, c.ny) && same_bits(l.nz, c.nz))
        << "pair " << c.i << " " << c.j;
  }
}
}  // namespace

TEST(VerletList, HoldsEveryPairOfAFreshSearchWithItsBitsBetweenSearches) {
  Particles p = dense_particles(3);
  NeighbourSearch list(kCutoff, kSkin), fresh(kCutoff);
  list.update(p, true);
  std::mt19937_64 g(11);
  for (int s = 0; s < 40; ++s) {
    jitter(p, g, 0.02);  // about u_inf per step at d = Delta: the fastest particles reach skin / 2 in 5
    list.update(p, false);
    expect_same_active_pairs(list.pairs(), fresh.find_pairs(p));
  }
  // the test means something only if the list was both kept and renewed
  EXPECT_GE(list.searches(), 3);
  EXPECT_LE(list.searches(), 20);
}

TEST(VerletList, SearchesOncePastHalfTheSkinAndNotBefore) {
  Particles p = dense_particles(4);
  NeighbourSearch list(kCutoff, kSkin);
  list.update(p, true);
  ASSERT_EQ(list.searches(), 1);
  const double x0 = p.x[17];
  p.x[17] = wrap(x0 + 0.48 * kSkin, p.box[0]);  // under the 0.49 skin threshold
  list.update(p, false);
  EXPECT_EQ(list.searches(), 1);
  p.x[17] = wrap(x0 + 0.50 * kSkin, p.box[0]);
  list.update(p, false);
  EXPECT_EQ(list.searches(), 2);
  list.update(p, true);  // a re-sort forces one
  EXPECT_EQ(list.searches(), 3);
  // across the periodic boundary the displacement is the minimum image, not the box length
  p.x[17] = p.box[0] - 1e-3, list.update(p, true);
  p.x[17] = 0.01, list.update(p, false);
  EXPECT_EQ(list.searches(), 4);
}

// Soft-sphere forces from the list equal those of a fresh search up to the order of each particle's
// sum: the same terms reordered differ by at most n eps sum|terms| (n <= 20 contacts, eps 2.2e-16,
// so under 5e-15 sum|terms|); 1e-13 sum|terms| leaves margin and still fails a missing contact.
// Lubrication skips the pairs of dist = inf exactly: the list gives the bits of the list without them.
TEST(VerletList, PairForcesAreThoseOfAFreshSearch) {
  Particles p = dense_particles(5);
  std::mt19937_64 g(12);
  std::uniform_real_distribution<double> u(-1e-3, 1e-3);
  for (std::size_t k = 0; k < p.size(); ++k) p.ux[k] = u(g), p.uy[k] = u(g), p.uz[k] = u(g);
  NeighbourSearch list(kCutoff, kSkin), fresh(kCutoff);
  list.update(p, true);
  for (int s = 0; s < 3; ++s) jitter(p, g, 0.02), list.update(p, false);
  ASSERT_EQ(list.searches(), 1);  // the list is three steps old
  fresh.find_pairs(p);
  const SoftSphereContact contact{200.0};
  Particles a = p, b = p;
  for (Particles* q : {&a, &b}) std::fill(q->fx.begin(), q->fx.end(), -0.01);
  contact(a, list);
  contact(b, fresh);
  std::vector<double> scale(p.size(), 0.01);
  int in_contact = 0;
  for (const Pair& c : fresh.pairs())
    if (c.dist < p.diameter) scale[c.i] += 200.0 * (p.diameter - c.dist), scale[c.j] += 200.0 * (p.diameter - c.dist), ++in_contact;
  ASSERT_GT(in_contact, 50);
  for (std::size_t k = 0; k < p.size(); ++k) {
    EXPECT_NEAR(a.fx[k], b.fx[k], 1e-13 * scale[k]) << k;
    EXPECT_NEAR(a.fy[k], b.fy[k], 1e-13 * scale[k]) << k;
    EXPECT_NEAR(a.fz[k], b.fz[k], 1e-13 * scale[k]) << k;
  }
  std::vector<Pair> finite;
  for (const Pair& c : list.pairs())
    if (std::isfinite(c.dist)) finite.push_back(c);
  ASSERT_LT(finite.size(), list.pairs().size());  // the skin listed pairs beyond the cut-off
  const Lubrication lub{0.05};
  Particles la = p, lb = p;
  lub(la, list.pairs(), 1.0);
  lub(lb, finite, 1.0);
  EXPECT_TRUE(same_bytes(la.ux, lb.ux));
  EXPECT_TRUE(same_bytes(la.uz, lb.uz));
  EXPECT_NE(la.ux, p.ux);  // lubrication acted
}

// A restart keeps the positions of the last search; restore() must give the same list, and the next
// update() the same decision, as the list the run kept.
TEST(VerletList, RestoreFromTheSearchPositionsGivesTheSameList) {
  Particles p = dense_particles(6);
  NeighbourSearch run(kCutoff, kSkin);
  run.update(p, true);
  std::mt19937_64 g(13);
  for (int s = 0; s < 3; ++s) jitter(p, g, 0.02), run.update(p, false);
  NeighbourSearch resumed(kCutoff, kSkin);
  resumed.restore(p, run.searched_x(), run.searched_y(), run.searched_z());
  auto same_list = [](const std::vector<Pair>& x, const std::vector<Pair>& y) {
    return x.size() == y.size() && std::memcmp(x.data(), y.data(), x.size() * sizeof(Pair)) == 0;
  };
  EXPECT_TRUE(same_list(run.pairs(), resumed.pairs()));
  EXPECT_EQ(run.incident(), resumed.incident());
  const std::int64_t before = run.searches();
  for (int s = 0; s < 6; ++s) {
    jitter(p, g, 0.05);
    run.update(p, false), resumed.update(p, false);
    EXPECT_TRUE(same_list(run.pairs(), resumed.pairs())) << "step " << s;
  }
  EXPECT_GT(run.searches(), before);  // a search came in those steps too
}

// Lubrication of the listed pairs as a plain pair list (the pairs of dist = inf add nothing).
void reference_lubrication(const Lubrication& lub, Particles& p, const NeighbourSearch& ns) {
  lub(p, ns.pairs(), 1.0, p.ux, p.uy, p.uz);
}

// The list and its active pairs (exactly the finite ones, in pair order) are the same for 1 thread
// and for 2 threads at shares 1/2, 0.2/0.8, 0/1 and 1/0 (one thread's share empty) and with the
// share boundary on a pair in the skin (WorkSplit, as a slow core gets: the first share then ends
// on an inactive pair); and lubrication through the index gives the velocities of the plain list.
TEST(VerletList, SameListActivePairsAndLubricationForAnyThreadSplit) {
  const int saved = omp_get_max_threads();
  std::vector<std::vector<double>> splits = {{}, {}, {0.0, 0.2, 1.0}, {0.0, 0.0, 1.0}, {0.0, 1.0, 1.0}, {}};
  const int runs = static_cast<int>(splits.size());
  std::vector<std::vector<Pair>> lists(runs);
  std::vector<std::vector<int>> active(runs);
  std::vector<std::vector<double>> ux(runs);
  for (int run = 0; run < runs; ++run) {
    omp_set_num_threads(run == 0 ? 1 : 2);
    WorkSplit::instance().set_shares(splits[run], !splits[run].empty());
    Particles p = dense_particles(7);
    std::mt19937_64 g(14);
    std::uniform_real_distribution<double> u(-1e-3, 1e-3);
    for (std::size_t k = 0; k < p.size(); ++k) p.ux[k] = u(g), p.uy[k] = u(g), p.uz[k] = u(g);
    NeighbourSearch list(kCutoff, kSkin);
    list.update(p, true);
    if (run == runs - 1) {  // the share boundary just after a pair in the skin, a third of the way in
      std::size_t e = list.pairs().size() / 3;
      while (std::isfinite(list.pairs()[e].dist)) ++e;
      const double c = (double(e) + 1.5) / double(list.pairs().size());
      splits[run] = {0.0, c, 1.0};
      WorkSplit::instance().set_shares(splits[run], true);
      ASSERT_EQ(std::size_t(WorkSplit::instance().begin(1, 2, std::int64_t(list.pairs().size()))), e + 1);
    }
    for (int s = 0; s < 7; ++s) jitter(p, g, 0.02), list.update(p, false);
    ASSERT_EQ(list.searches(), 1);  // the last update was a refresh
    lists[run] = list.pairs();
    active[run].assign(list.active_pairs(), list.active_pairs() + list.active_pair_count());
    std::vector<int> finite;
    for (std::size_t e = 0; e < list.pairs().size(); ++e)
      if (std::isfinite(list.pairs()[e].dist)) finite.push_back(int(e));
    EXPECT_EQ(active[run], finite) << run;
    Particles q = p;
    Lubrication lub{0.05};
    lub.tolerance = 1e-14;  // the two paths order the pairs alike but group the sums apart: converge to round-off
    lub(p, list, 1.0, p.ux, p.uy, p.uz);
    reference_lubrication(lub, q, list);
    for (std::size_t k = 0; k < p.size(); ++k)  // velocities O(1e-3), CG to 1e-12 of |rhs|
      ASSERT_NEAR(p.ux[k], q.ux[k], 1e-15) << run << " particle " << k;
    ux[run] = p.ux;
  }
  WorkSplit::instance().set_shares({}, false);
  omp_set_num_threads(saved);
  for (int run = 1; run < runs; ++run) {
    ASSERT_EQ(lists[0].size(), lists[run].size());
    EXPECT_EQ(0, std::memcmp(lists[0].data(), lists[run].data(), lists[0].size() * sizeof(Pair))) << run;
    EXPECT_EQ(active[0], active[run]) << run;
    EXPECT_TRUE(same_bytes(ux[0], ux[run])) << run;
  }
}

// A scene saved at a step where the straight run then keeps its list (no search on the next step,
// not a re-sort step), loaded into a fresh scene: the next steps give the straight run's bits, and
// the resumed scene's first step refreshes the restored list instead of searching. Without the
// restore the resumed run would search at the restart positions, in another pair order.
TEST(VerletList, SceneResumedWhileTheListIsKeptEqualsStraight) {
  const RunSpec spec = test::spec_with({"run.threads=1"});
  const LatticeUnits lu = derive_lattice_units(spec);
  // the straight run's searches per step, to pick the split
  PeriodicSettling probe(spec, lu);
  probe.initialise();
  std::vector<std::int64_t> searches;
  for (int s = 0; s < 80; ++s) probe.step(), searches.push_back(probe.neighbour_search()->searches());
  int split = -1;  // steps done at the save; step split + 1 must refresh
  for (int s = 55; s < 78 && split < 0; ++s)
    if (s % SpatialOrder::kInterval != 0 && searches[s] == searches[s - 1]) split = s;
  ASSERT_GT(split, 0) << "no step in 56..78 kept the list";
  const std::string path = (std::filesystem::temp_directory_path() / ("slurry_verlet_" + std::to_string(getpid()) + ".h5")).string();
  PeriodicSettling straight(spec, lu), resumed(spec, lu);
  straight.initialise();
  for (int s = 0; s < split; ++s) straight.step();
  {
    io::H5Writer w(path, "slurry-restart", 1);
    straight.save(w);
    w.commit();
  }
  io::H5Reader r(path, "slurry-restart", 1);
  resumed.load(r);
  std::filesystem::remove(path);
  const std::int64_t restored = resumed.neighbour_search()->searches();
  for (int s = 0; s < 4; ++s) straight.step(), resumed.step();
  EXPECT_EQ(resumed.neighbour_search()->searches() - restored,
            straight.neighbour_search()->searches() - searches[split - 1]);
  const Particles &a = straight.particles(), &b = resumed.particles();
  for (std::size_t v = 0; v < a.arrays().size(); ++v) EXPECT_TRUE(same_bytes(*a.arrays()[v], *b.arrays()[v])) << v;
  EXPECT_TRUE(same_bytes(straight.lattice().populations(), resumed.lattice().populations()));
}
