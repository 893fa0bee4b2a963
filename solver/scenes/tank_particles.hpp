// The particles of the agitated tank (paper Sec. 3.3; issue 23): the periodic box's modules on a
// walled grid, composed by the tank's own step. What it adds and what it assumes:
// - the mapping kernel cut at the five walls and the lid (Coupling::set_walls), the drag of eq. 8,
//   soft-sphere contacts and lubrication between particles (the box's functors, unchanged);
// - sphere-plane contacts and lubrication at the walls (particles/wall_contacts.hpp) and contacts
//   with the impeller's blades and shaft (particles/impeller_contact.hpp);
// - net gravity -(rho_s - rho) g V_p e_z on each particle and no liquid body force: the walls carry
//   the weight (a closed tank's hydrostatic pressure builds up in the liquid), no momentum remedy;
// - the minimum image of the neighbour search never crosses a wall: each axis's particle box is the
//   grid plus twice the search range (no pair through a wall is within reach of its image);
// - an initial bed: a random packing at tank.bed_fraction against the floor, seeded.
// No rotation yet (the vorticity is the box's periodic one).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "coupling/coupling.hpp"
#include "particles/contacts.hpp"
#include "particles/impeller_contact.hpp"
#include "particles/neighbour_search.hpp"
#include "particles/particles.hpp"
#include "particles/spatial_order.hpp"
#include "particles/wall_contacts.hpp"
#include "scenes/module_timings.hpp"
#include "scenes/stirred_tank.hpp"

namespace slurry {
namespace io { class H5Writer; class H5Reader; }

// Dimensionless inputs (PHYSICS.md Sec. 10) and the numerics the box shares.
struct TankSuspensionParameters {
  double solids_fraction = 0.138;  // N pi d^3 / (6 W^2 H)
  double shields = 48.0;           // rho n^2 D^2 / (g d (rho_s - rho))
  double d_over_D = 0.0229;
  double density_ratio = 2.5;
  double bed_fraction = 0.5;       // solids fraction of the initial bed
  double lambda_over_d = 1.5, max_solids_fraction_cell = 0.9, contact_time_steps = 10, drag_beta = 2.65;
  double max_weight_overlap = 0.05;  // numerics.max_weight_overlap: of the bed's bottom layer, d
  bool superficial_re = false, contacts = true, lubrication = true;
  bool mass_remedy = true;  // physics.mass_remedy: uniform_density holds sum phi_c rho at its first step's value
  std::uint64_t seed = 1;
};

// Sizes and lattice quantities derived from the inputs (throws std::invalid_argument naming the
// parameter, its value and the allowed range).
struct TankSuspensionUnits {
  double d = 0;                 // cells
  std::int64_t n_particles = 0;
  double g = 0;                 // lattice units
  double particle_mass = 0, contact_stiffness = 0;
  double bed_height = 0;        // cells above the floor: N V_p / (bed_fraction (W - d)^2) + d, the initial bed's top
  double suspended_height = 0;  // cells above the floor: a centre above it counts as suspended (bed + d/2: clear of the initial bed)
  double particle_reynolds = 0; // u_inf d / nu of a lone sphere (eq. A1; PHYSICS.md: ~1.1 at the paper's)
  double bed_weight_overlap = 0;  // d: the overlap under the bed's weight, (bed / d) (rho_s - rho) g V_p / (k d)
};
TankSuspensionUnits derive_tank_suspension(const TankGeometry& g, double re, double tip_speed,
                                           const TankSuspensionParameters& s);

// One row's particle observables (heights / H).
struct TankParticleSample {
  double suspended_fraction, cloud_height, mean_height, floor_fraction, max_overlap_d;
  double mass_correction;  // relative liquid mass the mass remedy added since the last row (dimensionless)
};

class TankParticles {
 public:
  TankParticles(const StirredTankLiquid& liquid, const TankSuspensionParameters& s);
  void initialise();  // the bed, at rest
  // One step of particles and liquid together (the liquid's step with the coupling's sources).
  void step(StirredTankLiquid& liquid, bool keep_fields);
  TankParticleSample sample();  // also resets the row's largest overlap
  // Empty while every particle is inside the tank (within half a cell past a wall) with a finite
  // velocity, else which one is not (the scene's failure: a run diverging through its particles
  // stops before an index leaves the grid).
  std::string escaped() const;
  const Particles& particles() const { return p_; }
  const Coupling& coupling() const { return coupling_; }
  const TankSuspensionUnits& units() const { return u_; }
  const NeighbourSearch& neighbour_search() const { return neighbours_; }
  const ModuleTimings& timings() const { return timings_; }  // wall time per module (the lattice's includes the impeller)
  // torque about the axis the impeller's contacts exerted on the particles in the last step (lattice units)
  double impeller_contact_torque() const { return impeller_torque_; }
  const ImpellerContact& impeller_contact() const { return impeller_; }
  // An overlap above this (of d) is logged once a row with the pair, wall or impeller part that made it:
  // an impact's designed sink is v_tip t_c / pi (0.32 d at the paper's), which reflect_approach keeps
  // to one step's approach (40 revolutions of the paper's tank: median 0.14 d, 95th percentile 0.19 d).
  static constexpr double kReportedOverlap = 0.3;
  // The deepest contact at this moment (the step's positions, the impeller at `angle`), named.
  std::string deepest_contact(double angle) const;
  // sum phi_c rho over the liquid cells (the suspension's liquid mass)
  double liquid_mass(const Lattice& l) const;
  void save(io::H5Writer& w) const;
  void load(const io::H5Reader& r, const StirredTankLiquid& liquid);
  std::size_t bytes() const;

 private:
  void set_search_box();  // Particles::box of the neighbour search and the spatial sort
  std::string describe(std::size_t k) const;  // "particle <id> at (x, y, z) cells, velocity (...)"
  TankSuspensionParameters s_;
  TankGeometry g_;
  TankSuspensionUnits u_;
  Particles p_;
  SpatialOrder order_;
  Coupling coupling_;
  DragLaw drag_;
  NeighbourSearch neighbours_;
  LatticeGrid grid_;
  std::optional<SoftSphereContact> contacts_;
  std::optional<Lubrication> lubrication_;
  WallContact wall_contact_;
  std::optional<WallLubrication> wall_lubrication_;
  ImpellerContact impeller_;
  std::vector<double> u0x_, u0y_, u0z_;
  double max_overlap_since_row_ = 0, impeller_torque_ = 0;
  bool reported_since_row_ = false;  // an overlap above kReportedOverlap was logged in this row
  // mass remedy (the box's uniform_density): sum phi_c rho of the first step, the relative density the
  // next step adds to every cell, and what the steps since the last row added
  double mass0_ = 0, mass_correction_ = 0, mass_correction_since_row_ = 0;
  std::int64_t step_ = 0;
  ModuleTimings timings_;
};

}  // namespace slurry
