// Cell-list neighbour search on the periodic box: pairs with centre distance below a cut-off.
#pragma once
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
  explicit NeighbourSearch(double cutoff) : cutoff_(cutoff) {}
  // Rebuilds the pair list (i < j, n from i to j); each pair appears once, in cell order.
  const std::vector<Pair>& find_pairs(const Particles& p);
  const std::vector<Pair>& pairs() const { return pairs_; }
  // Per particle, the indices into pairs() of its pairs, in pair order: incident()[incident_start()[i]
  // .. incident_start()[i + 1]). Rebuilt with the pairs. Lets pair forces be summed per particle in
  // parallel in exactly the serial order.
  const std::vector<int>& incident_start() const { return incident_start_; }
  const std::vector<int>& incident() const { return incident_; }
  // With the half shell (at least 3 cells per side): the pairs found from the cells of z layer L
  // (cells of equal cz) are pairs()[layer_pair_start()[L] .. layer_pair_start()[L + 1]), and each
  // touches particles of layers L and L + 1 (wrapped) only. Empty otherwise.
  const std::vector<std::size_t>& layer_pair_start() const { return layer_pair_start_; }
  // Bytes held (capacities): cell list, positions in cell order, pair list and thread buffers, incidence.
  std::size_t bytes() const;

 private:
  double cutoff_;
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
  std::vector<std::size_t> layer_pair_start_;
  std::vector<int> layer_thread_;  // thread whose cell range holds the layer's first cell
  // Called by every thread of the search's parallel region, with its own pairs (see .cpp).
  void build_incidence(int N, const std::vector<Pair>& own);
};

}  // namespace slurry
