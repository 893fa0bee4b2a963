#include "coupling/driven_surface.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>


namespace slurry {

SurfaceMarkers cylinder_markers(double r, int nz) {
  SurfaceMarkers m;
  const int n = std::max(3, int(std::lround(2.0 * M_PI * r)));
  const double dv = 2.0 * M_PI * r / n;  // arc length x one cell x one cell
  for (int k = 0; k < nz; ++k)
    for (int l = 0; l < n; ++l) {
      const double a = 2.0 * M_PI * (l + 0.5 * (k % 2)) / n;  // planes staggered by half a spacing
      m.add(r * std::cos(a), r * std::sin(a), k + 0.5, dv);
    }
  return m;
}

DrivenSurface::DrivenSurface(LatticeGrid grid, SurfaceMarkers body, const double origin[3], int axis, int iterations)
    : grid_(grid), body_(std::move(body)), axis_(axis), iterations_(iterations) {
  if (axis < 0 || axis > 2) throw std::invalid_argument("driven surface: axis " + std::to_string(axis) + " (allowed: 0, 1, 2)");
  if (iterations < 1 || iterations > 20)
    throw std::invalid_argument("driven surface: forcing iterations " + std::to_string(iterations) + " (allowed: 1-20)");
  for (int a = 0; a < 3; ++a) origin_[a] = origin[a];
  fl_.assign(3 * body_.size(), 0.0);
}

void DrivenSurface::place() {
  if (placed_) return;
  placed_ = true;
  const int a1 = (axis_ + 1) % 3, a2 = (axis_ + 2) % 3;
  const double c = std::cos(angle_), s = std::sin(angle_);
  const std::size_t L = body_.size();
  // Per marker: its position about the axis, its velocity Omega x r and its stencil (fixed over the
  // step's iterations; scratch kept between steps).
  st_.resize(L), r_.resize(3 * L), u_.resize(3 * L);
  for (std::size_t l = 0; l < L; ++l) {
    const double rb[3] = {body_.x[l], body_.y[l], body_.z[l]};
    double* r = &r_[3 * l];
    double* u = &u_[3 * l];
    r[axis_] = rb[axis_];
    r[a1] = c * rb[a1] - s * rb[a2];
    r[a2] = s * rb[a1] + c * rb[a2];
    u[axis_] = 0.0, u[a1] = -omega_ * r[a2], u[a2] = omega_ * r[a1];
    roma_stencil(grid_, origin_[0] + r[0], origin_[1] + r[1], origin_[2] + r[2], st_[l]);
  }
}

void DrivenSurface::stencil_cells(std::vector<std::int64_t>& cells) {
  place();
  for (const RomaStencil& st : st_) for_roma_cells(st, [&](std::int64_t i, double) { cells.push_back(i); });
}

void DrivenSurface::force(const double* ux, const double* uy, const double* uz, const double b[3], double* fx,
                          double* fy, double* fz) {
  const int a1 = (axis_ + 1) % 3, a2 = (axis_ + 2) % 3;
  const std::size_t L = body_.size();
  place();
  std::fill(fl_.begin(), fl_.end(), 0.0);
  for (int it = 0; it < iterations_; ++it)
    for (std::size_t l = 0; l < L; ++l) {
      double v[3] = {0, 0, 0};  // u*(X): bare velocity plus half the step's force so far
      for_roma_cells(st_[l], [&](std::int64_t i, double w) {
        v[0] += w * (ux[i] + 0.5 * (b[0] + fx[i]));
        v[1] += w * (uy[i] + 0.5 * (b[1] + fy[i]));
        v[2] += w * (uz[i] + 0.5 * (b[2] + fz[i]));
      });
      double dF[3];
      for (int a = 0; a < 3; ++a) dF[a] = 2.0 * (u_[3 * l + a] - v[a]), fl_[3 * l + a] += dF[a];
      const double dv = body_.dv[l];
      for_roma_cells(st_[l], [&](std::int64_t i, double w) {
        const double k = w * dv;
        fx[i] += k * dF[0], fy[i] += k * dF[1], fz[i] += k * dF[2];
      });
    }
  drive_force[0] = drive_force[1] = drive_force[2] = 0.0, drive_torque = 0.0;
  for (std::size_t l = 0; l < L; ++l) {
    const double dv = body_.dv[l];
    const double* F = &fl_[3 * l];
    for (int a = 0; a < 3; ++a) drive_force[a] += F[a] * dv;
    drive_torque += (r_[3 * l + a1] * F[a2] - r_[3 * l + a2] * F[a1]) * dv;  // (r x F) along the axis
  }
}

}  // namespace slurry
