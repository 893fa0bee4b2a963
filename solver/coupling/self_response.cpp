#include "coupling/self_response.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>
#include <vector>

#include "coupling/coupling.hpp"
#include "lattice/lattice.hpp"
#include "coupling/drag.hpp"
#include "particles/packing.hpp"
#include "particles/particles.hpp"

namespace slurry {

namespace {
// A = alpha / sqrt(e2) measured by tests/validation_undisturbed.cpp (SelfResponseTable, which prints and
// checks it): cube of L = max(24, 8 lambda) cells, tau = 1, mean over 5 sub-cell positions.
constexpr double kD[] = {0.75, 1.0, 1.5, 2.0};                  // d/Delta
constexpr double kInvLambda[] = {1.0 / 3.0, 0.5, 1.0 / 1.5, 1.0};  // d/lambda, ascending
constexpr double kAlpha[4][4] = {  // A [d/Delta][d/lambda]; columns lambda/d = 3, 2, 1.5, 1
    {0.14463, 0.12086, 0.11038, 0.10811},  // d/Delta 0.75
    {0.22289, 0.18488, 0.16588, 0.15597},  // d/Delta 1.0
    {0.40995, 0.34008, 0.30432, 0.28531},  // d/Delta 1.5
    {0.63156, 0.52454, 0.46950, 0.44822}  // d/Delta 2.0
};

// Position of x in the ascending table t (n entries): index i and weight s of t[i + 1], clamped.
void locate(const double* t, int n, double x, int& i, double& s) {
  if (x <= t[0]) { i = 0, s = 0; return; }
  if (x >= t[n - 1]) { i = n - 2, s = 1; return; }
  i = 0;
  while (x > t[i + 1]) ++i;
  s = (x - t[i]) / (t[i + 1] - t[i]);
}
}  // namespace

double dilute_self_response(double d_over_dx, double lambda_over_d, double e2) {
  if (std::isinf(lambda_over_d)) return 0.0;
  int i, j;
  double s, t;
  locate(kD, 4, d_over_dx, i, s);
  locate(kInvLambda, 4, 1.0 / lambda_over_d, j, t);
  const double A = (1 - s) * ((1 - t) * kAlpha[i][j] + t * kAlpha[i][j + 1]) + s * ((1 - t) * kAlpha[i + 1][j] + t * kAlpha[i + 1][j + 1]);
  return A * std::sqrt(e2);
}

namespace {
double g_override = -1.0;
}  // namespace

void set_oseen_reduction_override(double g) { g_override = g; }

double oseen_reduction(double re_w) {
  if (g_override >= 0) return g_override;
  // LoneSphere.CalibrateOseenReduction at lambda = 3 d = 2.25 Delta: Re_inf 0.1, 0.5, 1.85, 5, 10, measured
  // in Re_lambda; Re_w = Re_lambda w / lambda with the calibration kernel's w / lambda
  constexpr double kReLambda[] = {0.0, 0.3, 1.5, 5.55, 15.0, 30.0};
  constexpr double kG[] = {1.0, 0.972, 0.741, 0.387, 0.175, 0.092};
  static const double width_ratio = disturbance_width(2.25) / 2.25;
  const double re = re_w / width_ratio;  // the table's Re_lambda
  if (re >= kReLambda[5]) return kG[5] * kReLambda[5] / re;
  int i = 0;
  while (re > kReLambda[i + 1]) ++i;
  const double s = (re - kReLambda[i]) / (kReLambda[i + 1] - kReLambda[i]);
  return (1 - s) * kG[i] + s * kG[i + 1];
}

double exclusion_weight(const MappingKernel& kernel, double d) {
  // C(r) is separable: prod over axes of sum_i w_i(x_a) w_i(x_a + r_a). Midpoint rule over the cube
  // [-d, d]^3 (n^3 points, those with |r| < d), each at a sub-cell position from a fixed sequence.
  const int n = 24, W = kernel.width();
  std::vector<double> wa(W), wb(W);
  auto overlap_1d = [&](double xa, double xb) {
    int sa, sb;
    kernel.weights(xa, sa, wa.data());
    kernel.weights(xb, sb, wb.data());
    double s = 0;
    for (int i = 0; i < W; ++i) {
      const int j = sa + i - sb;
      if (j >= 0 && j < W) s += wa[i] * wb[j];
    }
    return s;
  };
  const double h = 2.0 * d / n, golden = 0.6180339887498949;
  double sum = 0, frac = 0.123;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const double r[3] = {-d + (a + 0.5) * h, -d + (b + 0.5) * h, -d + (c + 0.5) * h};
        if (r[0] * r[0] + r[1] * r[1] + r[2] * r[2] >= d * d) continue;
        double prod = 1;
        for (int k = 0; k < 3; ++k) {
          frac = std::fmod(frac + golden, 1.0);
          const double x = 50.0 + frac;
          prod *= overlap_1d(x, x + r[k]);
        }
        sum += prod;
      }
  return sum * h * h * h;
}

namespace {
// Sources of a frozen particle field: the coupling's phi_c and force, less their sum spread uniformly
// (the lattice's plain momentum sum takes the force field's sum: no net force on the box).
LatticeSources counter_forced_sources(const Coupling& c, std::int64_t n) {
  const double* fx = c.force_x();
  LatticeSources src;
  src.body_force[0] = -std::accumulate(fx, fx + n, 0.0) / double(n);
  src.force_x = c.force_x(), src.force_y = c.force_y(), src.force_z = c.force_z();
  src.liquid_fraction = c.liquid_fraction().data(), src.liquid_fraction_prev = c.liquid_fraction_prev().data();
  return src;
}

// The liquid velocity (j + f/2)/rho that particle k interpolates, less the box mean: not the bare j/rho
// the scene interpolates, which differs at the particle by the half of its own force (the coupling adds
// that exactly). rho: of the lattice's last step, which must have written its fields.
double liquid_velocity_at(const Lattice& lat, Coupling& c, const Particles& p, const LatticeSources& src, std::size_t k,
                          std::vector<double>& ux, std::vector<double>& uy, std::vector<double>& uz) {
  const std::int64_t n = lat.grid().n();
  lat.bare_velocity(ux, uy, uz);
  const auto& rho = lat.rho();
  for (std::int64_t i = 0; i < n; ++i) ux[i] += 0.5 * (src.force_x[i] + src.body_force[0]) / rho[i];
  c.interpolate(p, ux, uy, uz);
  return c.u_seen_x[k] - std::accumulate(ux.begin(), ux.end(), 0.0) / double(n);
}
}  // namespace

SelfResponseMeasurement measure_self_response(double d, double lambda_over_d, double tau, int L, const double offset[3],
                                              double tol, long max_steps, double re_slip, int stretch) {
  const LatticeGrid g{stretch * L, L, L};
  double e2 = 0;
  const double nu = (tau - 0.5) / 3.0, V = re_slip * nu / d;
  // the converged interpolated velocity less the box mean, for a force F on the particle
  auto converged = [&](double F) {
    Lattice lat(g, tau, 0.1875);
    Coupling c(g, lambda_over_d * d, 0.9);
    Particles p;
    p.diameter = d, p.mass = 1.0;
    p.box[0] = stretch * L, p.box[1] = p.box[2] = L;
    p.resize(1, false);
    p.x[0] = 0.5 * stretch * L + offset[0], p.y[0] = 0.5 * L + offset[1], p.z[0] = 0.5 * L + offset[2];
    c.map_solids_fraction(p);
    c.end_step();  // phi_c frozen: d phi_c/dt = 0, the u . grad phi_c source stays
    lat.initialise(1.0, V, 0, 0);
    c.drag_x = {F}, c.drag_y = {0.0}, c.drag_z = {0.0};
    c.spread_drag();
    const LatticeSources src = counter_forced_sources(c, g.n());
    std::vector<double> ux, uy, uz;
    auto seen = [&] { return liquid_velocity_at(lat, c, p, src, 0, ux, uy, uz); };
    double prev = 0, u = 0;
    long s = 0;
    const int every = 200;
    while (s < max_steps) {
      for (int k = 0; k < every; ++k) lat.step(src, k == every - 1);  // rho of the last step for seen()
      s += every;
      u = seen();
      if (s > every && std::abs(u - prev) < tol * std::max(std::abs(u), F / (nu * d) * 1e-2)) break;
      prev = u;
    }
    e2 = c.phi_seen[0] / (M_PI * d * d * d / 6.0);  // phi_seen of a lone particle is V_p sum eta^2
    return std::pair<double, long>(u, s);
  };
  const double F = 1e-5 * nu * d;  // F/(mu d) = 1e-5, far below V: linear
  auto [u, s] = converged(F);
  // in a stream the liquid also speeds up through the particle's own mapped volume (continuity with
  // phi_c): that part does not scale with F; remove it with the run without force
  double gain = 0;
  if (V > 0) {
    const auto [u0, s0] = converged(0.0);
    u -= u0, s += s0, gain = u0 / V;
  }
  SelfResponseMeasurement m;
  m.alpha_box = -u * nu * d / F;
  m.alpha = m.alpha_box + (stretch == 2 ? kStokesletImagesLong211 : kStokesletImagesCube) * d / (8.0 * M_PI * L);
  m.steps = s;
  m.volume_gain = gain;
  m.e2 = e2;
  return m;
}

DenseResponse measure_dense_self_response(double d, double lambda_over_d, double nu, int nx, std::size_t N,
                                          unsigned long long seed, int targets) {
  const LatticeGrid g{nx, nx / 2, nx / 2};
  const double tau = 3.0 * nu + 0.5, vp = M_PI * d * d * d / 6.0;
  Particles p;
  p.diameter = d, p.mass = 1.0;
  p.box[0] = g.nx, p.box[1] = g.ny, p.box[2] = g.nz;
  build_random_packing(p, N, seed);
  Coupling c(g, lambda_over_d * d, 0.9);
  c.map_solids_fraction(p);
  c.end_step();
  const DragLaw law{nu, d, 2.65, false};
  const double lambda = lambda_over_d * d, alpha0 = dilute_self_response(d, lambda_over_d, 1.0);
  DenseResponse out{0, 0, 0, 0, 0};
  std::vector<double> ux, uy, uz, K(N);
  for (int t = 0; t < targets; ++t) {
    const std::size_t k0 = std::size_t(t) * (N / std::size_t(targets));
    Lattice lat(g, tau, 0.1875);
    lat.initialise(1.0, 0, 0, 0);
    lat.bare_velocity(ux, uy, uz);
    c.interpolate(p, ux, uy, uz);
    for (std::size_t k = 0; k < N; ++k) K[k] = law.coefficient(0.3 * nu / d, std::fmin(c.phi_seen[k], 0.9));
    const double F = 1e-5 * nu * d;
    double prev = 0, u = 0;
    for (long s = 0; s < 20000; s += 100) {
      for (int i = 0; i < 100; ++i) {
        lat.bare_velocity(ux, uy, uz);
        c.interpolate(p, ux, uy, uz);
        c.drag_x.assign(N, 0.0), c.drag_y.assign(N, 0.0), c.drag_z.assign(N, 0.0);
        for (std::size_t k = 0; k < N; ++k)
          if (k != k0) c.drag_x[k] = K[k] * c.u_seen_x[k], c.drag_y[k] = K[k] * c.u_seen_y[k], c.drag_z[k] = K[k] * c.u_seen_z[k];
        c.drag_x[k0] = F;
        c.spread_drag();
        lat.step(counter_forced_sources(c, g.n()), true);
      }
      u = liquid_velocity_at(lat, c, p, counter_forced_sources(c, g.n()), k0, ux, uy, uz);  // at the target
      if (s > 0 && std::abs(u - prev) < 1e-4 * std::abs(u)) break;
      prev = u;
    }
    // the target's own mapped volume (its phi_seen alone) and the others'
    Particles one = p;
    for (auto* v : one.arrays())
      if (!v->empty()) *v = {(*v)[k0]};
    one.id = {0};
    Coupling c1(g, lambda, 0.9);
    c1.map_solids_fraction(one);
    const std::vector<double> zero(g.n(), 0.0);
    c1.interpolate(one, zero, zero, zero);
    const double ps = c1.phi_seen[0], po = std::fmax(0.0, c.phi_seen[k0] - ps);
    const double alpha = -u * nu * d / F, Kk = K[k0] / (nu * d);
    out.alpha += alpha / targets, out.c += alpha * Kk / targets, out.phi_seen += c.phi_seen[k0] / targets;
    out.alpha_dilute += alpha0 * std::sqrt(ps / vp) / targets;
    out.c_model += self_fraction(alpha0 * std::sqrt(ps / vp), Kk, ps, po) / targets;
  }
  return out;
}

}  // namespace slurry
