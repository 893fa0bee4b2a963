// The particle half of `slurry bench` (issue 4): particle rates in a larger box, the scaling table
// against the cost model, and the memory count per cell and per particle. Each function returns
// JSON members ("key": value, comma-separated, no enclosing braces) for the thread count in effect.
#pragma once
#include <string>

#include "cost_rates.hpp"

namespace slurry::bench {

// The dry-run cost model of `campaign submit --dry-run` (pipeline/manager.cpp, Manager::predict):
// seconds per step = cells * per_cell + particles * (per_particle + per_stencil_cell * W^3), with
// W = floor(2 lambda / Delta) + 2 (W = 0 for uniform mapping), with the rates it uses
// (schemas/cost_rates.hpp); `slurry bench --scaling` fits them anew (1 thread) and prints both.
struct CostModel {
  double per_cell = cost_rates::kPerCell;                 // s per cell update
  double per_particle = cost_rates::kPerParticle;         // s per particle
  double per_stencil_cell = cost_rates::kPerStencilCell;  // s per particle and stencil cell
  double seconds_per_step(double cells, double particles, double stencil_cells) const {
    return cells * per_cell + particles * (per_particle + per_stencil_cell * stencil_cells);
  }
};

// "particles_large_box": coupling and contact updates per second at d = Delta, lambda = 1.5 d in the
// base-case box and in one 8 times larger (twice each side: 48 x 24 x 24 cells, 18480 particles).
std::string particles_large_box_json(int reps, bool quick);
// "scaling": time per step of the full base-case scene against cells (fixed particles, uniform
// mapping), particles (fixed cells, solids fraction varied) and lambda/d, each row with the cost
// model's prediction for this thread count (cost_rates::thread_cost_factor, as the dry run) and the
// measured/predicted ratio; also the model fitted to these rows. The readable table goes to stderr.
std::string scaling_json(int reps, bool quick, int threads);
// "memory": bytes per cell and per particle of the arrays the base-case scene allocates (counted
// from the containers), and whether the paper's lab-scale tank fits in 24 GiB.
std::string memory_json();

}  // namespace slurry::bench
