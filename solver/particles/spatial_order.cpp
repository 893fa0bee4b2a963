#include "particles/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace slurry {

void SpatialOrder::sort(Particles& p) {
  const std::int64_t N = static_cast<std::int64_t>(p.size());
  if (static_cast<std::int64_t>(p.id.size()) != N) {  // a caller that filled x, y, z by hand
    p.id.resize(N);
    std::iota(p.id.begin(), p.id.end(), 0);
  }
  auto cells = [&](int a) { return std::max<std::int64_t>(1, std::int64_t(std::ceil(p.box[a]))); };  // unit cells per side
  const std::int64_t nx = cells(0), ny = cells(1), nz = cells(2);
  auto cell = [](double x, std::int64_t n) -> std::int64_t {  // no float-to-int cast of NaN or of huge values
    if (!(x >= 1.0)) return 0;
    return x < double(n - 1) ? std::int64_t(x) : n - 1;
  };
  keys_.resize(N);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < N; ++k)
    keys_[k] = {(cell(p.z[k], nz) * ny + cell(p.y[k], ny)) * nx + cell(p.x[k], nx), k};
  std::sort(keys_.begin(), keys_.end());  // (cell, index) pairs are unique: the order is stable
  scratch_.resize(N);
  auto gather = [&](std::vector<double>& v) {
    if (static_cast<std::int64_t>(v.size()) != N) return;  // a module that is off (rotation)
#pragma omp parallel for schedule(static)
    for (std::int64_t k = 0; k < N; ++k) scratch_[k] = v[keys_[k].second];
    v.swap(scratch_);
  };
  for (auto* v : p.arrays()) gather(*v);
  scratch_id_.resize(N);
  for (std::int64_t k = 0; k < N; ++k) scratch_id_[k] = p.id[keys_[k].second];
  p.id.swap(scratch_id_);
}

std::size_t SpatialOrder::bytes() const {
  return keys_.capacity() * sizeof(keys_[0]) + scratch_.capacity() * sizeof(double) +
         scratch_id_.capacity() * sizeof(std::int64_t);
}

}  // namespace slurry
