// The resolved step in `slurry bench` (issue 20): the immersed-boundary scene at phi = 0.35,
// d = 12 Delta (the resolved base case's resolution, in a box of 8 x 4 x 6 d: four z slabs of the boundary), its MLUPS and the
// fraction of the same run's roofline probe. Returns JSON members, as bench_particles.hpp.
#pragma once
#include <string>

namespace slurry::bench {

// "resolved": cells, spheres, markers, steps per second, MLUPS (min/median/max over reps), the
// fraction of roofline_mlups (the probe of this thread count) and the seconds per step by module.
std::string resolved_json(int reps, bool quick, double roofline_mlups);

}  // namespace slurry::bench
