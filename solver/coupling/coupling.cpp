#include "coupling/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace slurry {

Coupling::Coupling(LatticeGrid grid, double lambda, double max_phi)
    : grid_(grid), uniform_(std::isinf(lambda)), kernel_(uniform_ ? 1.0 : lambda), max_phi_(max_phi) {
  const auto n = grid_.n();
  phi_.assign(n, 0.0);
  phic_.assign(n, 1.0);
  phic_prev_.assign(n, 1.0);
  fsx_.assign(n, 0.0), fsy_.assign(n, 0.0), fsz_.assign(n, 0.0);
  W_ = uniform_ ? 0 : kernel_.width();
}

void Coupling::compute_stencils(const Particles& p) {
  const std::size_t N = p.size();
  build_colours(p);
  wx_.resize(N * W_), wy_.resize(N * W_), wz_.resize(N * W_);
  ix_.resize(N * W_), iy_.resize(N * W_), iz_.resize(N * W_);
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < N; ++k) {
    int sx, sy, sz;  // stencil start cells (unwrapped)
    kernel_.weights(p.x[k], sx, &wx_[k * W_]);
    kernel_.weights(p.y[k], sy, &wy_[k * W_]);
    kernel_.weights(p.z[k], sz, &wz_[k * W_]);
    for (int a = 0; a < W_; ++a) {  // wrapped cell indices, once per step (no modulo in the hot loops)
      ix_[k * W_ + a] = ((sx + a) % grid_.nx + grid_.nx) % grid_.nx;
      iy_[k * W_ + a] = std::int64_t(grid_.nx) * (((sy + a) % grid_.ny + grid_.ny) % grid_.ny);
      iz_[k * W_ + a] = std::int64_t(grid_.nx) * grid_.ny * (((sz + a) % grid_.nz + grid_.nz) % grid_.nz);
    }
  }
}


// Race-free spreading without atomics: particles are grouped into z slabs of the stencil width W by
// their wrapped stencil start; slabs two apart never touch the same cell, so the even slabs run in
// parallel, then the odd ones (then the last slab alone if the count is odd: it wraps onto slab 0).
// Within a slab particles keep their index order, so every cell sums its contributions in the same
// order whatever the thread count: results are bit-identical for 1 and 2 threads.
void Coupling::build_colours(const Particles& p) {
  const int W = std::max(1, W_);
  groups_ = std::max(1, grid_.nz / W);
  group_start_.assign(groups_ + 1, 0);
  const std::size_t N = p.size();
  group_of_.resize(N);
  for (std::size_t k = 0; k < N; ++k) {
    const int s = static_cast<int>(std::floor(p.z[k] - kernel_.lambda()));
    const int z0 = ((s % grid_.nz) + grid_.nz) % grid_.nz;
    group_of_[k] = std::min(groups_ - 1, z0 / W);
    ++group_start_[group_of_[k] + 1];
  }
  for (int g = 0; g < groups_; ++g) group_start_[g + 1] += group_start_[g];
  group_members_.resize(N);
  std::vector<int> fill(group_start_.begin(), group_start_.end() - 1);
  for (std::size_t k = 0; k < N; ++k) group_members_[fill[group_of_[k]]++] = static_cast<int>(k);
}

template <class F>
void Coupling::for_each_coloured(F&& f) const {
  if (groups_ < 2) {  // box too thin for two slabs: serial in slab order
    for (int m : group_members_) f(static_cast<std::size_t>(m));
    return;
  }
  const bool odd = groups_ % 2 == 1;
  for (int phase = 0; phase < (odd ? 3 : 2); ++phase) {
    const int first = phase == 2 ? groups_ - 1 : phase;
    const int last = phase == 2 ? groups_ : (odd ? groups_ - 1 : groups_);  // exclusive
    const int step = phase == 2 ? 1 : 2;
#pragma omp parallel for schedule(dynamic, 1)
    for (int g = first; g < last; g += step)
      for (int a = group_start_[g]; a < group_start_[g + 1]; ++a) f(static_cast<std::size_t>(group_members_[a]));
  }
}

std::int64_t Coupling::map_solids_fraction(const Particles& p) {
  const auto n = grid_.n();
  const double vp = M_PI * p.diameter * p.diameter * p.diameter / 6.0;  // particle volume / Delta^3
  std::int64_t clipped = 0;
  if (uniform_) {
    global_phi_ = double(p.size()) * vp / double(n);
    std::fill(phi_.begin(), phi_.end(), global_phi_);
    std::fill(phic_.begin(), phic_.end(), 1.0 - global_phi_);
  } else {
    compute_stencils(p);
    std::fill(phi_.begin(), phi_.end(), 0.0);
    for_each_coloured([&](std::size_t k) { for_each_weight(k, vp, [&](std::int64_t i, double w) { phi_[i] += w; }); });
    for (std::int64_t i = 0; i < n; ++i) {
      if (phi_[i] > max_phi_) phi_[i] = max_phi_, ++clipped;
      phic_[i] = 1.0 - phi_[i];
    }
  }
  if (!have_prev_) phic_prev_ = phic_, have_prev_ = true;  // no d phi_c/dt spike at step 0
  return clipped;
}

void Coupling::interpolate(const Particles& p, const std::vector<double>& ux, const std::vector<double>& uy,
                           const std::vector<double>& uz) {
  const std::size_t N = p.size();
  u_seen_x.resize(N), u_seen_y.resize(N), u_seen_z.resize(N), phi_seen.resize(N);
  if (uniform_) {
    const double inv = 1.0 / double(grid_.n());
    const double mx = std::accumulate(ux.begin(), ux.end(), 0.0) * inv;
    const double my = std::accumulate(uy.begin(), uy.end(), 0.0) * inv;
    const double mz = std::accumulate(uz.begin(), uz.end(), 0.0) * inv;
    std::fill(u_seen_x.begin(), u_seen_x.end(), mx);
    std::fill(u_seen_y.begin(), u_seen_y.end(), my);
    std::fill(u_seen_z.begin(), u_seen_z.end(), mz);
    std::fill(phi_seen.begin(), phi_seen.end(), global_phi_);
    return;
  }
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < N; ++k) {
    double sx = 0, sy = 0, sz = 0, sp = 0;
    for_each_weight(k, 1.0, [&](std::int64_t i, double w) {
      sx += w * ux[i], sy += w * uy[i], sz += w * uz[i], sp += w * phi_[i];
    });
    u_seen_x[k] = sx, u_seen_y[k] = sy, u_seen_z[k] = sz, phi_seen[k] = sp;
  }
}

void Coupling::interpolate_field(const std::vector<double>& f, std::vector<double>& out) const {
  if (uniform_) {
    std::fill(out.begin(), out.end(), std::accumulate(f.begin(), f.end(), 0.0) / double(grid_.n()));
    return;
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    double s = 0;
    for_each_weight(k, 1.0, [&](std::int64_t i, double w) { s += w * f[i]; });
    out[k] = s;
  }
}

void Coupling::apply_drag(Particles& p, const DragLaw& law, double dt, const double liquid_accel[3]) {
  const std::size_t N = p.size();
  drag_x.resize(N), drag_y.resize(N), drag_z.resize(N);
  const double m = p.mass, vp = M_PI * p.diameter * p.diameter * p.diameter / 6.0;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < N; ++k) {
    // Two-body exact integration of the linear drag: particle (mass m) and the liquid it drags
    // along, of effective mass M = V_p rho phi_c / phi (each particle's share of the liquid: exact
    // for the collective mode, which is what an explicit liquid side makes unstable at low Re).
    // The relative velocity r = u - u_p obeys dr/dt = a_l - a_p - alpha r, alpha = K (1/m + 1/M).
    const double rx = u_seen_x[k] - p.ux[k], ry = u_seen_y[k] - p.uy[k], rz = u_seen_z[k] - p.uz[k];
    const double phi = std::fmin(phi_seen[k], max_phi_);
    const double K = law.coefficient(std::sqrt(rx * rx + ry * ry + rz * rz), phi);
    const double inv_M = phi / ((1.0 - phi) * vp * law.rho);
    const double alpha = K * (1.0 / m + inv_M) * dt;
    const double decay = alpha > 1e-12 ? (1.0 - std::exp(-alpha)) / alpha : 1.0;  // mean of exp over the step
    auto mean_r = [&](double r0, double al, double f) {
      const double r_inf = (al - f / m) * dt / alpha;  // (a_l - a_p) / alpha
      return r_inf + (r0 - r_inf) * decay;
    };
    drag_x[k] = K * mean_r(rx, liquid_accel[0], p.fx[k]);
    drag_y[k] = K * mean_r(ry, liquid_accel[1], p.fy[k]);
    drag_z[k] = K * mean_r(rz, liquid_accel[2], p.fz[k]);
    // the particle takes exactly the impulse the liquid gives back (PHYSICS.md Sec. 6)
    p.ux[k] += (drag_x[k] + p.fx[k]) * dt / m;
    p.uy[k] += (drag_y[k] + p.fy[k]) * dt / m;
    p.uz[k] += (drag_z[k] + p.fz[k]) * dt / m;
  }
}

void Coupling::spread_drag() {
  const auto n = grid_.n();
  if (uniform_) {
    double sx = 0, sy = 0, sz = 0;
    for (std::size_t k = 0; k < drag_x.size(); ++k) sx += drag_x[k], sy += drag_y[k], sz += drag_z[k];
    const double inv = -1.0 / double(n);
    for (std::int64_t i = 0; i < n; ++i) {
      fsx_[i] = sx * inv / phic_[i], fsy_[i] = sy * inv / phic_[i], fsz_[i] = sz * inv / phic_[i];
    }
    return;
  }
  std::fill(fsx_.begin(), fsx_.end(), 0.0);
  std::fill(fsy_.begin(), fsy_.end(), 0.0);
  std::fill(fsz_.begin(), fsz_.end(), 0.0);
  for_each_coloured([&](std::size_t k) {
    for_each_weight(k, -1.0, [&](std::int64_t i, double w) {
      fsx_[i] += w * drag_x[k], fsy_[i] += w * drag_y[k], fsz_[i] += w * drag_z[k];
    });
  });
  for (std::int64_t i = 0; i < n; ++i) {  // eq. 4 carries fs / phi_c
    const double inv = 1.0 / phic_[i];
    fsx_[i] *= inv, fsy_[i] *= inv, fsz_[i] *= inv;
  }
}

}  // namespace slurry
