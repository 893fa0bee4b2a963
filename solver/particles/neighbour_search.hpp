// Cell-list neighbour search on the periodic box: pairs with centre distance below a cut-off, kept
// as a Verlet list (cut-off plus a skin) between searches when the scene gives a skin.
#pragma once
#include <cstdint>
#include <vector>

#include "parallel/thread_rows.hpp"
#include "particles/particles.hpp"

namespace slurry {

struct Pair {
  int i, j;
  double nx, ny, nz;  // unit vector from i to j (minimum image)
  double dist;        // centre distance
};

class NeighbourSearch {
 public:
  // skin = 0: every find_pairs() is a search at the cut-off. skin > 0: the list radius is cutoff + skin.
  explicit NeighbourSearch(double cutoff, double skin = 0.0) : cutoff_(cutoff), skin_(skin) {}
  // Searches (i < j, n from i to j): every pair within cutoff + skin, once each, in cell order;
  // those at the cut-off or beyond get dist = inf and n = 0 (see update()).
  const std::vector<Pair>& find_pairs(const Particles& p);
  // Verlet list: while no particle has moved more than skin / 2 (less a 2% margin for rounding)
  // since the last search, keeps that search's pairs, in its order, and only recomputes their n and
  // dist from the current positions (the same values a search gives, bit for bit), so every pair
  // now within the cut-off is in the list. Pairs beyond it (and coincident centres, which a search
  // at skin 0 skips; with a skin they are listed, as they may part) stay listed with dist = inf and
  // n = 0, where no pair force acts: the forces are those of a search at the cut-off, summed in the
  // list's order. Searches when `search` is true (the
  // scene re-sorted its storage), when there is no list, or when a particle moved further. The
  // list and its order depend only on the positions at the search, for any thread count.
  const std::vector<Pair>& update(const Particles& p, bool search);
  // Restart: the list the search at these positions (storage order of p) gave, refreshed to p's.
  void restore(const Particles& p, const std::vector<double>& x, const std::vector<double>& y,
               const std::vector<double>& z);
  // Positions at the last search (empty without a skin): what a restart file keeps of the list.
  const std::vector<double>& searched_x() const { return ref_x_; }
  const std::vector<double>& searched_y() const { return ref_y_; }
  const std::vector<double>& searched_z() const { return ref_z_; }
  std::int64_t searches() const { return searches_; }  // searches and update() calls so far
  std::int64_t updates() const { return updates_; }
  double cutoff() const { return cutoff_; }
  double skin() const { return skin_; }
  const std::vector<Pair>& pairs() const { return pairs_; }
  // Per particle, the indices into pairs() of its pairs, in pair order: incident()[incident_start()[i]
  // .. incident_start()[i + 1]). Rebuilt with the pairs. Lets pair forces be summed per particle in
  // parallel in exactly the serial order.
  const std::vector<int>& incident_start() const { return incident_start_; }
  const std::vector<int>& incident() const { return incident_; }
  // The pairs a pair force can act on (finite dist, within the cut-off): their indices into pairs(),
  // in pair order. Lubrication takes these, skipping the skin's pairs without a branch per pair.
  const int* active_pairs() const { return active_.data(); }
  std::size_t active_pair_count() const { return n_active_; }
  // Bytes held (capacities): cell list, positions in cell order, pair list and thread buffers, incidence.
  std::size_t bytes() const;

 private:
  double cutoff_, skin_;
  std::vector<double> ref_x_, ref_y_, ref_z_;  // positions at the last search (with a skin)
  std::int64_t searches_ = 0, updates_ = 0;
  bool moved_past_half_skin(const Particles& p) const;
  void refresh(const Particles& p);  // n and dist of the listed pairs from the current positions
  std::vector<int> active_;
  std::size_t n_active_ = 0;
  ThreadRowsOf<std::int64_t> active_count_;  // per thread: its active pairs, then their prefix sum
  // By every thread of a parallel region, with its share [e0, e1) of the pairs and the m of them
  // of finite dist, once every dist is final: fills active_.
  void index_active(std::int64_t e0, std::int64_t e1, std::int64_t m);
  int ncell_ = -1, nc_[3] = {0, 0, 0};
  std::vector<int> neighbour_start_, neighbour_cells_;  // per cell: its unique neighbour cells
  std::vector<int> cell_of_, cell_start_, sorted_, fill_;
  std::vector<double> xs_, ys_, zs_;  // positions in cell order
  bool half_shell_ = false;
  std::vector<Pair> pairs_;
  // Per thread, reused: its pairs, and the candidates of one particle within the cut-off. One cache
  // line each: the vector headers are written on every pair (push_back), and two threads writing one
  // line pass it between the cores for every pair (~250 ns a pass on the 2-core development VM).
  struct alignas(64) ThreadBuffers {
    std::vector<Pair> pairs;
    std::vector<int> hits;
  };
  std::vector<ThreadBuffers> buffers_;
  std::vector<std::size_t> offsets_;
  std::vector<int> incident_start_, incident_;
  ThreadRows incident_count_;  // per thread, a row of N: ends of its pairs, then fill positions
  ThreadRows range_total_;     // per thread: incidences of its particles (row t + 1; row 0 is 0)
  // Called by every thread of the search's parallel region, with its own pairs (see .cpp).
  void build_incidence(int N, const std::vector<Pair>& own);
};

}  // namespace slurry
