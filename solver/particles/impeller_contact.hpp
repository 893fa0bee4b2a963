// Soft-sphere contact of the particles with the impeller of the tank (issue 23): its blades, flat
// plates of the pitched-blade geometry (scenes/stirred_tank.hpp), and its shaft, a cylinder on the
// axis. The markers of the driven surface move the liquid only; without this a particle would pass
// through a blade. F = k delta along the line from the nearest point of the surface to the centre,
// delta = d/2 + t/2 - distance: a blade acts t = 0.7 cells thick (the markers' kernel spread,
// coupling/driven_surface.hpp), the hub and shaft a cylinder closed at both ends. One functor, per particle (no pairs: no order);
// reflect_approach resolves what the soft contact cannot stop within a step (impacts at the blade's speed).
#pragma once
#include <cmath>

#include "particles/particles.hpp"

namespace slurry {

struct ImpellerContact {
  double centre[3];        // on the axis, at the blades' mid height (cells)
  int blades = 4;
  double pitch = M_PI / 4;  // of the chord to the vertical (the markers' tz = cos(pitch) s)
  double hub_radius = 0, tip_radius = 0, chord = 0;  // the plate spans r in [hub, tip], s in [-chord/2, chord/2]
  double half_thickness = 0.35;
  double shaft_radius = 0, shaft_top = 0;  // hub and shaft: radius, top face above the centre (the tank: the lid)
  double stiffness = 0;
  double hub_bottom = 0;                    // the hub's bottom face relative to the centre (the blades' lowest point, < 0)
  // Adds to p.f* at the impeller's angle (radians about +z); returns the largest overlap / d. torque (if
  // given) gets the torque about the axis the impeller exerts on the particles, sum (r x F)_z, the
  // drive torque's convention (what the impeller puts into the particles besides the liquid).
  double operator()(Particles& p, double angle, double* torque = nullptr) const {
    double max_overlap = 0.0, t = 0.0;
    for_each_contact(p, angle, [&](std::size_t i, double delta, const double n[3], int) {
      const double fx = stiffness * delta * n[0], fy = stiffness * delta * n[1];
      p.fx[i] += fx, p.fy[i] += fy, p.fz[i] += stiffness * delta * n[2];
      t += (p.x[i] - centre[0]) * fy - (p.y[i] - centre[1]) * fx;
      max_overlap = std::fmax(max_overlap, delta);
    });
    if (torque) *torque = t;
    return max_overlap / p.diameter;
  }

  // The impact: a soft contact struck at the blade's speed (v_tip ~ 0.1 lattice units) sinks v t_c / pi
  // into it (0.32 d at t_c = 10 steps, d = Delta). After the step's velocity update, a particle in
  // contact that still approaches the surface (moving at omega x r) has its normal relative velocity
  // reversed and scaled by kRestitution, so it sinks at most one step's approach. Adds the impulses'
  // torque about the axis, sum m (r x dv)_z, to torque (if given).
  static constexpr double kRestitution = 0.5;  // wet impact at St ~ 30 (Joseph et al. 2001: e / e_dry ~ 0.5)
  void reflect_approach(Particles& p, double angle, double omega, double* torque = nullptr) const {
    double t = 0.0;
    for_each_contact(p, angle, [&](std::size_t i, double, const double n[3], int) {
      const double rx = p.x[i] - centre[0], ry = p.y[i] - centre[1];
      const double vn = (p.ux[i] + omega * ry) * n[0] + (p.uy[i] - omega * rx) * n[1] + p.uz[i] * n[2];  // v - omega x r
      if (vn >= 0) return;
      const double dv = -(1.0 + kRestitution) * vn;
      p.ux[i] += dv * n[0], p.uy[i] += dv * n[1], p.uz[i] += dv * n[2];
      t += p.mass * dv * (rx * n[1] - ry * n[0]);
    });
    if (torque) *torque += t;
  }

  // f(particle, overlap, unit normal from the surface to the centre, part) for each blade and the
  // hub/shaft the particle touches at the impeller's angle; part is the blade's index, or `blades`
  // for the hub and shaft. The overlap is d/2 (+ t/2) less the signed distance to that part, so it
  // grows continuously from 0 wherever a particle comes in (an open end of the cylinder let
  // particles in at once by up to d/2 + r_s: the hub's bottom once, the shaft's top in the paper's tank).
  template <class F> void for_each_contact(const Particles& p, double angle, F&& f) const {
    const double ca = std::cos(angle), sa = std::sin(angle), cp = std::cos(pitch), sp = std::sin(pitch);
    // the plates' corners lie off the axis by sqrt(r_tip^2 + (chord/2 sin pitch)^2), past the tip radius
    const double a = 0.5 * p.diameter, reach = std::hypot(tip_radius, 0.5 * chord * sp) + a + half_thickness;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double rx = p.x[i] - centre[0], ry = p.y[i] - centre[1], rz = p.z[i] - centre[2];
      const double rho2 = rx * rx + ry * ry;
      if (rho2 > reach * reach) continue;
      // the hub and shaft: a solid cylinder of the shaft's radius from the blades' lowest point up to
      // the shaft's top; the push is along the line from its nearest surface point (radial on the
      // side, along the axis past an end face, along the edge between), and from inside the nearer face's
      const double rho = std::sqrt(rho2), zb = hub_bottom;
      if (rz < shaft_top + a && rz > zb - a && rho < shaft_radius + a) {
        const bool above = rz - shaft_top > zb - rz;  // the nearer end face: the top's side of the mid height
        const double dz = above ? rz - shaft_top : zb - rz, sz = above ? 1.0 : -1.0;  // dz > 0: past that face
        double dr = rho - shaft_radius, nr = 0, nz = 0, dist;
        if (dr <= 0 && dz <= 0) {  // the centre inside: out through the nearer face
          if (-dr < -dz) dist = dr, nr = 1; else dist = dz, nz = sz;
        } else if (dz <= 0) {
          dist = dr, nr = 1;
        } else if (dr <= 0) {
          dist = dz, nz = sz;
        } else {
          dist = std::sqrt(dr * dr + dz * dz), nr = dr / dist, nz = sz * dz / dist;
        }
        const double delta = a - dist;
        if (delta > 0) {
          const double ex = rho > 1e-12 ? rx / rho : 1.0, ey = rho > 1e-12 ? ry / rho : 0.0;
          const double n[3] = {nr * ex, nr * ey, nz};
          f(i, delta, n, blades);
        }
      }
      if (std::abs(rz) <= 0.5 * chord + a + half_thickness) {
        const double bx = ca * rx + sa * ry, by = -sa * rx + ca * ry;  // the body frame (angle 0)
        for (int k = 0; k < blades; ++k) {
          const double phi = 2.0 * M_PI * k / blades, er[2] = {std::cos(phi), std::sin(phi)};
          const double et[2] = {-er[1], er[0]};
          const double r = bx * er[0] + by * er[1], th = bx * et[0] + by * et[1];
          const double s = sp * th + cp * rz, n = cp * th - sp * rz;  // along the chord, along the normal
          const double dr = r - std::fmin(std::fmax(r, hub_radius), tip_radius);
          const double ds = s - std::fmin(std::fmax(s, -0.5 * chord), 0.5 * chord);
          const double dist = std::sqrt(dr * dr + ds * ds + n * n);
          const double delta = a + half_thickness - dist;
          if (delta <= 0) continue;
          // unit vector from the plate to the centre (through the plate's normal at its face)
          double ur = dr, us = ds, un = n;
          if (dist > 1e-12) ur /= dist, us /= dist, un /= dist;
          else ur = us = 0.0, un = 1.0;
          const double vt = us * sp + un * cp, vz = us * cp - un * sp;  // back to (e_r, e_theta, z)
          const double vx = ur * er[0] + vt * et[0], vy = ur * er[1] + vt * et[1];
          const double nw[3] = {ca * vx - sa * vy, sa * vx + ca * vy, vz};
          f(i, delta, nw, k);
        }
      }
    }
  }
};

}  // namespace slurry
