// Particles kept in space-filling storage order: sorted by the unit cell (Delta^3) they occupy, z
// slowest, then y, then x. Threads own contiguous index ranges of the particle arrays and
// contiguous z ranges of the lattice, so after a sort each thread's particles lie in its own
// lattice planes and their stencils, pairs and velocities stay in its own cache: on this 2-core
// machine a cache line passed between the cores costs ~250 ns, more than most per-particle work.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "particles/particles.hpp"

namespace slurry {

class SpatialOrder {
 public:
  // Steps between sorts: particles move well under a cell in that time, and a sort costs about
  // one step's neighbour search. A function of the step number only, so runs and resumed runs
  // sort at the same steps and stay bit-identical for any thread count.
  static constexpr std::int64_t kInterval = 50;
  static bool due(std::int64_t step) { return step % kInterval == 0; }

  // Reorders every per-particle array of p (positions, velocities, forces, angular velocities and
  // p.id, the identity that outputs are written in) by cell, stably (ties keep storage order).
  void sort(Particles& p);
  std::size_t bytes() const;  // scratch held between sorts (capacities)

 private:
  std::vector<std::pair<std::int64_t, std::int64_t>> keys_;  // (cell, storage index)
  std::vector<double> scratch_;
  std::vector<std::int64_t> scratch_id_;
};

}  // namespace slurry
