#include "bench_particles.hpp"
#include "bench_stats.hpp"
#include "particle_workload.hpp"

#include <omp.h>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "coupling/coupling.hpp"
#include "io/spec.hpp"
#include "particles/contacts.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/packing.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/periodic_settling.hpp"

namespace slurry::bench {
namespace {

using Clock = std::chrono::steady_clock;
// CPU time of the process (all threads): what `campaign` records as core-seconds, and on a machine
// shared with other work a steadier measure than wall time (time spent descheduled is not counted).
double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
RunSpec spec_with(const std::vector<std::string>& sets) { return parse_run_spec("scene: periodic_settling\n", sets, "bench"); }
std::string num(double x) { return std::isfinite(x) ? fmt::format("{:.4g}", x) : "null"; }  // a quick run cannot fit
int stencil_width(double lambda) { return std::isinf(lambda) ? 0 : static_cast<int>(std::floor(2 * lambda)) + 2; }

struct Rates { std::int64_t cells, particles; Stats coupling, contacts, combined, cpu_coupling, cpu_contacts, cpu_combined; };

// Particle updates per second (the same work as bench.cpp's particle section) at d = Delta,
// lambda = 1.5 d, in a box `factor` times the base case's per side.
Rates particle_rates(int factor, int reps, int steps) {
  const RunSpec spec = spec_with({"numerics.d_over_dx=1", "numerics.lambda_over_d=1.5",
                                  fmt::format("suspension.d_over_nx={}", 1.0 / (24.0 * factor))});
  const LatticeUnits lu = derive_lattice_units(spec);
  ParticleWorkload w(lu);
  const auto& g = w.grid;
  const auto& p = w.p;
  auto coupling = [&] { w.coupling(); };
  auto contacts = [&] { w.contacts(); };
  // interleaved samples: a burst of load hits both alike
  std::vector<double> tc, tn, tb, cc, cn, cb;
  coupling(), contacts();
  for (int r = 0; r < reps; ++r) {
    auto t0 = Clock::now();
    const double c0 = cpu_now();
    for (int s = 0; s < steps; ++s) coupling();
    auto t1 = Clock::now();
    const double c1 = cpu_now();
    for (int s = 0; s < steps; ++s) contacts();
    auto t2 = Clock::now();
    const double c2 = cpu_now();
    const double a = std::chrono::duration<double>(t1 - t0).count() / steps;
    const double b = std::chrono::duration<double>(t2 - t1).count() / steps;
    const double N = double(p.size());
    tc.push_back(N / a), tn.push_back(N / b), tb.push_back(N / (a + b));
    // per core-second: updates per second of CPU time over all threads
    cc.push_back(N * steps / (c1 - c0)), cn.push_back(N * steps / (c2 - c1)), cb.push_back(N * steps / (c2 - c0));
  }
  return {g.n(), std::int64_t(p.size()), stats(tc), stats(tn), stats(tb), stats(cc), stats(cn), stats(cb)};
}

struct Row {
  std::string axis;
  double value;
  std::int64_t cells, particles;
  int stencil;  // W^3, 0 for uniform mapping
  Stats seconds;      // wall
  Stats cpu_seconds;  // CPU time of all threads (core-seconds) per step
  double model = 0, fit = 0;
};

Row scene_row(const std::string& axis, double value, const std::vector<std::string>& sets, int reps, int steps) {
  const RunSpec spec = spec_with(sets);
  const LatticeUnits lu = derive_lattice_units(spec);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  for (int s = 0; s < 100; ++s) scene.step_as_scheduled();  // leave the start (particles at rest, no contacts yet)
  const int W = stencil_width(lu.lambda);
  std::vector<double> wall, cpu;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    const double c0 = cpu_now();
    for (int s = 0; s < steps; ++s) scene.step_as_scheduled();
    cpu.push_back((cpu_now() - c0) / steps);
    wall.push_back(std::chrono::duration<double>(Clock::now() - t0).count() / steps);
  }
  return {axis, value, lu.n_cells, lu.n_particles, W * W * W, stats(wall), stats(cpu)};
}

// Least squares for t = a cells + b N + c N W^3 on relative errors (each row divided by its t).
CostModel fit_model(const std::vector<Row>& rows) {
  double A[3][3] = {}, r[3] = {};
  for (const Row& w : rows) {
    const double t = w.cpu_seconds.median, x[3] = {double(w.cells) / t, double(w.particles) / t,
                                               double(w.particles) * w.stencil / t};
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) A[i][j] += x[i] * x[j];
      r[i] += x[i];
    }
  }
  // Gaussian elimination, 3 x 3
  for (int i = 0; i < 3; ++i)
    for (int k = i + 1; k < 3; ++k) {
      const double f = A[k][i] / A[i][i];
      for (int j = i; j < 3; ++j) A[k][j] -= f * A[i][j];
      r[k] -= f * r[i];
    }
  double s[3];
  for (int i = 2; i >= 0; --i) {
    double v = r[i];
    for (int j = i + 1; j < 3; ++j) v -= A[i][j] * s[j];
    s[i] = v / A[i][i];
  }
  CostModel m;
  m.per_cell = s[0], m.per_particle = s[1], m.per_stencil_cell = s[2];
  return m;
}

}  // namespace

std::string particles_large_box_json(int reps, bool quick) {
  std::string out = "\"particles_large_box\": [";
  for (int factor : {1, 2}) {
    if (quick && factor > 1) break;
    spdlog::info("bench: {} thread(s): particles, box x{} per side", omp_get_max_threads(), factor);
    const Rates r = particle_rates(factor, reps, quick ? 2 : std::max(2, 20 / (factor * factor * factor)));
    out += fmt::format("{}\n    {{\"box_factor\": {}, \"cells\": {}, \"particles\": {}, \"coupling_updates_per_s\": {}, "
                       "\"contacts_updates_per_s\": {}, \"updates_per_s\": {}, \"updates_per_core_s\": {}, "
                       "\"coupling_updates_per_core_s\": {}, \"contacts_updates_per_core_s\": {}}}",
                       factor > 1 ? "," : "", factor, r.cells, r.particles, json(r.coupling), json(r.contacts), json(r.combined),
                       json(r.cpu_combined), json(r.cpu_coupling), json(r.cpu_contacts));
  }
  return out + "\n   ]";
}

std::string scaling_json(int reps, bool quick, int threads) {
  const int steps = quick ? 2 : 20;
  std::vector<Row> rows;
  // cells at fixed particles: resolution d/Delta at a fixed box in d and uniform mapping (no stencil)
  for (double r : quick ? std::vector<double>{1.0} : std::vector<double>{1.0, 1.5, 2.0})
    rows.push_back(scene_row("cells", r, {fmt::format("numerics.d_over_dx={}", r), "numerics.lambda_over_d=inf"}, reps, steps));
  // particles at fixed cells: solids fraction, d = Delta, lambda = 1.5 d
  for (double phi : quick ? std::vector<double>{0.35} : std::vector<double>{0.1, 0.2, 0.35, 0.45})
    rows.push_back(scene_row("particles", phi, {fmt::format("suspension.solids_fraction={}", phi), "numerics.lambda_over_d=1.5"}, reps, steps));
  // kernel width at the base case
  for (double l : quick ? std::vector<double>{1.5} : std::vector<double>{1.0, 1.5, 2.0, 3.0})
    rows.push_back(scene_row("lambda_over_d", l, {fmt::format("numerics.lambda_over_d={}", l)}, reps, steps));
  const CostModel model, fit = fit_model(rows);
  const double thread_factor = cost_rates::thread_cost_factor(unsigned(threads));  // the dry run's T / S(T)
  std::string table = fmt::format(
      "scaling, {} thread(s): core-seconds (CPU time) per step of the base-case scene, min/median/max, and wall median;\n"
      "model = campaign --dry-run constants ({:.3g} us/cell, {:.3g} us/particle, {:.3g} ns/particle/stencil cell, "
      "times {:.3g} for the thread count, as the dry run does), fit = the same form fitted to these rows\n"
      "{:>14} {:>6} {:>7} {:>9} {:>8} {:>10} {:>10} {:>10} {:>10} {:>10} {:>9} {:>9}\n",
      threads, model.per_cell * 1e6, model.per_particle * 1e6, model.per_stencil_cell * 1e9,
      thread_factor, "axis", "value",
      "cells", "particles", "stencil", "cpu_min", "cpu_median", "cpu_max", "wall_med", "model", "cpu/model", "cpu/fit");
  std::string js;
  for (Row& w : rows) {
    w.model = model.seconds_per_step(double(w.cells), double(w.particles), w.stencil) * thread_factor;
    w.fit = fit.seconds_per_step(double(w.cells), double(w.particles), w.stencil);
    table += fmt::format("{:>14} {:>6} {:>7} {:>9} {:>8} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g} {:>10.4g} {:>9.2f} {:>9.2f}\n",
                         w.axis, w.value, w.cells, w.particles, w.stencil, w.cpu_seconds.min, w.cpu_seconds.median,
                         w.cpu_seconds.max, w.seconds.median, w.model, w.cpu_seconds.median / w.model,
                         w.cpu_seconds.median / w.fit);
    js += fmt::format("{}\n     {{\"axis\": \"{}\", \"value\": {}, \"cells\": {}, \"particles\": {}, \"stencil_cells\": {}, "
                      "\"core_seconds_per_step\": {}, \"wall_seconds_per_step\": {}, \"model_seconds\": {:.4g}, "
                      "\"measured_over_model\": {:.3f}, \"measured_over_fit\": {}}}",
                      js.empty() ? "" : ",", w.axis, w.value, w.cells, w.particles, w.stencil, json(w.cpu_seconds),
                      json(w.seconds), w.model, w.cpu_seconds.median / w.model, num(w.cpu_seconds.median / w.fit));
  }
  table += fmt::format("fit: {:.4g} us/cell, {:.4g} us/particle, {:.4g} ns/particle/stencil cell\n", fit.per_cell * 1e6,
                       fit.per_particle * 1e6, fit.per_stencil_cell * 1e9);
  fmt::print(stderr, "{}", table);
  return fmt::format("\"scaling\": {{\"rows\": [{}\n    ],\n    \"model\": {{\"us_per_cell\": {:.4g}, \"us_per_particle\": {:.4g}, "
                     "\"ns_per_stencil_cell\": {:.4g}, \"thread_factor\": {:.4g}}},\n    \"fit\": {{\"us_per_cell\": {}, \"us_per_particle\": {}, "
                     "\"ns_per_stencil_cell\": {}}}}}",
                     js, model.per_cell * 1e6, model.per_particle * 1e6, model.per_stencil_cell * 1e9, thread_factor,
                     num(fit.per_cell * 1e6),
                     num(fit.per_particle * 1e6), num(fit.per_stencil_cell * 1e9));
}

std::string memory_json() {
  // the base-case scene after some steps (every array at its working size)
  const RunSpec spec = spec_with({});
  const LatticeUnits lu = derive_lattice_units(spec);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  for (int s = 0; s < 3; ++s) scene.step();
  const double n = double(lu.n_cells), N = double(lu.n_particles);
  const PeriodicSettling::Memory m = scene.memory();
  const double lattice_cell = m.lattice_per_cell, coupling_cell = m.coupling_per_cell, scene_cell = m.scene_per_cell;
  const double particle = m.per_particle, pairs_per_particle = m.pairs_per_particle;
  // populations per cell after rho and u (4 doubles): 19 for the in-place scheme plus the padding of
  // the q-arrays (population_stride), which is up to 0.8 doubles per cell in the small base-case box
  const double population_doubles_per_cell = lattice_cell / 8.0 - 4.0;
  const double cell = lattice_cell + coupling_cell + scene_cell;
  // the paper's lab-scale tank: about 37 million cells and 10 million particles (d = Delta, lambda = 1.5 d)
  const double tank = (37e6 * cell + 10e6 * particle) / double(1ull << 30);
  spdlog::info("bench: memory: {:.0f} B per cell (lattice {:.0f}, coupling {:.0f}, scene {:.0f}), {:.0f} B per particle "
               "({:.2f} pairs per particle); lab tank {:.2f} GiB", cell, lattice_cell, coupling_cell, scene_cell,
               particle, pairs_per_particle, tank);
  return fmt::format("\"memory\": {{\"bytes_per_cell\": {:.0f}, \"bytes_per_cell_by_module\": {{\"lattice\": {:.0f}, "
                     "\"coupling\": {:.0f}, \"scene\": {:.0f}}}, \"population_doubles_per_cell\": {:.2f}, \"bytes_per_particle\": {:.0f}, \"pairs_per_particle\": {:.3f}, "
                     "\"base_case_bytes\": {:.0f}, \"lab_tank_cells\": 37e6, \"lab_tank_particles\": 10e6, \"lab_tank_gib\": {:.2f}, "
                     "\"lab_tank_fits_24_gib\": {}}}",
                     cell, lattice_cell, coupling_cell, scene_cell, population_doubles_per_cell, particle, pairs_per_particle, n * cell + N * particle, tank,
                     tank <= 24.0 ? "true" : "false");
}

}  // namespace slurry::bench
