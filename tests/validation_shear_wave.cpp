// Decaying shear wave u_y(x) = U sin(2 pi x / L) on a periodic lattice: the amplitude decays as
// exp(-nu k^2 t) with nu = (tau - 1/2) / 3 (lattice units). Checks the viscosity and its convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "lattice/lattice.hpp"

using namespace slurry;

namespace {
constexpr double kMagic = 0.1875;  // the project default TRT magic parameter (io/spec.hpp)

// Amplitude of the sin(k x) mode of u_y, by projection over all cells (x = cell index).
double mode_amplitude(const Lattice& lat, double k) {
  const auto& g = lat.grid();
  double s = 0.0;
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) s += lat.uy()[g.index(x, y, z)] * std::sin(k * x);
  return 2.0 * s / double(g.n());
}

// Measured viscosity: fit of ln A(t) = ln A0 - nu k^2 t by least squares over steps in
// [t1, t2] = [0.2, 1.0] / (nu k^2) (one e-folding; the start skips the initial non-equilibrium transient).
double measured_nu(int L, double tau, double magic = kMagic) {
  const LatticeGrid g{L, 2, 2};
  Lattice lat(g, tau, magic);
  const double U = 1e-4, k = 2 * M_PI / L, nu = (tau - 0.5) / 3.0;
  std::vector<double> rho(g.n(), 1.0), ux(g.n(), 0.0), uy(g.n()), uz(g.n(), 0.0);
  for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
      for (int x = 0; x < g.nx; ++x) uy[g.index(x, y, z)] = U * std::sin(k * x);
  lat.initialise_fields(rho, ux, uy, uz);
  const LatticeSources src;
  const double rate = nu * k * k;
  const int t1 = static_cast<int>(std::lround(0.2 / rate)), t2 = static_cast<int>(std::lround(1.0 / rate));
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int n = 0;
  for (int t = 1; t <= t2; ++t) {
    lat.step(src);  // after step t, uy() is the velocity of collision t-1 (time level t-1)
    const double tl = t - 1;
    if (tl < t1) continue;
    const double a = std::log(mode_amplitude(lat, k));
    sx += tl, sy += a, sxx += tl * tl, sxy += tl * a, ++n;
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return -slope / (k * k);
}
}  // namespace

TEST(ShearWave, ViscosityWithinOnePercentAtL32) {
  for (double tau : {0.8, 0.51}) {
    const double nu = (tau - 0.5) / 3.0;
    const double err = measured_nu(32, tau) / nu - 1.0;
    std::printf("[shear wave] L = 32, tau = %.2f: nu_measured / nu - 1 = %.3e\n", tau, err);
    RecordProperty(tau > 0.6 ? "rel_err_nu_tau0.8" : "rel_err_nu_tau0.51", std::to_string(err));
    // The lattice viscosity carries an O((k Delta)^2) error; at k = 2 pi / 32 the brief's 1% is generous.
    EXPECT_LT(std::abs(err), 0.01) << "tau " << tau;
  }
}

TEST(ShearWave, ViscosityErrorIsSecondOrder) {
  const double tau = 0.8, nu = (tau - 0.5) / 3.0;
  double e[3];
  const int Ls[3] = {8, 16, 32};
  for (int i = 0; i < 3; ++i) {
    e[i] = measured_nu(Ls[i], tau) / nu - 1.0;
    std::printf("[shear wave] tau = %.2f, L = %d: rel. error of nu = %.3e\n", tau, Ls[i], e[i]);
  }
  if (std::abs(e[0]) < 1e-6) {
    // TRT with a magic parameter can cancel the leading dispersion error of the shear mode. Then
    // there is no order to measure; all errors must be at fit/round-off level.
    for (double x : e) EXPECT_LT(std::abs(x), 1e-6);
    return;
  }
  for (int i = 0; i < 2; ++i) {
    const double order = std::log2(std::abs(e[i]) / std::abs(e[i + 1]));
    std::printf("[shear wave] observed order %d -> %d: %.3f\n", Ls[i], Ls[i + 1], order);
    RecordProperty("order_" + std::to_string(Ls[i]) + "_" + std::to_string(Ls[i + 1]), std::to_string(order));
    // Leading error ~ (k Delta)^2, next term (k Delta)^4: on 8 -> 16 the next term shifts the order
    // by up to ~0.2; 1.7 .. 2.3 brackets second order and rejects first (1) or fourth (4).
    EXPECT_GT(order, 1.7);
    EXPECT_LT(order, 2.3);
  }
}
