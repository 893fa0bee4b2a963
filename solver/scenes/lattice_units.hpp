// Lattice parameters derived from the dimensionless inputs (PHYSICS.md Sec. 2), in one place.
#pragma once
#include <cstdint>
#include <string>

#include "io/spec.hpp"

namespace slurry {

struct LatticeUnits {
  int nx = 0, ny = 0, nz = 0;   // cells; Delta = 1, Delta_t = 1, rho = 1
  std::int64_t n_cells = 0;
  std::int64_t n_particles = 0;
  double solids_fraction = 0;   // actual phi = N pi d^3 / (6 V)
  double d = 0;                 // diameter, Delta
  double lambda = 0;            // kernel half width, Delta (inf = uniform)
  double u_inf = 0;             // Delta/Delta_t
  double nu = 0;                // Delta^2/Delta_t
  double tau = 0;               // relaxation time of the shear mode, Delta_t
  double g = 0;                 // gravity, Delta/Delta_t^2
  double rho_s = 0;             // particle density (liquid rho = 1)
  double particle_mass = 0;     // rho_s pi d^3 / 6
  double steps_per_time_unit = 0;  // time steps per d/u_inf
  std::int64_t total_steps = 0;
  std::int64_t sample_interval = 1, restart_interval = 1, snapshot_interval = 0;
  // Whether the run writes a row of the series / a snapshot after step s (the driver, and the
  // scene's choice of the steps that keep the liquid's fields).
  bool sample_due(std::int64_t s) const { return s % sample_interval == 0; }
  bool snapshot_due(std::int64_t s) const { return snapshot_interval > 0 && s % snapshot_interval == 0; }
  double contact_stiffness = 0; // k = pi^2 m / t_c^2
  double weight_overlap = 0;    // contact overlap / d under one particle's net weight
  double lubrication_damping = 0;  // 2 c_sat dt / m, saturated lubrication per time step
  // Pair list of contacts and lubrication, Delta: pairs within the cut-off 1.1 d (lubrication acts
  // for gaps under d/10), kept as a Verlet list with a skin of 0.2 d (searched again once a
  // particle has moved 0.49 skin, and after each spatial re-sort)
  double neighbour_cutoff = 0, neighbour_skin = 0;
  double memory_bytes = 0;      // estimate of the run's allocation
  bool resolved = false;        // physics.coupling: resolved (immersed boundary; no mapping kernel)
  int markers_per_sphere = 0;   // resolved: Lagrangian markers on each sphere
  double lubrication_cutoff_gap = 0;  // resolved: lubrication below this gap only (Delta); 0: d/10
  double expected_peak_overlap = 0;  // d: the overlap model of numerics.overlap_target at this u_inf
  std::string u_inf_limit = "given";  // what chose u_inf: given, or auto's binding limit (lattice_units.cpp)
};

// physics.coupling: resolved takes d/Delta in this range; lubrication acts below one grid spacing.
inline constexpr double kResolvedDMin = 8.0, kResolvedDMax = 24.0, kResolvedLubricationGap = 1.0;

// numerics.overlap_target's model of a run's peak contact overlap / d: stacked weight plus a
// collision (fitted to the base case, schemas/run_spec.yaml), at lattice velocity u.
double expected_peak_overlap(const RunSpec& spec, const LatticeUnits& at_spec_u, double u);

// Throws SpecError when the domain is not a whole even number of cells or tau leaves the stable region.
LatticeUnits derive_lattice_units(const RunSpec& spec);

// The window of numerics.u_inf_lattice that passes every stability limit of the spec (tau margin
// from below; contact overlap under weight and lubrication damping from above). lo > hi: none.
struct VelocityWindow {
  double lo, hi;
  const char* hi_limit;  // the key whose limit sets hi (max_weight_overlap, max_lubrication_damping, schema_max)
};
VelocityWindow stable_u_inf_window(const RunSpec& spec);

// Bytes per particle of the unresolved modules (state, sort, coupling stencils of half width lambda
// cells, neighbour search and lubrication at the local solids fraction phi): the memory estimate of
// `slurry info` for the box and the tank (its bed's fraction).
double unresolved_particle_bytes(double lambda, double phi, bool contacts, bool lubrication, bool rotation);

// Schiller-Naumann correction 1 + 0.15 Re^0.687.
inline double schiller_naumann(double re);

std::string lattice_units_json(const RunSpec& spec, const LatticeUnits& lu);

}  // namespace slurry

#include <cmath>
inline double slurry::schiller_naumann(double re) { return 1.0 + 0.15 * std::pow(re, 0.687); }
