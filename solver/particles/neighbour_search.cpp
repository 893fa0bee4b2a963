#include "particles/neighbour_search.hpp"

#include <algorithm>
#include <cmath>

namespace slurry {

// Cell list by counting sort (particles of a cell contiguous, in increasing index), and per cell
// the unique neighbour cells, computed once per box (boxes of 1 or 2 cells visit no cell twice).
const std::vector<Pair>& NeighbourSearch::find_pairs(const Particles& p) {
  int nc[3];
  for (int a = 0; a < 3; ++a) nc[a] = std::max(1, static_cast<int>(std::floor(p.box[a] / cutoff_)));
  const int ncell = nc[0] * nc[1] * nc[2];
  if (ncell != ncell_ || nc[0] != nc_[0] || nc[1] != nc_[1]) {
    ncell_ = ncell;
    for (int a = 0; a < 3; ++a) nc_[a] = nc[a];
    // boxes of at least 3 cells per side: the 13 forward neighbours (half shell); smaller boxes: every
    // unique neighbour cell, pairs kept once by index order
    half_shell_ = nc[0] >= 3 && nc[1] >= 3 && nc[2] >= 3;
    std::vector<int> off[3];
    for (int a = 0; a < 3; ++a)
      off[a] = nc[a] == 1 ? std::vector<int>{0} : nc[a] == 2 ? std::vector<int>{0, 1} : std::vector<int>{-1, 0, 1};
    neighbour_start_.assign(ncell + 1, 0);
    neighbour_cells_.clear();
    for (int cz = 0; cz < nc[2]; ++cz)
      for (int cy = 0; cy < nc[1]; ++cy)
        for (int cx = 0; cx < nc[0]; ++cx) {
          for (int oz : off[2])
            for (int oy : off[1])
              for (int ox : off[0]) {
                if (half_shell_) {  // forward: (oz, oy, ox) lexicographically after (0, 0, 0)
                  const bool forward = oz > 0 || (oz == 0 && (oy > 0 || (oy == 0 && ox > 0)));
                  if (!forward) continue;
                }
                neighbour_cells_.push_back((cx + ox + nc[0]) % nc[0] +
                                           nc[0] * ((cy + oy + nc[1]) % nc[1] + nc[1] * ((cz + oz + nc[2]) % nc[2])));
              }
          neighbour_start_[cx + nc[0] * (cy + nc[1] * cz) + 1] = static_cast<int>(neighbour_cells_.size());
        }
  }
  const int N = static_cast<int>(p.size());
  cell_of_.resize(N);
  cell_start_.assign(ncell + 1, 0);
  const double sx = nc[0] / p.box[0], sy = nc[1] / p.box[1], sz = nc[2] / p.box[2];
  for (int i = 0; i < N; ++i) {
    const int cx = std::min(nc[0] - 1, static_cast<int>(p.x[i] * sx));
    const int cy = std::min(nc[1] - 1, static_cast<int>(p.y[i] * sy));
    const int cz = std::min(nc[2] - 1, static_cast<int>(p.z[i] * sz));
    cell_of_[i] = cx + nc[0] * (cy + nc[1] * cz);
    ++cell_start_[cell_of_[i] + 1];
  }
  for (int c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  sorted_.resize(N);
  fill_.assign(cell_start_.begin(), cell_start_.end() - 1);
  for (int i = 0; i < N; ++i) sorted_[fill_[cell_of_[i]]++] = i;

  pairs_.clear();
  const double c2 = cutoff_ * cutoff_;
  const double Lx = p.box[0], Ly = p.box[1], Lz = p.box[2];
  // positions in cell order: the inner loop reads contiguous memory
  xs_.resize(N), ys_.resize(N), zs_.resize(N);
  for (int a = 0; a < N; ++a) xs_[a] = p.x[sorted_[a]], ys_[a] = p.y[sorted_[a]], zs_[a] = p.z[sorted_[a]];
  auto check = [&](int a, int b) {
    const double dx = min_image(xs_[b] - xs_[a], Lx), dy = min_image(ys_[b] - ys_[a], Ly);
    const double dz = min_image(zs_[b] - zs_[a], Lz);
    const double r2 = dx * dx + dy * dy + dz * dz;
    if (r2 >= c2 || r2 == 0.0) return;
    const double r = std::sqrt(r2);
    const int i = sorted_[a], j = sorted_[b];
    if (i < j) pairs_.push_back({i, j, dx / r, dy / r, dz / r, r});
    else pairs_.push_back({j, i, -dx / r, -dy / r, -dz / r, r});
  };
  if (half_shell_) {
    // each pair once: same cell with b > a, and the 13 forward neighbour cells
    for (int c = 0; c < ncell; ++c)
      for (int a = cell_start_[c]; a < cell_start_[c + 1]; ++a) {
        for (int b = a + 1; b < cell_start_[c + 1]; ++b) check(a, b);
        for (int nb = neighbour_start_[c]; nb < neighbour_start_[c + 1]; ++nb) {
          const int d = neighbour_cells_[nb];
          for (int b = cell_start_[d]; b < cell_start_[d + 1]; ++b) check(a, b);
        }
      }
  } else {
    for (int c = 0; c < ncell; ++c)
      for (int a = cell_start_[c]; a < cell_start_[c + 1]; ++a)
        for (int nb = neighbour_start_[c]; nb < neighbour_start_[c + 1]; ++nb) {
          const int d = neighbour_cells_[nb];
          for (int b = cell_start_[d]; b < cell_start_[d + 1]; ++b)
            if (sorted_[b] > sorted_[a]) check(a, b);
        }
  }
  return pairs_;
}

}  // namespace slurry
