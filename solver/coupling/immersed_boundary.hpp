// Resolved coupling (issue 20): spheres of 8-24 cells on the same lattice, by a direct-forcing
// immersed boundary (Uhlmann 2005, with the multi-direct forcing of Luo et al. 2007 / Breugem 2012).
// Assumes a fully periodic box (the cell indices wrap on every axis).
//
// Each sphere carries N_L Lagrangian markers on a sphere of radius R - r_d (retracted by r_d =
// kRetraction Delta, calibrated below; Breugem 2012 has 0.3), spaced about one cell apart:
// N_L = round(pi/3 (12 R_m^2 + 1)), each standing for a shell volume dV = pi/3 (12 R_m^2 + 1) / N_L
// ~ Delta^3. The regularised delta function is Roma et al.'s (1999) three-point kernel (27 cells
// per marker), the same for interpolation and spreading, so what the markers take from the liquid
// is what it receives.
//
// The step's force field makes the collision's velocity (j + F/2)/rho of Guo's forcing equal the
// rigid-body velocity U + w x r at the markers, with rho = 1 (the lattice's density departs from 1
// by ~Ma^2, 1e-3): each of the forcing iterations interpolates the liquid velocity u* = u_bare +
// b/2 + F/2, adds dF_l = 2 (U_l - u*(X_l)) to the marker's force and spreads dF_l dV to F.
// The liquid exerts on the sphere H = -sum_l F_l dV and the torque -sum_l r_l x F_l dV.
// The iterations go sphere by sphere (block Gauss-Seidel: each sphere's iterations see the force
// its predecessors spread), not sweep by sweep over all spheres (Jacobi, Breugem 2012): the same
// fixed point, and a sphere's ~27 M cells stay in cache over its iterations (1.7x faster at d = 12
// Delta, docs/performance.md "The resolved step"). A lone sphere's force is the same either way.
//
// Sums in a fixed order: spheres go by z slabs of at least d + 4 cells in two colours (even slabs,
// then odd ones: the cells a sphere of one slab reads and writes are disjoint from those of the
// other slabs of its colour), each slab's spheres in storage order on one thread. So any thread
// count gives the same bytes.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "lattice/huge_page_buffer.hpp"
#include "lattice/lattice.hpp"
#include "particles/particles.hpp"

namespace slurry {

// Roma, Peskin & Berger (1999) three-point regularised delta, r in cells (support |r| < 1.5).
inline double roma_delta(double r) {
  r = r < 0 ? -r : r;
  if (r <= 0.5) return (1.0 + std::sqrt(1.0 - 3.0 * r * r)) / 3.0;
  if (r < 1.5) {
    const double s = 1.0 - r;
    return (5.0 - 3.0 * r - std::sqrt(std::max(0.0, 1.0 - 3.0 * s * s))) / 6.0;
  }
  return 0.0;
}

// A marker's 3 x 3 x 3 cells of the kernel above: weights and wrapped offsets along x, y (times
// nx), z (times nx ny). Shared by every marker-based module (the spheres, driven surfaces).
struct RomaStencil { double w[9]; std::int64_t o[9]; };

// The stencil around X (cell i centred at i + 1/2), for X, Y, Z within one grid length of the grid.
inline void roma_stencil(const LatticeGrid& g, double X, double Y, double Z, RomaStencil& s) {
  auto wrap = [](int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); };  // i in [-n, 2n)
  const int i = int(std::floor(X)), j = int(std::floor(Y)), k = int(std::floor(Z));
  const std::int64_t row = g.nx, plane = std::int64_t(g.nx) * g.ny;
  for (int a = 0; a < 3; ++a) {
    s.w[a] = roma_delta(i + a - 1 + 0.5 - X), s.o[a] = wrap(i + a - 1, g.nx);
    s.w[3 + a] = roma_delta(j + a - 1 + 0.5 - Y), s.o[3 + a] = wrap(j + a - 1, g.ny) * row;
    s.w[6 + a] = roma_delta(k + a - 1 + 0.5 - Z), s.o[6 + a] = wrap(k + a - 1, g.nz) * plane;
  }
}

// Visits the stencil's 27 cells, z outermost, as f(cell index, weight).
template <class F>
inline void for_roma_cells(const RomaStencil& s, F&& f) {
  for (int c = 0; c < 3; ++c)
    for (int b = 0; b < 3; ++b) {
      const std::int64_t row = s.o[6 + c] + s.o[3 + b];
      const double wyz = s.w[3 + b] * s.w[6 + c];
      for (int a = 0; a < 3; ++a) f(row + s.o[a], s.w[a] * wyz);
    }
}

class ImmersedBoundary {
 public:
  // r_d / Delta: the hydrodynamic-radius calibration, the same for every run. Breugem (2012) retracts
  // by 0.3 Delta; here that leaves the Stokes drag of a simple-cubic array 6.6% above Zick & Homsy
  // (1982) at phi = 0.125, d = 12.4 Delta (K = 4.575 for 4.292). 0.42 Delta, fitted at that point,
  // gives +0.1% there and, unfitted, +0.6% at phi = 0.216, d = 11.9 Delta; +3.7/+5.0% at d ~ 8 and
  // -1.1/-1.3% at d ~ 16 (tests/validation_resolved.cpp, docs/method.md "Resolved coupling").
  static constexpr double kRetraction = 0.42;
  // Forcing iterations: the drag grows with them as the no-slip condition converges (simple-cubic
  // array, phi = 0.125, d = 12.4 Delta: K = 3.81 / 4.20 / 4.29 after 1 / 2 / 3); the retraction above
  // is fitted with 3, which costs 3 interpolations and spreadings per marker and step.
  static constexpr int kForcingIterations = 3;
  ImmersedBoundary(LatticeGrid grid, double d);
  // N_L of a sphere of diameter d cells (slurry info, the memory estimate).
  static int markers_for(double d) { return std::max(1, int(std::lround(shell_volume(d)))); }
  static double shell_volume(double d) {  // a shell one cell thick around the marker sphere, Delta^3
    const double rm = 0.5 * d - kRetraction;
    return M_PI / 3.0 * (12.0 * rm * rm + 1.0);
  }

  int markers_per_sphere() const { return int(ux_.size()); }
  double marker_volume() const { return dv_; }
  double marker_radius() const { return rm_; }

  // The step's force field (force_x() ...) for the spheres p at their positions, given the bare
  // liquid velocity (j/rho at the start of the step) and the uniform body force
  // b of the step. Implicit in the spheres' velocities: each iteration's force increment also changes
  // the sphere's velocity and angular velocity by -sum dF dV / mass and the torque / inertia (the
  // impulse the liquid takes, the sphere loses), so that at the end the markers move with the liquid
  // they hold. An explicit force (forces computed at the old velocity) diverges in two steps at tau ~
  // 4 (Re_inf 0.05), where one step's forcing moves more liquid than the sphere's excess mass.
  // inv_mass = 0: the sphere's velocity is held (a fixed or driven sphere). p.w* are left alone when
  // empty (no rotation). Sets the force and torque of the step on each sphere.
  void force(Particles& p, const std::vector<double>& ux, const std::vector<double>& uy, const std::vector<double>& uz,
             const double body[3], double inv_mass, double inv_inertia);
  const double* force_x() const { return fx_.data(); }
  const double* force_y() const { return fy_.data(); }
  const double* force_z() const { return fz_.data(); }
  // Per sphere, of the last force(): force and torque the liquid exerts on it (lattice units).
  std::vector<double> hx, hy, hz, tx, ty, tz;

  // Liquid volume fraction per cell, 1 - sum of the spheres' solid fraction clamp(R + 1/2 - r, 0, 1)
  // (r the distance of the cell centre), each sphere's cells scaled to sum to its volume exactly.
  void liquid_fraction(const Particles& p, std::vector<double>& out) const;

  std::size_t cell_bytes() const;
  std::size_t particle_bytes() const;

 private:
  struct Arrays { const double *x, *y, *z; };  // u_bare on every cell
  void force_slab(int slab, Particles& p, const Arrays& u, const double body[3], double inv_mass, double inv_inertia);
  LatticeGrid grid_;
  double d_, rm_, dv_;
  std::vector<double> ux_, uy_, uz_;  // unit marker directions (Fibonacci sphere)
  CellField fx_, fy_, fz_;  // force field of the step (on cache lines: the lattice reads it)
  int slabs_ = 1;
  std::vector<int> slab_start_, slab_members_, slab_of_;  // spheres per slab (counting sort, storage order)
};

}  // namespace slurry
