// The particle work of one step that the benchmarks time, on a random packing of the spec's box:
// coupling = map volume, interpolate u and phi, drag, spread force; contacts = neighbour search,
// soft sphere, lubrication. Shared by the particle section of bench.cpp and bench_particles.cpp.
// The particles move, so that the Verlet list is searched as often as in a run: each at u_inf (the
// isolated settling speed, about the fastest particle of a base-case run) in a fixed direction,
// turning back every 25 steps so that they stay near their sorted place; a search is also forced
// every SpatialOrder::kInterval steps, as the scene's re-sort does. In the base-case run
// (campaigns/specs/base_case_run.yaml, 40 d/u_inf) the list was searched in 1 of 4.2 steps; here
// 1 of 5 (searches() / updates()).
#pragma once
#include <omp.h>

#include <cmath>
#include <vector>

#include "coupling/coupling.hpp"
#include "particles/contacts.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/packing.hpp"
#include "particles/spatial_order.hpp"
#include "parallel/work_split.hpp"
#include "scenes/lattice_units.hpp"

namespace slurry::bench {

struct ParticleWorkload {
  explicit ParticleWorkload(const LatticeUnits& lu)
      : grid{lu.nx, lu.ny, lu.nz}, liquid_coupling(grid, lu.lambda, 0.9), law{lu.nu, lu.d, 2.65, false},
        ns(lu.neighbour_cutoff, lu.neighbour_skin), contact{lu.contact_stiffness}, lub{lu.nu} {
    p.diameter = lu.d, p.mass = lu.particle_mass;
    p.box[0] = lu.nx, p.box[1] = lu.ny, p.box[2] = lu.nz;
    build_random_packing(p, lu.n_particles, 1);
    SpatialOrder().sort(p);  // the storage order the scene keeps (they move at most 0.5 d from it)
    ux.assign(grid.n(), 1e-3), uy.assign(grid.n(), 0.0), uz.assign(grid.n(), 0.0);
    for (std::size_t k = 0; k < p.size(); ++k) {  // a fixed direction per particle, speed u_inf
      p.ux[k] = 1e-3 * std::sin(double(k)), p.fx[k] = -1e-4;
      const double cz = std::cos(double(3 * k + 1)), s = std::sqrt(1.0 - cz * cz), a = double(7 * k + 2);
      vx.push_back(lu.u_inf * s * std::cos(a)), vy.push_back(lu.u_inf * s * std::sin(a)), vz.push_back(lu.u_inf * cz);
    }
  }
  void coupling() {
    WorkSplit::instance().adapt(omp_get_max_threads());  // as the scene does once per step
    liquid_coupling.map_solids_fraction(p);
    liquid_coupling.interpolate(p, ux, uy, uz);
    liquid_coupling.apply_drag(p, law, 1.0, accel);
    liquid_coupling.spread_drag();
  }
  void contacts() {
    const double sign = (calls / 25) % 2 == 0 ? 1.0 : -1.0;
#pragma omp parallel
    {
      std::int64_t k0, k1;
      my_range(std::int64_t(p.size()), k0, k1);  // each thread its own particles, as the scene's integration
      for (std::int64_t k = k0; k < k1; ++k) {
        p.x[k] = wrap(p.x[k] + sign * vx[k], p.box[0]), p.y[k] = wrap(p.y[k] + sign * vy[k], p.box[1]);
        p.z[k] = wrap(p.z[k] + sign * vz[k], p.box[2]);
      }
    }
    ns.update(p, SpatialOrder::due(calls++));
    contact(p, ns);
    lub(p, ns, 1.0, p.ux, p.uy, p.uz);  // start-of-step velocities = current ones
  }

  LatticeGrid grid;
  Particles p;
  Coupling liquid_coupling;
  std::vector<double> ux, uy, uz;
  DragLaw law;
  double accel[3] = {1e-5, 0, 0};
  std::vector<double> vx, vy, vz;  // particle displacement per step
  std::int64_t calls = 0;
  NeighbourSearch ns;
  SoftSphereContact contact;
  Lubrication lub;
};

}  // namespace slurry::bench
