// Scene: fully periodic settling box (Sec. 2.1). Composes the lattice core with the modules the
// spec enables; a module that is off is never constructed and allocates nothing.
#pragma once
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "coupling/coupling.hpp"
#include "coupling/immersed_boundary.hpp"
#include "coupling/unresolved_view.hpp"
#include "lattice/lattice.hpp"
#include "particles/contacts.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/particles.hpp"
#include "particles/spatial_order.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/module_timings.hpp"

namespace slurry {
namespace io { class H5Writer; class H5Reader; }

// One time-series row (schemas/run_dir.md); velocities / u_inf.
struct Sample {
  double t; std::int64_t step;
  double us, us_seen, ux, uy, uz, upx, upy, upz, mean_ux, mean_upx;
  double momentum[3], momentum_correction_x, liquid_mass, max_u_lattice, max_overlap_d;
  double mass_correction;  // relative liquid mass the mass remedy added since the last row (dimensionless)
  double self_correction;  // undisturbed drag: mean alpha F/(mu d) / slip over particles and the row's steps
  std::int64_t clipped_cells;
};

// The coupling is one of two modules, as the spec chooses (physics.coupling): the unresolved one of
// the paper (Coupling: mapping kernel, drag law) or the resolved one (ImmersedBoundary: spheres of
// 8-24 cells, issue 20). The other is never constructed.
class PeriodicSettling {
 public:
  PeriodicSettling(const RunSpec& spec, const LatticeUnits& lu);
  // Builds the initial packing (seeded) and puts liquid and particles at rest.
  void initialise();
  // Right after initialise(): liquid and particles move together at (vx, vy, vz) (lattice units), a
  // Galilean shift; the momentum remedy then keeps the total momentum at that initial value.
  void shift_velocity(double vx, double vy, double vz);
  // keep_fields: also write the liquid's rho, u fields (sample(), snapshots); without it the step
  // moves 32 B a cell less. The populations, particles and sums are the same either way.
  void step(bool keep_fields = true);
  // A step as a run takes it: the fields kept only when the next step is one the driver samples
  // (run.sample_every) or snapshots (run.snapshot_every).
  void step_as_scheduled() { step(lu_.sample_due(step_ + 1) || lu_.snapshot_due(step_ + 1)); }
  Sample sample();  // also resets the "since the previous row" accumulators

  std::int64_t steps_done() const { return step_; }
  const NeighbourSearch* neighbour_search() const { return neighbours_ ? &*neighbours_ : nullptr; }
  // Empty string while the run is inside the stable region, else the cause (NaN, speed guard).
  const std::string& failure() const { return failure_; }

  void save(io::H5Writer& w) const;
  void load(const io::H5Reader& r);

  const Particles& particles() const { return p_; }
  const Lattice& lattice() const { return lattice_; }
  const Coupling& coupling() const { return *coupling_; }  // unresolved runs only
  bool resolved() const { return ib_.has_value(); }
  const ImmersedBoundary* immersed_boundary() const { return ib_ ? &*ib_ : nullptr; }
  // Solids fraction per cell for the snapshots: the mapped phi (unresolved) or one minus the
  // resolved liquid fraction (computed on the call).
  const std::vector<double>& solids_fraction_field();
  const LatticeUnits& units() const { return lu_; }
  // The uniform liquid body force of the last step (the remedy's correction included), per unit volume.
  const double* last_body_force() const { return last_body_; }
  const ModuleTimings& timings() const { return timings_; }
  std::string timing_report() const;  // share of the step's wall time per module
  // Bytes the scene holds, counted from its containers' capacities (`slurry bench` "memory"; the
  // estimate of `slurry info` is checked against it in tests/unit_memory_estimate.cpp).
  struct Memory {
    double lattice_per_cell, coupling_per_cell, scene_per_cell, per_particle, pairs_per_particle;
    double total(double cells, double particles) const {
      return (lattice_per_cell + coupling_per_cell + scene_per_cell) * cells + per_particle * particles;
    }
  };
  Memory memory() const;

 private:
  LatticeSources lattice_sources(const double body[3]) const;  // the coupling's fields for the lattice
  // Liquid (from the lattice sums) plus particle momentum, and the liquid mass.
  void measure_momentum(const LatticeSums& liquid, double out[3], double& liquid_mass) const;
  double max_speed(const LatticeSums& liquid) const;
  void measure_initial_state();  // liquid mass and momentum, largest speed, from the fields as set  // largest liquid or particle speed, lattice units
  void rotate();
  void step_resolved(bool keep_fields);  // the step of physics.coupling: resolved
  // Either coupling's step: p.f = net weight plus contacts, the Verlet list updated (a search after
  // each re-sort), and the start-of-step velocities that lubrication needs.
  void contact_forces(ModuleClock& clock);
  // The step's end, for either coupling: momentum and mass diagnostics, the remedies, the guards.
  void end_step(ModuleClock& clock);
  double forced_volume() const;  // the liquid volume the uniform body force acts on
  RunSpec spec_;
  LatticeUnits lu_;
  Lattice lattice_;
  Particles p_;
  SpatialOrder order_;  // storage order of p_ (re-sorted every SpatialOrder::kInterval steps)
  std::optional<Coupling> coupling_;        // unresolved
  std::optional<ImmersedBoundary> ib_;      // resolved
  std::optional<UnresolvedView> view_;      // resolved: us_seen, the liquid as the unresolved grid sees it
  std::vector<double> liquid_, solids_;     // resolved: liquid fraction of the last sample, solids of a snapshot
  DragLaw drag_;
  std::optional<NeighbourSearch> neighbours_;
  std::optional<SoftSphereContact> contacts_;
  std::optional<Lubrication> lubrication_;
  std::vector<double> vort_x_, vort_y_, vort_z_;  // rotation only
  std::vector<double> u_bare_x_, u_bare_y_, u_bare_z_;  // liquid velocity the coupling sees
  std::vector<double> u0x_, u0y_, u0z_;  // lubrication only: particle velocities at the start of the step
  double net_gravity_ = 0;        // -(rho_s - rho_m) g V_p on each particle
  double liquid_body_force_ = 0;  // g (rho_m - rho), per unit liquid volume (PHYSICS.md Sec. 5)
  double correction_[3] = {0, 0, 0};       // remedy: uniform force density on the liquid next step
  double correction_since_row_ = 0;        // momentum the remedy added since the last row (x), as applied
  double mass_correction_ = 0;             // mass remedy: relative density added to every cell next step
  double mass_correction_since_row_ = 0;   // its relative corrections applied since the last row
  double self_correction_since_row_ = 0;   // undisturbed drag: sum over the row's steps of the mean c
  std::int64_t steps_since_row_ = 0;
  double prev_momentum_[3] = {0, 0, 0}, drift_[3] = {0, 0, 0}, last_liquid_volume_ = 0;
  double momentum0_[3] = {0, 0, 0};  // the total momentum the remedy keeps (the initial one: 0 at rest)
  bool have_drift_ = false;
  double last_body_[3] = {0, 0, 0};  // liquid body force of the last step
  double momentum_[3] = {0, 0, 0}, liquid_mass_ = 0, max_speed_ = 0;  // measured at the end of the step
  double max_overlap_since_row_ = 0;
  std::int64_t clipped_since_row_ = 0;
  double liquid_mass0_ = 0, total_mass_ = 0;
  std::int64_t step_ = 0;
  std::string failure_;
  ModuleTimings timings_;
};

}  // namespace slurry
