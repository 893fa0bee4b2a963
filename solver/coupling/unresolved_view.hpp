// The resolved liquid as the unresolved method would see it (issue 20): the resolved analogue of the
// unresolved `u_seen`. The liquid velocity is volume-averaged (weighted by each cell's liquid
// fraction) onto a coarse grid of cells of side h ~ d, the unresolved grid of the paper's base case
// (d = Delta), and interpolated at each sphere's centre with the clipped-polynomial mapping kernel of
// half width lambda (eqs. 9-10), as Coupling::interpolate does on the unresolved grid. lambda = inf:
// the mean liquid velocity, which is what uniform mapping interpolates (its liquid fraction is the
// same in every cell), so that us_seen = us as in the unresolved runs.
// Assumes a fully periodic box. The coarse grid has round(n / d) cells per axis (at least one), so h
// is d to within the box's rounding; a fine cell that straddles a coarse face is split by its overlap.
#pragma once
#include <cstdint>
#include <utility>
#include <vector>

#include "lattice/lattice.hpp"
#include "particles/particles.hpp"

namespace slurry {

class UnresolvedView {
 public:
  // fine: the resolved lattice; d: the sphere diameter in its cells; lambda_over_d: the kernel's half
  // width in diameters (inf: uniform).
  UnresolvedView(LatticeGrid fine, double d, double lambda_over_d);
  // Per sphere, the x velocity of the coarse-grained liquid interpolated at its centre. Serial; for
  // the samples. liquid: each fine cell's liquid fraction; u: the fine x velocity (one per fine cell).
  void velocity_x(const Particles& p, const std::vector<double>& liquid, const double* u,
                  std::vector<double>& out);
  int coarse_cells(int axis) const { return nc_[axis]; }
  double coarse_spacing(int axis) const { return h_[axis]; }
  std::size_t bytes() const;

 private:
  LatticeGrid fine_;
  double lambda_over_d_, d_;
  int nc_[3];
  double h_[3];
  // per axis and fine index: the (first coarse index, its overlap fraction); the rest goes to the next
  std::vector<std::pair<int, double>> split_[3];
  std::vector<double> sum_lu_, sum_l_;  // per coarse cell: sum of overlap x liquid x u, and of overlap x liquid
};

}  // namespace slurry
