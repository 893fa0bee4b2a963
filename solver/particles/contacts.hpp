// Pair interactions of Sec. 2.5, one functor each (after waLBerla mesa_pd kernels).
#pragma once
#include <cmath>
#include <vector>

#include "particles/lubrication.hpp"  // the other pair interaction of Sec. 2.5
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

}  // namespace slurry
