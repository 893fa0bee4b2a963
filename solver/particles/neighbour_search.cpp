#include "particles/neighbour_search.hpp"

#include <algorithm>
#include <cmath>

namespace slurry {

const std::vector<Pair>& NeighbourSearch::find_pairs(const Particles& p) {
  int nc[3];
  for (int a = 0; a < 3; ++a) nc[a] = std::max(1, static_cast<int>(std::floor(p.box[a] / cutoff_)));
  const int ncell = nc[0] * nc[1] * nc[2];
  head_.assign(ncell, -1);
  next_.assign(p.size(), -1);
  auto cell_of = [&](double v, int a) { return std::min(nc[a] - 1, static_cast<int>(v / p.box[a] * nc[a])); };
  // insert in reverse so that each cell lists particles in increasing index
  for (int i = static_cast<int>(p.size()) - 1; i >= 0; --i) {
    const int c = cell_of(p.x[i], 0) + nc[0] * (cell_of(p.y[i], 1) + nc[1] * cell_of(p.z[i], 2));
    next_[i] = head_[c];
    head_[c] = i;
  }
  // unique neighbour offsets per dimension (boxes of 1 or 2 cells must not visit a cell twice)
  std::vector<int> off[3];
  for (int a = 0; a < 3; ++a) off[a] = nc[a] == 1 ? std::vector<int>{0} : nc[a] == 2 ? std::vector<int>{0, 1}
                                                                                      : std::vector<int>{-1, 0, 1};
  pairs_.clear();
  const double c2 = cutoff_ * cutoff_;
  for (int cz = 0; cz < nc[2]; ++cz)
    for (int cy = 0; cy < nc[1]; ++cy)
      for (int cx = 0; cx < nc[0]; ++cx) {
        const int c = cx + nc[0] * (cy + nc[1] * cz);
        for (int i = head_[c]; i >= 0; i = next_[i])
          for (int oz : off[2])
            for (int oy : off[1])
              for (int ox : off[0]) {
                const int d = (cx + ox + nc[0]) % nc[0] + nc[0] * ((cy + oy + nc[1]) % nc[1] +
                                                                   nc[1] * ((cz + oz + nc[2]) % nc[2]));
                for (int j = head_[d]; j >= 0; j = next_[j]) {
                  if (j <= i) continue;
                  const double dx = min_image(p.x[j] - p.x[i], p.box[0]);
                  const double dy = min_image(p.y[j] - p.y[i], p.box[1]);
                  const double dz = min_image(p.z[j] - p.z[i], p.box[2]);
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
