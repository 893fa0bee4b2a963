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
              for (int ox : off[0])
                neighbour_cells_.push_back((cx + ox + nc[0]) % nc[0] +
                                           nc[0] * ((cy + oy + nc[1]) % nc[1] + nc[1] * ((cz + oz + nc[2]) % nc[2])));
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
  for (int c = 0; c < ncell; ++c)
    for (int a = cell_start_[c]; a < cell_start_[c + 1]; ++a) {
      const int i = sorted_[a];
      const double xi = p.x[i], yi = p.y[i], zi = p.z[i];
      for (int nb = neighbour_start_[c]; nb < neighbour_start_[c + 1]; ++nb) {
        const int d = neighbour_cells_[nb];
        for (int b = cell_start_[d]; b < cell_start_[d + 1]; ++b) {
          const int j = sorted_[b];
          if (j <= i) continue;
          const double dx = min_image(p.x[j] - xi, Lx), dy = min_image(p.y[j] - yi, Ly);
          const double dz = min_image(p.z[j] - zi, Lz);
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (r2 >= c2 || r2 == 0.0) continue;
          const double r = std::sqrt(r2);
          pairs_.push_back({i, j, dx / r, dy / r, dz / r, r});
        }
      }
    }
  return pairs_;
}

}  // namespace slurry
