#include "coupling/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <fmt/format.h>

#include <omp.h>

#include "coupling/self_response.hpp"
#include "parallel/work_split.hpp"

namespace slurry {

Coupling::Coupling(LatticeGrid grid, double lambda, double max_phi)
    : grid_(grid), uniform_(std::isinf(lambda)), kernel_(uniform_ ? 1.0 : lambda), max_phi_(max_phi), lambda_(lambda) {
  const auto n = grid_.n();
  // stencil cell offsets are stored as 32-bit ints (cell_, half the bytes per particle of 64-bit ones);
  // unreachable from a run spec (its limits give at most 400 x 200 x 200 cells), a guard for other callers
  if (!uniform_ && n > std::numeric_limits<std::int32_t>::max())
    throw std::invalid_argument(fmt::format("Coupling: {} cells; at most {} are supported", n,
                                            std::numeric_limits<std::int32_t>::max()));
  phi_.assign(n, 0.0);
  phic_.assign(n, 1.0);
  phic_prev_.assign(n, 1.0);
  fsx_.assign(n, 0.0), fsy_.assign(n, 0.0), fsz_.assign(n, 0.0);
  W_ = uniform_ ? 0 : kernel_.width();
}

void Coupling::set_walls(bool x, bool y, bool z) {
  if (uniform_ && (x || y || z)) throw std::invalid_argument("Coupling: walls need local mapping (lambda finite)");
  walled_[0] = x, walled_[1] = y, walled_[2] = z, any_wall_ = x || y || z;
}

namespace {
// Cuts the W weights of cells start .. start + W - 1 (unwrapped) to the liquid cells 1 .. n - 1 of a
// walled axis and renormalises them to sum to 1 (set_walls).
void cut_at_walls(double* w, int W, int start, int n) {
  double sum = 0.0;
  bool cut = false;
  for (int a = 0; a < W; ++a) {
    const int u = start + a;
    if ((u < 1 || u > n - 1) && w[a] != 0.0) w[a] = 0.0, cut = true;
    sum += w[a];
  }
  if (cut && sum > 0.0)  // a stencil clear of the walls keeps the kernel's own weights, to the byte
    for (int a = 0; a < W; ++a) w[a] /= sum;
}
}  // namespace

// The canonical summation order of spreading (kept from the z-slab colouring this replaced, so
// results are bit-identical to it): particles are grouped into z slabs of the stencil width W by
// their wrapped stencil start; every cell adds the contributions of the even slabs first, then
// those of the odd ones (then those of the last slab if the count is odd: it wraps onto slab 0),
// within a slab in particle index order. rank_of_group_ gives each slab's place in that order.
void Coupling::size_stencils(const Particles& p) {
  const std::size_t N = p.size(), W = W_;
  const int groups = std::max(1, grid_.nz / std::max(1, W_));
  if (groups != groups_) {
    groups_ = groups;
    rank_of_group_.resize(groups);
    const int paired = groups % 2 == 1 ? groups - 1 : groups;
    for (int g = 0; g < groups; ++g)
      rank_of_group_[g] = groups < 2 || g >= paired ? g : g % 2 == 0 ? g / 2 : paired / 2 + g / 2;
  }
  w_.resize(3 * N * W), cell_.resize(3 * N * W), reach_x_.resize(N), slab_.resize(2 * N);
  plane_count_.resize(omp_get_max_threads(), std::size_t(grid_.nz) * groups_);  // incremented in the stencil loop
}

// Race-free spreading without atomics: each z plane of the grid is owned by one thread, which adds
// the stencil rows that fall into it, visiting the particles in the canonical order. Every cell
// therefore sums the same terms in the same order whatever the thread count (1 and 2 threads give
// the same bytes), and the planes of any box, even one or two stencils thick, run in parallel.
// The plane lists hold (k, c) sorted by (plane, slab rank, k, c): thread t counts the entries of
// its particles (a contiguous index range, WorkSplit) per (plane, rank), one thread turns the counts into fill
// positions (keys in order, threads in order within a key), then every thread fills its entries.
void Coupling::build_stencils_and_planes(const Particles& p) {
  const int T = omp_get_num_threads(), t = omp_get_thread_num();
  std::int64_t first, end;
  my_range(std::int64_t(p.size()), first, end);  // the thread's particles, contiguous in index order
  const std::size_t k0 = std::size_t(first), k1 = std::size_t(end);
  const int W = W_, nx = grid_.nx, ny = grid_.ny, nz = grid_.nz, G = groups_, keys = nz * G;
  auto wrap_start = [](int s, int n) { return ((s % n) + n) % n; };
  const std::int64_t row = nx, plane = std::int64_t(nx) * ny;
  int* cnt = plane_count_.row(t);
  std::fill(cnt, cnt + keys, 0);
  for (std::size_t k = k0; k < k1; ++k) {
    int sx, sy, sz;  // stencil start cells (unwrapped)
    double* w = &w_[k * 3 * W];
    reach_x_[k] = kernel_.weights(p.x[k], sx, w);  // the x loops stop at the zero tail
    kernel_.weights(p.y[k], sy, w + W);
    kernel_.weights(p.z[k], sz, w + 2 * W);
    if (any_wall_) {
      if (walled_[0]) cut_at_walls(w, W, sx, nx);
      if (walled_[1]) cut_at_walls(w + W, W, sy, ny);
      if (walled_[2]) cut_at_walls(w + 2 * W, W, sz, nz);
    }
    // wrapped cell indices, once per step (no modulo in the hot loops); one modulo per axis
    int x = wrap_start(sx, nx), y = wrap_start(sy, ny), z = wrap_start(sz, nz);
    const int rank = rank_of_group_[std::min(G - 1, z / std::max(1, W))];
    slab_[2 * k] = z, slab_[2 * k + 1] = rank;
    std::int32_t* ix = &cell_[k * 3 * W];
    for (int a = 0; a < W; ++a) {
      ix[a] = x, ix[W + a] = std::int32_t(row * y), ix[2 * W + a] = std::int32_t(plane * z);
      if (w[2 * W + a] != 0.0) ++cnt[z * G + rank];
      if (++x == nx) x = 0;
      if (++y == ny) y = 0;
      if (++z == nz) z = 0;
    }
  }
#pragma omp barrier
#pragma omp single
  {
    plane_start_.resize(nz + 1);
    int run = 0;
    for (int key = 0; key < keys; ++key) {
      if (key % G == 0) plane_start_[key / G] = run;
      for (int u = 0; u < T; ++u) {
        int& c = plane_count_.row(u)[key];
        const int n = c;
        c = run, run += n;
      }
    }
    plane_start_[nz] = run;
    plane_entries_.resize(run);
  }
  for (std::size_t k = k0; k < k1; ++k)
    for (int c = 0, z = slab_[2 * k]; c < W; ++c, z = z + 1 == nz ? 0 : z + 1)
      if (w_[(3 * k + 2) * W + c] != 0.0) plane_entries_[cnt[z * G + slab_[2 * k + 1]]++] = {int(k), c};
#pragma omp barrier
}

void Coupling::plane_range(int t, int T, int& z0, int& z1) const {
  const int nz = grid_.nz;
  auto first = [&](int u) {
    if (u <= 0) return 0;
    if (u >= T) return nz;
    const int target = int(WorkSplit::instance().begin(u, T, plane_start_[nz]));  // the thread's share of entries
    const int z = int(std::lower_bound(plane_start_.begin(), plane_start_.end() - 1, target) - plane_start_.begin());
    return z > 0 && target - plane_start_[z - 1] < plane_start_[z] - target ? z - 1 : z;  // the nearer boundary
  };
  z0 = first(t), z1 = first(t + 1);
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
    const std::int64_t plane = std::int64_t(grid_.nx) * grid_.ny;
    double* __restrict ph = phi_.data();
    double* __restrict pc = phic_.data();
    const double max_phi = max_phi_;
    size_stencils(p);
#pragma omp parallel reduction(+ : clipped)
    {
      build_stencils_and_planes(p);
      int z0, z1;
      plane_range(omp_get_thread_num(), omp_get_num_threads(), z0, z1);
      for (int z = z0; z < z1; ++z) {
        const std::int64_t i0 = z * plane, i1 = i0 + plane;
        std::fill(ph + i0, ph + i1, 0.0);
        for_each_plane_entry(z, [&](std::size_t k, int c) {
          for_each_weight_in_plane(k, c, vp, [&](std::int64_t i, double w) { ph[i] += w; });
        });
        for (std::int64_t i = i0; i < i1; ++i) {
          if (ph[i] > max_phi) ph[i] = max_phi, ++clipped;
          pc[i] = 1.0 - ph[i];
        }
      }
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
  // the loop that measures each thread's speed for WorkSplit (per-particle work, any split)
#pragma omp parallel
  {
    const double t0 = omp_get_wtime();
    std::int64_t k0, k1;
    my_range(std::int64_t(N), k0, k1);
    for (std::int64_t k = k0; k < k1; ++k) {
      double sx = 0, sy = 0, sz = 0, sp = 0;
      for_each_weight(std::size_t(k), 1.0, [&](std::int64_t i, double w) {
        sx += w * ux[i], sy += w * uy[i], sz += w * uz[i], sp += w * phi_[i];
      });
      u_seen_x[k] = sx, u_seen_y[k] = sy, u_seen_z[k] = sz, phi_seen[k] = sp;
    }
    WorkSplit::instance().record(omp_get_thread_num(), omp_get_wtime() - t0);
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
  const double mu_d = law.rho * law.nu * law.d;
  if (undisturbed_) self_fraction_.resize(N);  // per particle, summed in id order below: thread-independent bytes
#pragma omp parallel
  {
  std::int64_t k0, k1;
  my_range(std::int64_t(N), k0, k1);
  for (std::int64_t k = k0; k < k1; ++k) {
    // Two-body exact integration of the linear drag: particle (mass m) and the liquid it drags
    // along, of effective mass M = V_p rho phi_c / phi (each particle's share of the liquid: exact
    // for the collective mode, which is what an explicit liquid side makes unstable at low Re).
    // The relative velocity r = u - u_p obeys dr/dt = a_l - a_p - alpha r, alpha = K (1/m + 1/M).
    const double rx = u_seen_x[k] - p.ux[k], ry = u_seen_y[k] - p.uy[k], rz = u_seen_z[k] - p.uz[k];
    const double phi = std::fmin(phi_seen[k], max_phi_);
    const double slip = std::sqrt(rx * rx + ry * ry + rz * rz);
    double K, inv_M;  // the drag coefficient, and 1/M of the liquid share
    if (undisturbed_) {
      // Undisturbed (issue 22): the particle's own mapped volume phi_self = V_p sum_ijk eta^2 leaves the
      // others', which the exclusion hole under-counts by 1 - h. Its own force moves the liquid it sees
      // by c of the undisturbed slip r_u (alpha, screened), and the bare velocity j/rho it interpolates
      // reads F sum eta^2/(2 rho phi_c) = b F higher (the half force the bare velocity leaves out), and
      // the liquid crosses the particle's own mapped volume faster by kVolumeGain phi_self, so
      // r = (1 - c + b K + kVolumeGain phi_self) r_u = gain r_u and F = K r_u = (K / gain) r. K and c
      // depend on |r_u|: a few fixed-point sweeps (c changes slowly with the slip).
      double e2 = 0, b = 0;
      for_each_weight(std::size_t(k), 1.0, [&](std::int64_t i, double w) { e2 += w * w, b += w * w / phic_[i]; });
      b *= 0.5 / law.rho;
      const double phi_self = vp * e2, alpha_k = alpha_ * std::sqrt(e2);
      const double phi_others = std::fmax(0.0, phi_seen[k] - phi_self);
      const double phi_u = std::fmin(phi_others / (1.0 - exclusion_), max_phi_);
      const double hind = law.hindrance(phi_u);
      double c = 0, gain = 1;
      for (int it = 0; it < 3; ++it) {
        const double slip_u = slip / gain;
        K = law.coefficient(slip_u, phi_u, hind);
        c = self_fraction(alpha_k * oseen_reduction(slip_u * disturbance_width(lambda_) / law.nu), K / mu_d, phi_self, phi_others);
        gain = std::fmax(1.0 - c + b * K + kVolumeGain * phi_self, 1.0 - kMaxSelfFraction);
      }
      self_fraction_[k] = c;
      K /= gain;
      // the liquid share of the two-body integration is the one the particle drags along with the
      // others (the collective mode, fed by the liquid body force): its own share is in c. With
      // phi_seen there, a lone particle's steady drag would be K times the in-step catch-up of a
      // liquid that the body force does not feed (0.53 K at Re_inf 0.1, u_inf_lattice 0.05).
      inv_M = phi_u / ((1.0 - phi_u) * vp * law.rho);
    } else {
      K = law.coefficient(slip, phi);
      inv_M = phi / ((1.0 - phi) * vp * law.rho);
    }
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
  double self_sum = 0;
  if (undisturbed_)
    for (std::size_t k = 0; k < N; ++k) self_sum += self_fraction_[k];
  mean_self_fraction_ = N > 0 ? self_sum / double(N) : 0.0;
}

void Coupling::spread_drag() {
  const auto n = grid_.n();
  if (uniform_) {
    double sx = 0, sy = 0, sz = 0;
    for (std::size_t k = 0; k < drag_x.size(); ++k) sx += drag_x[k], sy += drag_y[k], sz += drag_z[k];
    const double inv = -1.0 / double(n);
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      fsx_[i] = sx * inv / phic_[i], fsy_[i] = sy * inv / phic_[i], fsz_[i] = sz * inv / phic_[i];
    }
    return;
  }
  const std::int64_t plane = std::int64_t(grid_.nx) * grid_.ny;
  double* __restrict fx = fsx_.data();
  double* __restrict fy = fsy_.data();
  double* __restrict fz = fsz_.data();
  const double* __restrict pc = phic_.data();
#pragma omp parallel
  {
    int z0, z1;
    plane_range(omp_get_thread_num(), omp_get_num_threads(), z0, z1);
    for (int z = z0; z < z1; ++z) {
      const std::int64_t i0 = z * plane, i1 = i0 + plane;
      std::fill(fx + i0, fx + i1, 0.0), std::fill(fy + i0, fy + i1, 0.0), std::fill(fz + i0, fz + i1, 0.0);
      for_each_plane_entry(z, [&](std::size_t k, int c) {
        const double dx = drag_x[k], dy = drag_y[k], dz = drag_z[k];
        for_each_weight_in_plane(k, c, -1.0, [&](std::int64_t i, double w) {
          fx[i] += w * dx, fy[i] += w * dy, fz[i] += w * dz;
        });
      });
      for (std::int64_t i = i0; i < i1; ++i) {  // eq. 4 carries fs / phi_c
        const double inv = 1.0 / pc[i];
        fx[i] *= inv, fy[i] *= inv, fz[i] *= inv;
      }
    }
  }
}

namespace {
template <class V> std::size_t bytes_of(const V& v) { return v.capacity() * sizeof(typename V::value_type); }
}  // namespace

std::size_t Coupling::cell_bytes() const {
  return bytes_of(phi_) + bytes_of(phic_) + bytes_of(phic_prev_) + bytes_of(fsx_) + bytes_of(fsy_) + bytes_of(fsz_);
}

std::size_t Coupling::particle_bytes() const {
  std::size_t b = 0;
  for (const auto* v : {&w_, &u_seen_x, &u_seen_y, &u_seen_z, &phi_seen, &drag_x, &drag_y, &drag_z, &self_fraction_})
    b += bytes_of(*v);
  b += bytes_of(cell_) + bytes_of(reach_x_) + bytes_of(plane_entries_);
  for (const auto* v : {&rank_of_group_, &slab_, &plane_start_})
    b += bytes_of(*v);
  return b + plane_count_.bytes();
}

}  // namespace slurry
