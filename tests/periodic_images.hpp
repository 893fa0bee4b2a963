// The periodic box factor of one settling sphere at finite Reynolds number, from the Oseen equations:
// the far field of a sphere is the Oseenlet whatever its Reynolds number, so the velocity its periodic
// images induce at it is the regular part of the periodic Oseen Green's function, with the mean flow
// held (the k = 0 mode left out, as the liquid body force does in the settling box). In Stokes flow
// (kappa = 0) this is Hasimoto's (1959) sum; at Re_inf ~ 1 the wake of the image straight upstream
// (the box is periodic along gravity) carries liquid along with the sphere and screens the backflow,
// which Hasimoto's series does not know.
//
// R_xx = lim_{sigma -> 0} [(1/V) sum_{k != 0} g(k) e^{-k^2 sigma^2} - int g(k) e^{-k^2 sigma^2} d^3k/(2 pi)^3]
// with g(k) = Re[(1 - k_x^2/k^2) / (mu k^2 + i rho U k_x)] (mu = 1, kappa = U/nu in 1/length). The
// free-space integral in closed form along k, by the midpoint rule over the direction cosine; the
// limit by Richardson extrapolation in sigma^2 from sigma = 0.05 and 0.035 L_y (the regularised
// difference is smooth at the origin: its error is O(sigma^2)).
#pragma once
#include <cmath>

namespace slurry::test {

inline double periodic_oseen_regular_xx_at(double Lx, double Ly, double Lz, double kappa, double sigma) {
  const double kmax = 6.0 / sigma;  // e^{-36}: the terms left out are below round-off
  const int nx = int(std::ceil(kmax * Lx / (2 * M_PI))), ny = int(std::ceil(kmax * Ly / (2 * M_PI))),
            nz = int(std::ceil(kmax * Lz / (2 * M_PI)));
  double s = 0;
  for (int i = -nx; i <= nx; ++i)
    for (int j = -ny; j <= ny; ++j)
      for (int k = -nz; k <= nz; ++k) {
        if (i == 0 && j == 0 && k == 0) continue;
        const double kx = 2 * M_PI * i / Lx, ky = 2 * M_PI * j / Ly, kz = 2 * M_PI * k / Lz, k2 = kx * kx + ky * ky + kz * kz;
        s += (1 - kx * kx / k2) * k2 / (k2 * k2 + kappa * kappa * kx * kx) * std::exp(-k2 * sigma * sigma);
      }
  s /= Lx * Ly * Lz;
  // (1 / 4 pi^2) int_-1^1 (1 - c^2) [sqrt(pi) / (2 sigma) - (pi b / 2) e^{b^2 sigma^2} erfc(b sigma)] dc, b = kappa |c|
  const int n = 4000;
  double free = 0;
  for (int q = 0; q < n; ++q) {
    const double c = -1 + (q + 0.5) * 2.0 / n, b = kappa * std::fabs(c);
    const double along_k = std::sqrt(M_PI) / (2 * sigma) -
                           (b == 0 ? 0.0 : 0.5 * M_PI * b * std::exp(b * b * sigma * sigma) * std::erfc(b * sigma));
    free += (1 - c * c) * along_k * (2.0 / n);
  }
  return s - free / (4 * M_PI * M_PI);
}

// S = 8 pi mu R_xx of an Lx x Ly x Lz cell (lengths in any unit, kappa in its inverse): the sphere of
// radius a settles at U/U_0 = 1 + (3/4) a S C in the cell, U_0 its speed alone, C = F / (6 pi mu a
// U) its drag factor (Schiller-Naumann 1 + 0.15 Re^0.687): the images add R_xx F to the liquid at
// it. Stokes limit: -3.78306 / L for a cube (Hasimoto's 1 - 2.8373 a / L).
inline double periodic_oseen_s(double Lx, double Ly, double Lz, double kappa) {
  const double s1 = 0.05 * Ly, s2 = 0.035 * Ly;
  const double r1 = periodic_oseen_regular_xx_at(Lx, Ly, Lz, kappa, s1), r2 = periodic_oseen_regular_xx_at(Lx, Ly, Lz, kappa, s2);
  return 8 * M_PI * (r2 * s1 * s1 - r1 * s2 * s2) / (s1 * s1 - s2 * s2);
}

// The box factor U / U_0 of a sphere of diameter d settling at Re_inf = U_0 d / nu alone, in a cell of
// Lx x Ly x Lz diameters (gravity along x), with Schiller-Naumann's drag factor.
inline double oseen_box_factor(double Lx, double Ly, double Lz, double re_inf) {
  const double c = 1 + 0.15 * std::pow(re_inf, 0.687);
  return 1 + 0.75 * 0.5 * c * periodic_oseen_s(Lx, Ly, Lz, re_inf);
}

}  // namespace slurry::test
