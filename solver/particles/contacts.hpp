// Pair interactions of Sec. 2.5, one functor each (after waLBerla mesa_pd kernels).
#pragma once
#include <cmath>
#include <vector>

#include "particles/neighbour_search.hpp"
#include "particles/particles.hpp"

namespace slurry {

// Linear soft-sphere repulsion F = k delta along the line of centres, k = pi^2 m / t_c^2.
// Adds to p.fx/fy/fz; returns the largest overlap / d.
struct SoftSphereContact {
  double stiffness;
  double operator()(Particles& p, const std::vector<Pair>& pairs) const {
    double max_overlap = 0.0;
    for (const Pair& c : pairs) {
      const double delta = p.diameter - c.dist;
      if (delta <= 0) continue;
      max_overlap = std::fmax(max_overlap, delta);
      const double F = stiffness * delta;  // repulsive: pushes j along +n, i along -n
      p.fx[c.j] += F * c.nx, p.fy[c.j] += F * c.ny, p.fz[c.j] += F * c.nz;
      p.fx[c.i] -= F * c.nx, p.fy[c.i] -= F * c.ny, p.fz[c.i] -= F * c.nz;
    }
    return max_overlap / p.diameter;
  }
};

// Radial lubrication F = -3/8 pi nu rho d^2 du_r (1/s - 10/d) for s < d/10, saturated at s = d/100.
// Integrated exactly pair by pair: the relative radial velocity decays by exp(-2 c dt / m).
struct Lubrication {
  double nu, rho = 1.0;
  double coefficient(double s, double d) const {  // c(s) with F = -c du_r
    if (s >= 0.1 * d) return 0.0;
    s = std::fmax(s, 0.01 * d);
    return 3.0 / 8.0 * M_PI * nu * rho * d * d * (1.0 / s - 10.0 / d);
  }
  void operator()(Particles& p, const std::vector<Pair>& pairs, double dt) const {
    for (const Pair& c : pairs) {
      const double k = coefficient(c.dist - p.diameter, p.diameter);
      if (k == 0.0) continue;
      const double vr = (p.ux[c.j] - p.ux[c.i]) * c.nx + (p.uy[c.j] - p.uy[c.i]) * c.ny +
                        (p.uz[c.j] - p.uz[c.i]) * c.nz;
      const double dv = vr * (std::exp(-2.0 * k * dt / p.mass) - 1.0);  // change of vr
      p.ux[c.j] += 0.5 * dv * c.nx, p.uy[c.j] += 0.5 * dv * c.ny, p.uz[c.j] += 0.5 * dv * c.nz;
      p.ux[c.i] -= 0.5 * dv * c.nx, p.uy[c.i] -= 0.5 * dv * c.ny, p.uz[c.i] -= 0.5 * dv * c.nz;
    }
  }
};

}  // namespace slurry
