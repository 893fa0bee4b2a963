// Pair interactions of Sec. 2.5, one functor each (after waLBerla mesa_pd kernels).
#pragma once
#include <cmath>
#include <vector>

#include "particles/neighbour_search.hpp"
#include "particles/particles.hpp"
#include "parallel/work_split.hpp"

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
  // The same forces from the search's pairs, summed per particle over its pairs in pair order (the
  // serial order above): parallel without atomics, the same bytes for any thread count.
  double operator()(Particles& p, const NeighbourSearch& ns) const {
    const std::vector<Pair>& pairs = ns.pairs();
    const int* __restrict start = ns.incident_start().data();
    const int* __restrict inc = ns.incident().data();
    const int N = static_cast<int>(p.size());
    const double d = p.diameter, k = stiffness;
    double max_overlap = 0.0;
#pragma omp parallel reduction(max : max_overlap)
    {
    std::int64_t i0, i1;
    my_range(N, i0, i1);  // the thread's own particles (WorkSplit)
    for (int i = int(i0); i < int(i1); ++i) {
      double fx = p.fx[i], fy = p.fy[i], fz = p.fz[i];
      // Branch-free (whether a listed pair touches is as good as random): a pair apart adds
      // (+-0) * n, which leaves every sum as it was (x + 0 = x, and a sum is -0 only if it starts
      // so, which the forces here never do); -(F n) added is F n subtracted, bit for bit.
      for (int e = start[i]; e < start[i + 1]; ++e) {
        const Pair& c = pairs[inc[e]];
        const double delta = d - c.dist;
        max_overlap = delta > max_overlap ? delta : max_overlap;  // a NaN is skipped, as fmax does
        const double F = (c.j == i ? k : -k) * (delta > 0 ? delta : 0.0);
        fx += F * c.nx, fy += F * c.ny, fz += F * c.nz;
      }
      p.fx[i] = fx, p.fy[i] = fy, p.fz[i] = fz;
    }
    }
    return max_overlap / p.diameter;
  }
};

// Radial lubrication F = -3/8 pi nu rho d^2 du_r (1/s - 10/d) for s < d/10, saturated at s = d/100.
// Integrated exactly pair by pair. The other forces of the step (contacts, drag) changed the
// relative radial velocity from v0 (start of step) to v1; over the step they act as a constant
// acceleration a = v1 - v0, so dv/dt = -gamma v + a with gamma = 2 c / m and
//   v = v0 exp(-gamma dt) + a (1 - exp(-gamma dt)) / gamma.
// Applying the decay to v1 instead (plain splitting) would let a stiff lubrication cancel the
// contact repulsion every step, and loaded contacts would sink into each other.
struct Lubrication {
  double nu, rho = 1.0;
  double coefficient(double s, double d) const {  // c(s) with F = -c du_r
    if (s >= 0.1 * d) return 0.0;
    s = s > 0.01 * d ? s : 0.01 * d;  // std::fmax, inlined (a NaN gap gives 0.01 d either way)
    return 3.0 / 8.0 * M_PI * nu * rho * d * d * (1.0 / s - 10.0 / d);
  }
  // No other forces during the step (start-of-step velocities are the current ones, a = 0): the
  // relative radial velocity decays by exp(-2 c dt / m).
  void operator()(Particles& p, const std::vector<Pair>& pairs, double dt) const {
    (*this)(p, pairs, dt, p.ux, p.uy, p.uz);
  }
  // u0*: particle velocities at the start of the step (before drag and contacts).
  // Serial: pairs are applied one after the other (each sees the velocities the earlier pairs
  // left, Gauss-Seidel), so the result depends on the pair order.
  void operator()(Particles& p, const std::vector<Pair>& pairs, double dt, const std::vector<double>& u0x,
                  const std::vector<double>& u0y, const std::vector<double>& u0z) const {
    for (const Pair& c : pairs) apply(p, c, dt, u0x, u0y, u0z);
  }
  // The search's pairs in a colour order that runs in parallel and gives the same bytes for any
  // thread count: the z layers of the search's cells are grouped into S slabs (S even, at least 2
  // layers each); a slab's pairs touch its own layers and the next slab's first one, so slabs 0, 2,
  // 4, ... share no particle, nor do 1, 3, 5, ... All even slabs are swept (in parallel, each in
  // pair order), then all odd ones. Boxes of fewer than 8 layers (S < 4) or without the half shell:
  // the plain pair order, serial.
  void operator()(Particles& p, const NeighbourSearch& ns, double dt, const std::vector<double>& u0x,
                  const std::vector<double>& u0y, const std::vector<double>& u0z) const {
    const std::vector<Pair>& pairs = ns.pairs();
    const int* act = ns.active_pairs();  // the pairs within the cut-off, in pair order
    const std::vector<std::size_t>& layer = ns.layer_active_start();
    const int L = layer.empty() ? 0 : static_cast<int>(layer.size()) - 1;
    const int S = 2 * (L / 4);
    if (S < 4) {
      for (std::size_t e = 0; e < ns.active_pair_count(); ++e) apply(p, pairs[act[e]], dt, u0x, u0y, u0z);
      return;
    }
#pragma omp parallel
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp for schedule(static)  // the implicit barrier ends the colour
      for (int m = 0; m < S / 2; ++m) {
        const int s = 2 * m + colour;  // slab s: layers [s L / S, (s + 1) L / S)
        const std::size_t e0 = layer[s * L / S], e1 = layer[(s + 1) * L / S];
        for (std::size_t e = e0; e < e1; ++e) apply(p, pairs[act[e]], dt, u0x, u0y, u0z);
      }
    }
  }

 private:
  void apply(Particles& p, const Pair& c, double dt, const std::vector<double>& u0x, const std::vector<double>& u0y,
             const std::vector<double>& u0z) const {
    const double k = coefficient(c.dist - p.diameter, p.diameter);
    if (k == 0.0) return;
    const double v1 = (p.ux[c.j] - p.ux[c.i]) * c.nx + (p.uy[c.j] - p.uy[c.i]) * c.ny +
                      (p.uz[c.j] - p.uz[c.i]) * c.nz;
    const double v0 = (u0x[c.j] - u0x[c.i]) * c.nx + (u0y[c.j] - u0y[c.i]) * c.ny + (u0z[c.j] - u0z[c.i]) * c.nz;
    const double g = 2.0 * k * dt / p.mass, e = std::exp(-g);
    const double v = v0 * e + (v1 - v0) * (1.0 - e) / g;
    const double dv = v - v1;
    p.ux[c.j] += 0.5 * dv * c.nx, p.uy[c.j] += 0.5 * dv * c.ny, p.uz[c.j] += 0.5 * dv * c.nz;
    p.ux[c.i] -= 0.5 * dv * c.nx, p.uy[c.i] -= 0.5 * dv * c.ny, p.uz[c.i] -= 0.5 * dv * c.nz;
  }
};

}  // namespace slurry
