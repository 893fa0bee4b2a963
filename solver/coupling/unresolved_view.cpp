#include "coupling/unresolved_view.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "coupling/mapping_kernel.hpp"

namespace slurry {

UnresolvedView::UnresolvedView(LatticeGrid fine, double d, double lambda_over_d)
    : fine_(fine), lambda_over_d_(lambda_over_d), d_(d) {
  const int n[3] = {fine.nx, fine.ny, fine.nz};
  for (int a = 0; a < 3; ++a) {
    nc_[a] = std::max(1, int(std::lround(n[a] / d)));
    h_[a] = double(n[a]) / nc_[a];
    split_[a].resize(n[a]);
    for (int i = 0; i < n[a]; ++i) {  // fine cell [i, i + 1) against coarse faces at multiples of h
      const int c = std::min(nc_[a] - 1, int(std::floor(i / h_[a])));
      const double face = (c + 1) * h_[a];
      split_[a][i] = {c, std::clamp(face - i, 0.0, 1.0)};
    }
  }
  sum_lu_.assign(std::size_t(nc_[0]) * nc_[1] * nc_[2], 0.0);
  sum_l_.assign(sum_lu_.size(), 0.0);
}

void UnresolvedView::velocity_x(const Particles& p, const std::vector<double>& liquid, const double* u,
                                std::vector<double>& out) {
  if (std::int64_t(liquid.size()) != fine_.n())
    throw std::invalid_argument("UnresolvedView::velocity_x: " + std::to_string(liquid.size()) +
                                " liquid fractions for a grid of " + std::to_string(fine_.n()) + " cells");
  out.assign(p.size(), 0.0);
  std::fill(sum_lu_.begin(), sum_lu_.end(), 0.0);
  std::fill(sum_l_.begin(), sum_l_.end(), 0.0);
  const int cx = nc_[0], cy = nc_[1], cz = nc_[2];
  auto coarse = [&](int i, int j, int k) { return std::size_t(i % cx) + std::size_t(cx) * (std::size_t(j % cy) + std::size_t(cy) * (k % cz)); };
  for (int k = 0; k < fine_.nz; ++k) {  // volume average onto the coarse cells, split at their faces
    const auto [kc, fz] = split_[2][k];
    for (int j = 0; j < fine_.ny; ++j) {
      const auto [jc, fy] = split_[1][j];
      for (int i = 0; i < fine_.nx; ++i) {
        const auto [ic, fx] = split_[0][i];
        const std::int64_t f = fine_.index(i, j, k);
        const double l = liquid[f], lu = l * u[f];
        for (int c = 0; c < 2; ++c) {
          const double wz = c ? 1.0 - fz : fz;
          if (wz == 0.0) continue;
          for (int b = 0; b < 2; ++b) {
            const double wyz = (b ? 1.0 - fy : fy) * wz;
            if (wyz == 0.0) continue;
            for (int a = 0; a < 2; ++a) {
              const double w = (a ? 1.0 - fx : fx) * wyz;
              if (w == 0.0) continue;
              const std::size_t m = coarse(ic + a, jc + b, kc + c);
              sum_lu_[m] += w * lu, sum_l_[m] += w * l;
            }
          }
        }
      }
    }
  }
  if (std::isinf(lambda_over_d_)) {  // uniform mapping: every particle sees the mean liquid velocity
    const double lu = std::accumulate(sum_lu_.begin(), sum_lu_.end(), 0.0), l = std::accumulate(sum_l_.begin(), sum_l_.end(), 0.0);
    std::fill(out.begin(), out.end(), l > 0 ? lu / l : 0.0);
    return;
  }
  for (std::size_t m = 0; m < sum_l_.size(); ++m) sum_lu_[m] = sum_l_[m] > 0 ? sum_lu_[m] / sum_l_[m] : 0.0;
  // eq. 10 on the coarse grid: the kernel's half width lambda_over_d x d in coarse cells of each axis
  MappingKernel kx(lambda_over_d_ * d_ / h_[0]), ky(lambda_over_d_ * d_ / h_[1]), kz(lambda_over_d_ * d_ / h_[2]);
  std::vector<double> wx(kx.width()), wy(ky.width()), wz(kz.width());
  auto wrap_index = [](int i, int n) { return ((i % n) + n) % n; };
  for (std::size_t q = 0; q < p.size(); ++q) {
    int sx, sy, sz;
    const int nwx = kx.weights(p.x[q] / h_[0], sx, wx.data()), nwy = ky.weights(p.y[q] / h_[1], sy, wy.data()),
              nwz = kz.weights(p.z[q] / h_[2], sz, wz.data());
    double s = 0;
    for (int c = 0; c < nwz; ++c)
      for (int b = 0; b < nwy; ++b) {
        const double wyz = wy[b] * wz[c];
        for (int a = 0; a < nwx; ++a)
          s += wx[a] * wyz * sum_lu_[coarse(wrap_index(sx + a, cx), wrap_index(sy + b, cy), wrap_index(sz + c, cz))];
      }
    out[q] = s;
  }
}

std::size_t UnresolvedView::bytes() const {
  std::size_t b = (sum_lu_.capacity() + sum_l_.capacity()) * sizeof(double);
  for (const auto& s : split_) b += s.capacity() * sizeof(std::pair<int, double>);
  return b;
}

}  // namespace slurry
