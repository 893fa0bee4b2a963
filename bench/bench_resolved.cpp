#include "bench_resolved.hpp"

#include <chrono>
#include <vector>

#include <fmt/format.h>

#include "bench_stats.hpp"
#include "io/spec.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/periodic_settling.hpp"

namespace slurry::bench {

std::string resolved_json(int reps, bool quick, double roofline_mlups) {
  // quick: d = 8 Delta in 4 x 2 x 2 d (the smoke test's size); else d = 12 Delta in 8 x 4 x 6 d: 72
  // planes make 4 z slabs of the immersed boundary (immersed_boundary.cpp), two per colour, so a
  // second thread has a slab to take (8 x 4 x 4 d made 2, one per colour: one thread did them all)
  const double d = quick ? 8.0 : 12.0, box_d = quick ? 4.0 : 8.0;
  const RunSpec spec = parse_run_spec(
      "scene: periodic_settling\n",
      {"physics.coupling=resolved", "physics.rotation=true", fmt::format("numerics.d_over_dx={}", d),
       fmt::format("suspension.d_over_nx={:.17g}", 1.0 / box_d), "suspension.solids_fraction=0.35",
       fmt::format("suspension.box_shape=[2, 1, {}]", quick ? 1.0 : 1.5)},
      "bench");
  const LatticeUnits lu = derive_lattice_units(spec);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  const int steps = quick ? 2 : 5;
  for (int s = 0; s < 2; ++s) scene.step(false);  // first touch of every array
  std::vector<double> mlups;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int s = 0; s < steps; ++s) scene.step(false);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / steps;
    mlups.push_back(double(lu.n_cells) / sec * 1e-6);
  }
  const Stats m = stats(mlups);
  double total = 0;
  for (double t : scene.timings().seconds) total += t;
  std::string modules;
  for (int k = 0; k < kModules; ++k)
    if (scene.timings().seconds[k] > 0)
      modules += fmt::format("{}\"{}\": {:.3f}", modules.empty() ? "" : ", ", kModuleNames[k], scene.timings().seconds[k] / total);
  return fmt::format(
      "\"resolved\": {{\"d_over_dx\": {}, \"solids_fraction\": {:.4f}, \"cells\": [{}, {}, {}], \"spheres\": {}, "
      "\"markers_per_sphere\": {}, \"mlups\": {}, \"steps_per_second\": {:.4g}, \"fraction_of_roofline\": {:.3f}, "
      "\"share_of_step_by_module\": {{{}}}}}",
      d, lu.solids_fraction, lu.nx, lu.ny, lu.nz, lu.n_particles, lu.markers_per_sphere, json(m),
      m.median * 1e6 / double(lu.n_cells), m.median / roofline_mlups, modules);
}

}  // namespace slurry::bench
