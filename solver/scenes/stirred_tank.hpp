// Scene: the agitated tank of paper Sec. 3.3 (issue 23), so far its liquid: a square tank of side W
// with no-slip bottom and sides and a free-slip lid at the liquid height H (lattice/walls.hpp), a
// 4-blade 45-degree pitched-blade impeller pumping down on a shaft to the lid, held by direct
// forcing (coupling/driven_surface.hpp), and the Smagorinsky model (Lattice::set_smagorinsky).
// The run driver runs it as `scene: stirred_tank` (scenes/tank_scene.hpp); particles and the bed
// are not built yet (docs/tank.md says what is).
//
// Geometry (PHYSICS.md Sec. 10), in cells: the grid is (W + 1) x (W + 1) x (H + 1), the solid
// planes x = 0, y = 0, z = 0 closing both ends of each axis; liquid cells 1 .. W along x and y and
// 1 .. H along z, the half-way walls at 1 and W + 1 (the lid at H + 1). Impeller: diameter
// D = 0.4 W, blade chord 0.2 D, hub radius = the shaft radius 0.05 D, on the tank's axis, its centre
// at the clearance C = W / 3 above the bottom. Blades and shaft rotate at n revolutions per step
// about +z; the blades' leading faces point down (down-pumping).
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "coupling/driven_surface.hpp"
#include "lattice/huge_page_buffer.hpp"
#include "lattice/lattice.hpp"

namespace slurry {
namespace io { class H5Writer; class H5Reader; }

struct TankGeometry {
  int W = 64;                       // tank side, cells
  double height_over_W = 0.83;      // liquid height H / W
  double D_over_W = 0.4;            // impeller diameter
  double clearance_over_W = 1.0 / 3.0;  // impeller centre above the bottom (the paper gives none)
  double blade_height_over_D = 0.2;     // blade extent along its tilted chord
  double shaft_radius_over_D = 0.05;
  int blades = 4;
  double pitch_deg = 45.0;
  int H() const { return int(std::lround(height_over_W * W)); }
  double D() const { return D_over_W * W; }
};

// The impeller and shaft as one marker cloud, body frame centred on the axis at the impeller's
// centre height: each blade a plate of markers about one cell apart (each standing for its area
// times one cell: liquid on both sides), the shaft a cylinder retracted 0.42 cells into itself from
// the hub to 2 cells below the lid.
SurfaceMarkers pitched_blade_impeller(const TankGeometry& g);

// n = v_tip / (pi D) revolutions per step and nu = n D^2 / Re = v_tip D / (pi Re), lattice units.
inline double tank_revolutions_per_step(const TankGeometry& g, double tip_speed) { return tip_speed / (M_PI * g.D()); }
inline double tank_viscosity(const TankGeometry& g, double re, double tip_speed) {
  return tank_revolutions_per_step(g, tip_speed) * g.D() * g.D() / re;
}

// The measured stability limits and sizes (docs/tank.md "Stability"); throws std::invalid_argument
// naming the parameter, its value and the allowed range.
void check_tank_parameters(const TankGeometry& g, double re, double tip_speed, double smagorinsky);

class StirredTankLiquid {
 public:
  // re = n D^2 / nu, tip_speed = pi n D (lattice units), smagorinsky = C (0: none), iterations of
  // the forcing (3 as the resolved spheres).
  StirredTankLiquid(const TankGeometry& g, double re, double tip_speed, double smagorinsky, int iterations = 3);
  // One step. particles: the coupling's sources (phi_c, its force field, the mass source) when the
  // tank holds particles (scenes/tank_particles.hpp); the impeller's forcing is added to its force.
  // keep_fields false: rho, u are not written (Lattice::step); the next step's forcing reads j/rho.
  void step(const LatticeSources* particles = nullptr, bool keep_fields = true);
  // The bare velocity j/rho at the start of the coming step (what the impeller's forcing and the
  // particles' drag read), computed once per step. bare_ux() .. are whole only after prepare_step():
  // a step of the liquid alone computes them at the impeller's stencil cells only.
  void prepare_step() {
    if (!bare_ready_) lattice_.bare_velocity(ux_, uy_, uz_), bare_ready_ = true;
  }
  const std::vector<double>& bare_ux() const { return ux_; }
  const std::vector<double>& bare_uy() const { return uy_; }
  const std::vector<double>& bare_uz() const { return uz_; }
  double angle() const { return impeller_.angle(); }  // of the last step's forcing, radians
  double omega() const { return 2.0 * M_PI * n_; }    // radians per step
  std::int64_t steps() const { return step_; }
  double revolutions() const { return n_ * double(step_); }
  double steps_per_revolution() const { return 1.0 / n_; }
  double tau() const { return lattice_.tau(); }
  double reynolds() const { return re_; }
  double tip_speed() const { return tip_; }
  double viscosity() const { return tank_viscosity(g_, re_, tip_); }  // lattice units
  // Np = 2 pi T / (rho n^2 D^5) of the last step's drive torque T (rho = 1).
  double power_number() const;
  double power_number_of(double torque) const;  // 2 pi T / (rho n^2 D^5) of a torque T about the axis
  const Lattice& lattice() const { return lattice_; }
  const TankGeometry& geometry() const { return g_; }
  double liquid_mass() const;  // sum of rho over the liquid cells (the collision's)
  // Restart state: the step (the impeller's angle is 2 pi n step) and the populations in the
  // canonical layout (the walls' bounced values included); a resumed run continues with the same
  // bytes. load() refuses a file of another grid (CorruptFile naming the dataset).
  void save(io::H5Writer& w) const;
  void load(const io::H5Reader& r);
  double max_speed() const;    // largest |u| over the liquid cells, lattice units
  double kinetic_energy() const;  // sum of rho u^2 / 2 over the liquid cells, lattice units
  // sum of phi_c rho u over the liquid cells (phi_c null: 1), lattice units. In a closed, fixed container
  // an incompressible liquid's momentum is zero (the integral of u is the flux of x u.n through the walls),
  // so this measures what compressibility and any leak leave.
  void momentum(const double* phi_c, double out[3]) const;

 private:
  TankGeometry g_;
  double re_, tip_;
  double n_;  // revolutions per step
  Lattice lattice_;
  DrivenSurface impeller_;
  std::vector<double> ux_, uy_, uz_;
  CellField fx_, fy_, fz_;  // the lattice reads them 8 cells a vector (lattice/huge_page_buffer.hpp)
  std::int64_t step_ = 0;
  bool bare_ready_ = false;        // ux_, uy_, uz_ hold the bare velocity of every cell for the coming step
  std::vector<std::int64_t> forced_cells_;  // the impeller's stencil cells of the last liquid-alone step
  bool force_everywhere_ = false;  // fx_ .. may be non-zero anywhere (a step with particles wrote them)
  template <class F> void for_each_liquid_cell(F&& f) const {  // f(cell index), the solid planes skipped
    const auto& gr = lattice_.grid();
    for (int z = 1; z < gr.nz; ++z)
      for (int y = 1; y < gr.ny; ++y)
        for (int x = 1; x < gr.nx; ++x) f(gr.index(x, y, z));
  }
};

}  // namespace slurry
