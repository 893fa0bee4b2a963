// The run driver's view of the stirred tank (scene: stirred_tank): StirredTankLiquid built from a
// run spec, its lattice units (time unit: one revolution), its time-series row and failure check.
// The periodic box's counterpart is PeriodicSettling itself; io/run_driver.cpp runs either.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "io/spec.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/stirred_tank.hpp"
#include "scenes/tank_particles.hpp"

namespace slurry {

// Cells, tau, steps per revolution (steps_per_time_unit), the step counts of run.duration,
// run.sample_every and run.restart_every (revolutions), the memory estimate. Throws SpecError on a
// spec the tank cannot run (the measured stability limits, snapshots, which it does not write yet).
// With tank.solids_fraction > 0: the particles' count, diameter, gravity and contact stiffness too.
LatticeUnits derive_tank_units(const RunSpec& spec);
TankSuspensionParameters tank_suspension_parameters(const RunSpec& spec);
std::string tank_units_json(const RunSpec& spec, const LatticeUnits& lu);  // slurry info, spec.yaml's derived

class TankScene {
 public:
  // The series row (schemas/run_dir.md): revolutions, step, Np (mean over the row's steps), kinetic
  // energy / (rho v_tip^2 W^3 / 2), liquid mass / its initial value (sum phi_c rho with particles),
  // max |u| / v_tip, the mixture's momentum (liquid sum phi_c rho u plus the particles' m v) / (rho v_tip W^3)
  // along x, y, z (~0 in the closed tank: what compressibility leaves); with particles also the suspended fraction, cloud height / H (95% of the solids
  // below), mean particle height / H, the fraction touching the floor, the row's largest overlap / d and
  // the relative liquid mass the mass remedy added over the row, and the impeller contacts' share of Np
  // (power_number is the drive torque on the liquid plus the contacts' on the particles).
  static constexpr const char* kSeriesHeader = "revolutions,step,power_number,kinetic_energy,liquid_mass,max_u_over_tip,momentum_x,momentum_y,momentum_z";
  static constexpr const char* kParticleColumns =
      ",suspended_fraction,cloud_height,mean_height,floor_fraction,max_overlap_d,mass_correction,contact_power_number";
  std::string series_header() const { return std::string(kSeriesHeader) + (particles_ ? kParticleColumns : ""); }
  static constexpr const char* kTimeUnit = "revolutions";

  TankScene(const RunSpec& spec, const LatticeUnits& lu);
  void initialise();
  void step_as_scheduled();
  std::int64_t steps_done() const { return tank_.steps(); }
  const std::string& failure() const { return failure_; }
  std::string sample_row();
  void save(io::H5Writer& w) const;
  void load(const io::H5Reader& r);
  std::string timing_report() const;
  // Snapshots (tank.snapshot_revolutions): whether the step just done is one, and writing it
  // (io/snapshot.hpp: liquid velocity / v_tip, 0 in the solid planes; solids fraction; particles
  // in units of d, or cells without particles; their velocities / v_tip).
  bool snapshot_due() const;
  void write_snapshot(const std::string& dir) const;
  const StirredTankLiquid& tank() const { return tank_; }
  const TankParticles* particles() const { return particles_ ? &*particles_ : nullptr; }

 private:
  RunSpec spec_;
  LatticeUnits lu_;
  StirredTankLiquid tank_;
  std::optional<TankParticles> particles_;  // tank.solids_fraction > 0
  double liquid_mass() const { return particles_ ? particles_->liquid_mass(tank_.lattice()) : tank_.liquid_mass(); }
  double mass0_ = 0, np_since_row_ = 0, np_contacts_since_row_ = 0;
  std::int64_t steps_since_row_ = 0;
  double max_speed_ = 0;            // of the liquid at step max_speed_step_ (the failure check's)
  std::int64_t max_speed_step_ = -1;
  std::string failure_;
  std::vector<std::int64_t> snapshot_steps_;  // increasing
};

}  // namespace slurry
