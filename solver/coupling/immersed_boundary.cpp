#include "coupling/immersed_boundary.hpp"

#include <algorithm>
#include <cmath>

namespace slurry {

namespace {
inline int wrap_index(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }  // i in [-n, 2n)
inline int wrap_any(int i, int n) { return (i % n + n) % n; }
}  // namespace

ImmersedBoundary::ImmersedBoundary(LatticeGrid grid, double d) : grid_(grid), d_(d) {
  rm_ = 0.5 * d - kRetraction;
  const int n = markers_for(d);
  dv_ = shell_volume(d) / n;
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (int l = 0; l < n; ++l) {  // Fibonacci sphere: equal areas per marker
    const double z = 1.0 - (2.0 * l + 1.0) / n, r = std::sqrt(std::max(0.0, 1.0 - z * z));
    ux_.push_back(r * std::cos(golden * l)), uy_.push_back(r * std::sin(golden * l)), uz_.push_back(z);
  }
  const std::int64_t cells = grid.n();
  fx_.assign(cells, 0.0), fy_.assign(cells, 0.0), fz_.assign(cells, 0.0);
  // z slabs of at least d + 4 cells, an even number of them (the two colours alternate across the wrap)
  slabs_ = 2 * int(std::floor(grid.nz / (2.0 * (d + 4.0))));
  if (slabs_ < 2) slabs_ = 1;
}

// The three-point kernel's cells and weights along each axis around X (cell i centred at i + 1/2):
// x offsets, y and z offsets times the row and plane strides, already wrapped.
void ImmersedBoundary::stencil_of(double X, double Y, double Z, Stencil& s) const {
  const int i = int(std::floor(X)), j = int(std::floor(Y)), k = int(std::floor(Z));
  const std::int64_t row = grid_.nx, plane = std::int64_t(grid_.nx) * grid_.ny;
  for (int a = 0; a < 3; ++a) {
    s.w[a] = roma_delta(i + a - 1 + 0.5 - X), s.o[a] = wrap_index(i + a - 1, grid_.nx);
    s.w[3 + a] = roma_delta(j + a - 1 + 0.5 - Y), s.o[3 + a] = wrap_index(j + a - 1, grid_.ny) * row;
    s.w[6 + a] = roma_delta(k + a - 1 + 0.5 - Z), s.o[6 + a] = wrap_index(k + a - 1, grid_.nz) * plane;
  }
}

template <class F>
inline void for_stencil_cells(const ImmersedBoundary::Stencil& s, F&& f) {
  for (int c = 0; c < 3; ++c)
    for (int b = 0; b < 3; ++b) {
      const std::int64_t row = s.o[6 + c] + s.o[3 + b];
      const double wyz = s.w[3 + b] * s.w[6 + c];
      for (int a = 0; a < 3; ++a) f(row + s.o[a], s.w[a] * wyz);
    }
}

void ImmersedBoundary::force(Particles& p, std::vector<double>& ux, std::vector<double>& uy,
                             std::vector<double>& uz, const double body[3], double inv_mass, double inv_inertia) {
  const int N = int(p.size()), M = markers_per_sphere();
  const std::int64_t n = grid_.n();
  // u* = u_bare + b/2 + F/2: the arrays hold u_bare + F/2 (spreading adds F/2 to them), and the
  // uniform b/2 is added to each interpolated value (the kernel's weights sum to 1)
  const double bx = 0.5 * body[0], by = 0.5 * body[1], bz = 0.5 * body[2];
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) fx_[i] = fy_[i] = fz_[i] = 0.0;
  for (auto* v : {&hx, &hy, &hz, &tx, &ty, &tz}) v->assign(N, 0.0);
  dfx_.resize(std::size_t(N) * M), dfy_.resize(std::size_t(N) * M), dfz_.resize(std::size_t(N) * M);
  // spheres per slab, in storage order
  slab_start_.assign(slabs_ + 1, 0);
  slab_of_.resize(N);
  auto& slab_of = slab_of_;
  const double width = double(grid_.nz) / slabs_;
  for (int k = 0; k < N; ++k) slab_of[k] = std::min(slabs_ - 1, int(p.z[k] / width)), ++slab_start_[slab_of[k] + 1];
  for (int s = 0; s < slabs_; ++s) slab_start_[s + 1] += slab_start_[s];
  slab_members_.resize(N);
  {
    std::vector<int> fill(slab_start_.begin(), slab_start_.end() - 1);
    for (int k = 0; k < N; ++k) slab_members_[fill[slab_of[k]]++] = k;
  }
  const bool rot = !p.wx.empty();
  stencils_.resize(std::size_t(N) * M);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < N; ++k)  // the markers' cells and weights, once a step
    for (int l = 0; l < M; ++l)
      stencil_of(wrap(p.x[k] + rm_ * ux_[l], p.box[0]), wrap(p.y[k] + rm_ * uy_[l], p.box[1]),
                 wrap(p.z[k] + rm_ * uz_[l], p.box[2]), stencils_[std::size_t(k) * M + l]);
  for (int it = 0; it < kForcingIterations; ++it) {
#pragma omp parallel for schedule(static)
    for (int k = 0; k < N; ++k) {
      double Hx = 0, Hy = 0, Hz = 0, Tx = 0, Ty = 0, Tz = 0;
      for (int l = 0; l < M; ++l) {
        const double rx = rm_ * ux_[l], ry = rm_ * uy_[l], rz = rm_ * uz_[l];
        double vx = bx, vy = by, vz = bz;
        for_stencil_cells(stencils_[std::size_t(k) * M + l],
                          [&](std::int64_t c, double w) { vx += w * ux[c], vy += w * uy[c], vz += w * uz[c]; });
        double Ux = p.ux[k], Uy = p.uy[k], Uz = p.uz[k];
        if (rot) Ux += p.wy[k] * rz - p.wz[k] * ry, Uy += p.wz[k] * rx - p.wx[k] * rz, Uz += p.wx[k] * ry - p.wy[k] * rx;
        const double ex = Ux - vx, ey = Uy - vy, ez = Uz - vz;
        const double gx = 2.0 * ex * dv_, gy = 2.0 * ey * dv_, gz = 2.0 * ez * dv_;  // dF_l dV
        const std::size_t m = std::size_t(k) * M + l;
        dfx_[m] = gx, dfy_[m] = gy, dfz_[m] = gz;
        Hx -= gx, Hy -= gy, Hz -= gz;
        Tx -= ry * gz - rz * gy, Ty -= rz * gx - rx * gz, Tz -= rx * gy - ry * gx;
      }
      hx[k] += Hx, hy[k] += Hy, hz[k] += Hz, tx[k] += Tx, ty[k] += Ty, tz[k] += Tz;
      p.ux[k] += Hx * inv_mass, p.uy[k] += Hy * inv_mass, p.uz[k] += Hz * inv_mass;
      if (rot) p.wx[k] += Tx * inv_inertia, p.wy[k] += Ty * inv_inertia, p.wz[k] += Tz * inv_inertia;
    }
    if (slabs_ == 1) {
      spread_slab(0, ux.data(), uy.data(), uz.data());
    } else {
      for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic, 1)
        for (int s = colour; s < slabs_; s += 2) spread_slab(s, ux.data(), uy.data(), uz.data());
      }
    }
  }
}

void ImmersedBoundary::spread_slab(int slab, double* __restrict vx, double* __restrict vy, double* __restrict vz) {
  const int M = markers_per_sphere();
  for (int e = slab_start_[slab]; e < slab_start_[slab + 1]; ++e) {
    const int k = slab_members_[e];
    for (int l = 0; l < M; ++l) {
      const std::size_t m = std::size_t(k) * M + l;
      const double gx = dfx_[m], gy = dfy_[m], gz = dfz_[m];
      for_stencil_cells(stencils_[m], [&](std::int64_t c, double w) {
        fx_[c] += w * gx, fy_[c] += w * gy, fz_[c] += w * gz;
        vx[c] += 0.5 * w * gx, vy[c] += 0.5 * w * gy, vz[c] += 0.5 * w * gz;
      });
    }
  }
}

void ImmersedBoundary::liquid_fraction(const Particles& p, std::vector<double>& out) const {
  const std::int64_t n = grid_.n();
  out.assign(n, 0.0);
  const double R = 0.5 * d_, vp = M_PI * d_ * d_ * d_ / 6.0;
  const int reach = int(std::ceil(R + 1.0));
  std::vector<std::pair<std::int64_t, double>> cells;
  for (std::size_t k = 0; k < p.size(); ++k) {
    cells.clear();
    double sum = 0;
    const int i0 = int(std::floor(p.x[k])), j0 = int(std::floor(p.y[k])), k0 = int(std::floor(p.z[k]));
    for (int c = -reach; c <= reach; ++c)
      for (int b = -reach; b <= reach; ++b)
        for (int a = -reach; a <= reach; ++a) {
          const double dx = i0 + a + 0.5 - p.x[k], dy = j0 + b + 0.5 - p.y[k], dz = k0 + c + 0.5 - p.z[k];
          const double s = std::clamp(R + 0.5 - std::sqrt(dx * dx + dy * dy + dz * dz), 0.0, 1.0);
          if (s == 0.0) continue;
          cells.emplace_back(grid_.index(wrap_any(i0 + a, grid_.nx), wrap_any(j0 + b, grid_.ny), wrap_any(k0 + c, grid_.nz)), s);
          sum += s;
        }
    const double scale = vp / sum;
    for (const auto& [i, s] : cells) out[i] += s * scale;
  }
  for (auto& v : out) v = std::max(0.0, 1.0 - v);
}

void ImmersedBoundary::filtered_velocity(const Particles& p, const std::vector<double>& liquid,
                                         const std::vector<double>& u, double side, std::vector<double>& out) const {
  out.assign(p.size(), 0.0);
  const double h = 0.5 * side;
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  auto overlap = [](int i, double lo, double hi) { return std::max(0.0, std::min(i + 1.0, hi) - std::max(double(i), lo)); };
  for (std::size_t k = 0; k < p.size(); ++k) {
    const double x = p.x[k], y = p.y[k], z = p.z[k];
    double w = 0, s = 0;
    for (int c = int(std::floor(z - h)); c <= int(std::floor(z + h)); ++c) {
      const double oz = overlap(c, z - h, z + h);
      for (int b = int(std::floor(y - h)); b <= int(std::floor(y + h)); ++b) {
        const double oyz = overlap(b, y - h, y + h) * oz;
        for (int a = int(std::floor(x - h)); a <= int(std::floor(x + h)); ++a) {
          const double o = overlap(a, x - h, x + h) * oyz;
          if (o == 0.0) continue;
          const auto i = grid_.index(wrap_any(a, nx), wrap_any(b, ny), wrap_any(c, nz));
          w += o * liquid[i], s += o * liquid[i] * u[i];
        }
      }
    }
    out[k] = w > 0 ? s / w : 0.0;
  }
}

std::size_t ImmersedBoundary::cell_bytes() const {
  return (fx_.capacity() + fy_.capacity() + fz_.capacity()) * sizeof(double);
}

std::size_t ImmersedBoundary::particle_bytes() const {
  std::size_t b = (dfx_.capacity() + dfy_.capacity() + dfz_.capacity()) * sizeof(double) + stencils_.capacity() * sizeof(Stencil);
  for (const auto* v : {&hx, &hy, &hz, &tx, &ty, &tz}) b += v->capacity() * sizeof(double);
  return b + (slab_members_.capacity() + slab_start_.capacity()) * sizeof(int) + slab_of_.capacity() * sizeof(int);
}

}  // namespace slurry
