// A rigid surface whose motion is prescribed, held in the liquid by direct forcing (issue 23: the
// impeller and its shaft; the cylinders of the circular-Couette test). The surface is a cloud of
// Lagrangian markers fixed in its body frame, each standing for a volume dV (its share of the
// surface area times one cell); it turns about an axis parallel to x, y or z through `origin` at the
// angle and rate the scene sets. The forcing is the resolved spheres' (immersed_boundary.hpp): Roma
// et al.'s three-point kernel for interpolation and spreading, and per iteration each marker adds
// dF = 2 (U - u*(X)) to its force, with u* = u_bare + (b + F)/2 the collision's velocity (rho = 1)
// and U = Omega x (X - origin). The markers go one after another in their stored order (Gauss-Seidel:
// each sees what its predecessors spread), serially: a fixed order, the same bytes for any thread
// count, and a few thousand markers cost little beside the lattice.
//
// The kernel's spread makes a surface act ~0.35 cells thicker on each side (circular Couette:
// tests/validation_driven_surface.cpp). A surface with liquid on one side only (a cylinder, the
// shaft) is therefore placed ImmersedBoundary::kRetraction = 0.42 cells into its solid side, the
// spheres' calibration: the torque is then within 3% at a radius of 6 cells, 1% at 24; a thin
// plate with liquid on both sides (a blade) acts ~0.7 cells thick, which the scene must state.
//
// Assumes: the kernel's 3 x 3 x 3 cells around every marker are liquid cells (not a wall's solid
// plane) and the cell indices wrap on every axis (what the periodic box and a walled box have).
#pragma once
#include <cstdint>
#include <vector>

#include "coupling/immersed_boundary.hpp"  // RomaStencil
#include "lattice/lattice.hpp"

namespace slurry {

struct SurfaceMarkers {
  std::vector<double> x, y, z;  // body frame, relative to the axis origin, at angle 0 (cells)
  std::vector<double> dv;       // volume each marker stands for (cells^3)
  std::size_t size() const { return x.size(); }
  void add(double px, double py, double pz, double v) { x.push_back(px), y.push_back(py), z.push_back(pz), dv.push_back(v); }
};

// A circle of radius r about the z axis, in every z plane of the grid (cell centres z = k + 1/2):
// round(2 pi r) markers per plane, each standing for its arc length times one cell.
SurfaceMarkers cylinder_markers(double r, int nz);

class DrivenSurface {
 public:
  // axis: 0, 1, 2 (x, y, z); origin in cells (cell i's centre at i + 1/2).
  DrivenSurface(LatticeGrid grid, SurfaceMarkers body, const double origin[3], int axis, int iterations);
  void set_motion(double angle, double omega) { angle_ = angle, omega_ = omega, placed_ = false; }
  double angle() const { return angle_; }
  double omega() const { return omega_; }
  int iterations() const { return iterations_; }
  const SurfaceMarkers& markers() const { return body_; }

  // Adds the surface's forcing to the step's force field f (in and out: what other modules put there
  // is part of the velocity the markers see), given the bare velocity u and the body force b.
  void force(const double* ux, const double* uy, const double* uz, const double body[3], double* fx, double* fy,
             double* fz);
  // The cells force() reads and writes at the current motion (27 a marker, repeats included),
  // appended to `cells`: where the bare velocity is needed and where the forcing lands.
  void stencil_cells(std::vector<std::int64_t>& cells);
  // Of the last force(): the force and the torque about the axis that drive the surface, i.e. what
  // it exerts on the liquid (the liquid exerts the opposite on it), lattice units.
  double drive_force[3] = {0, 0, 0};
  double drive_torque = 0;
  std::size_t bytes() const {
    return (body_.x.capacity() * 4 + fl_.capacity() + r_.capacity() + u_.capacity()) * sizeof(double) +
           st_.capacity() * sizeof(RomaStencil);
  }

 private:
  LatticeGrid grid_;
  SurfaceMarkers body_;
  double origin_[3];
  int axis_, iterations_;
  double angle_ = 0, omega_ = 0;
  std::vector<double> fl_;       // per marker and component: its force of the last force() (diagnostics)
  std::vector<double> r_, u_;    // per marker and component: position about the axis, velocity (scratch)
  std::vector<RomaStencil> st_;  // per marker: its kernel cells (scratch)
  bool placed_ = false;          // r_, u_ and st_ are those of the current motion
  void place();                  // sets them, once per motion (stencil_cells and force share them)
};

}  // namespace slurry
