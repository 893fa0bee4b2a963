#include "scenes/stirred_tank.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "coupling/immersed_boundary.hpp"  // kRetraction
#include "io/h5archive.hpp"
#include "lattice/walls.hpp"

namespace slurry {

SurfaceMarkers pitched_blade_impeller(const TankGeometry& g) {
  SurfaceMarkers m;
  const double D = g.D(), rs = g.shaft_radius_over_D * D, h = g.blade_height_over_D * D;
  const double pitch = g.pitch_deg * M_PI / 180.0;
  const int nr = std::max(1, int(std::lround(0.5 * D - rs))), ns = std::max(1, int(std::lround(h)));
  const double dr = (0.5 * D - rs) / nr, ds = h / ns;
  for (int k = 0; k < g.blades; ++k) {
    const double phi = 2.0 * M_PI * k / g.blades;
    const double er[2] = {std::cos(phi), std::sin(phi)}, et[2] = {-std::sin(phi), std::cos(phi)};
    for (int i = 0; i < nr; ++i)
      for (int j = 0; j < ns; ++j) {
        const double r = rs + (i + 0.5) * dr, s = -0.5 * h + (j + 0.5) * ds;
        // along the chord t = cos(pitch) e_z + sin(pitch) e_theta: the upper edge leads, so the
        // leading face looks forward and down (down-pumping for rotation about +z)
        const double tz = std::cos(pitch) * s, tt = std::sin(pitch) * s;
        m.add(r * er[0] + tt * et[0], r * er[1] + tt * et[1], tz, dr * ds);
      }
  }
  const double rm = rs - ImmersedBoundary::kRetraction;
  const double top = g.H() - g.clearance_over_W * g.W - 2.0;  // 2 cells below the lid: the kernel's cells stay liquid
  if (rm > 0.25) {
    const int nphi = std::max(3, int(std::lround(2.0 * M_PI * rm)));
    for (int k = 0; k < int(std::floor(top)); ++k)
      for (int l = 0; l < nphi; ++l) {
        const double a = 2.0 * M_PI * (l + 0.5 * (k % 2)) / nphi;
        m.add(rm * std::cos(a), rm * std::sin(a), k + 0.5, 2.0 * M_PI * rm / nphi);
      }
  }
  return m;
}

namespace {
// The measured stability limits (docs/tank.md "Stability"): the liquid reaches ~1.55 v_tip at the
// blade tips, so v_tip <= 0.15 keeps it under the box's speed guard (0.25, Mach 0.43); without the
// Smagorinsky model the lattice Reynolds number v_tip / nu = pi Re / D must stay <= 50 (W = 32: 49
// ran 4 revolutions, 98 diverged within one).
constexpr double kMaxTipSpeed = 0.15, kMaxLatticeReynoldsWithoutModel = 50.0;

}  // namespace

void check_tank_parameters(const TankGeometry& g, double re, double tip, double smagorinsky) {
  if (g.W < 16) throw std::invalid_argument("stirred tank: W = " + std::to_string(g.W) + " cells (allowed: >= 16)");
  if (!(tip > 0.0 && tip <= kMaxTipSpeed))
    throw std::invalid_argument(fmt::format("stirred tank: tip speed {} (lattice units; allowed: 0 < v_tip <= {}: the liquid "
                                            "reaches ~1.55 v_tip, and 0.25 is the lattice's speed guard)", tip, kMaxTipSpeed));
  if (!(re > 0.0)) throw std::invalid_argument(fmt::format("stirred tank: Re = {} (allowed: > 0)", re));
  const double lattice_re = M_PI * re / g.D();  // v_tip / nu
  if (smagorinsky == 0.0 && lattice_re > kMaxLatticeReynoldsWithoutModel)
    throw std::invalid_argument(fmt::format(
        "stirred tank: without the Smagorinsky model the lattice Reynolds number v_tip / nu = pi Re / D = {:.1f} exceeds "
        "{} (measured stability limit; allowed Re <= {:.0f} at D = {:.1f} cells): set the Smagorinsky constant (0.1) or lower Re",
        lattice_re, kMaxLatticeReynoldsWithoutModel, kMaxLatticeReynoldsWithoutModel * g.D() / M_PI, g.D()));
}

namespace {
Lattice tank_lattice(const TankGeometry& g, double re, double tip, double smagorinsky) {
  check_tank_parameters(g, re, tip, smagorinsky);
  return Lattice(LatticeGrid{g.W + 1, g.W + 1, g.H() + 1}, 0.5 + 3.0 * tank_viscosity(g, re, tip), 3.0 / 16.0);
}
}  // namespace

StirredTankLiquid::StirredTankLiquid(const TankGeometry& g, double re, double tip_speed, double smagorinsky, int iterations)
    : g_(g),
      re_(re),
      tip_(tip_speed),
      n_(tank_revolutions_per_step(g, tip_speed)),
      lattice_(tank_lattice(g, re, tip_speed, smagorinsky)),
      impeller_(lattice_.grid(), pitched_blade_impeller(g),
                std::array<double, 3>{1.0 + 0.5 * g.W, 1.0 + 0.5 * g.W, 1.0 + g.clearance_over_W * g.W}.data(), 2,
                iterations) {
  BoxWalls w;
  for (int a = 0; a < 3; ++a) w.low[a] = w.high[a] = WallKind::no_slip;
  w.high[2] = WallKind::free_slip;  // the liquid's free surface, flat
  lattice_.set_walls(w);
  lattice_.set_smagorinsky(smagorinsky);
  const auto n = lattice_.grid().n();
  fx_.assign(n, 0.0), fy_.assign(n, 0.0), fz_.assign(n, 0.0);
}

void StirredTankLiquid::step(const LatticeSources* particles, bool keep_fields) {
  const double omega = 2.0 * M_PI * n_;
  impeller_.set_motion(omega * double(step_), omega);
  if (particles) {  // the coupling's force field is part of the velocity the markers see
    const auto n = std::ptrdiff_t(fx_.size());
    std::copy(particles->force_x, particles->force_x + n, fx_.begin());
    std::copy(particles->force_y, particles->force_y + n, fy_.begin());
    std::copy(particles->force_z, particles->force_z + n, fz_.begin());
    force_everywhere_ = true;
    prepare_step();
  } else {
    // The liquid alone: the force field is the impeller's, so only the cells it wrote last step are
    // cleared, and the bare velocity is needed only where its markers read it (a few percent of the
    // cells): the same bytes as clearing and computing everywhere (tests/validation_tank.cpp).
    if (force_everywhere_) {
      std::fill(fx_.begin(), fx_.end(), 0.0), std::fill(fy_.begin(), fy_.end(), 0.0), std::fill(fz_.begin(), fz_.end(), 0.0);
    } else {
      for (const std::int64_t i : forced_cells_) fx_[i] = 0.0, fy_[i] = 0.0, fz_[i] = 0.0;
    }
    force_everywhere_ = false;
    forced_cells_.clear();
    impeller_.stencil_cells(forced_cells_);
    if (!bare_ready_) lattice_.bare_velocity_at(forced_cells_, ux_, uy_, uz_);  // bare_ready_ stays false
  }
  const double none[3] = {0, 0, 0};
  impeller_.force(ux_.data(), uy_.data(), uz_.data(), none, fx_.data(), fy_.data(), fz_.data());
  LatticeSources src = particles ? *particles : LatticeSources{};
  src.force_x = fx_.data(), src.force_y = fy_.data(), src.force_z = fz_.data();
  lattice_.step(src, keep_fields);
  bare_ready_ = false;
  ++step_;
}

void StirredTankLiquid::save(io::H5Writer& w) const {
  w.put_i64("step", {step_});
  w.put("populations", lattice_.populations());
  w.put("revolutions_per_step", {n_});
}

void StirredTankLiquid::load(const io::H5Reader& r) {
  const auto step = r.get_i64("step");
  if (step.size() != 1 || step[0] < 0) throw io::CorruptFile("restart dataset 'step' is not one non-negative count");
  auto f = r.get_f64("populations");
  if (std::int64_t(f.size()) != 19 * lattice_.grid().n())
    throw io::CorruptFile(fmt::format("restart dataset 'populations' has {} values, this tank needs {}", f.size(),
                                      19 * lattice_.grid().n()));
  const auto n = r.get_f64("revolutions_per_step");
  if (n.size() != 1 || n[0] != n_)
    throw io::CorruptFile(fmt::format("restart dataset 'revolutions_per_step' is not this tank's {:.17g}", n_));
  lattice_.set_populations(std::move(f));
  bare_ready_ = false;
  step_ = step[0];
}

double StirredTankLiquid::power_number() const { return power_number_of(impeller_.drive_torque); }

double StirredTankLiquid::power_number_of(double torque) const {
  const double D = g_.D();
  return 2.0 * M_PI * torque / (n_ * n_ * std::pow(D, 5));
}

double StirredTankLiquid::liquid_mass() const {
  double m = 0;
  for_each_liquid_cell([&](std::int64_t i) { m += lattice_.rho()[i]; });
  return m;
}

double StirredTankLiquid::max_speed() const {
  const auto &ux = lattice_.ux(), &uy = lattice_.uy(), &uz = lattice_.uz();
  double m = 0;
  for_each_liquid_cell([&](std::int64_t i) { m = std::max(m, ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i]); });
  return std::sqrt(m);
}

double StirredTankLiquid::kinetic_energy() const {
  const auto &ux = lattice_.ux(), &uy = lattice_.uy(), &uz = lattice_.uz();
  double e = 0;
  for_each_liquid_cell([&](std::int64_t i) { e += 0.5 * lattice_.rho()[i] * (ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i]); });
  return e;
}

void StirredTankLiquid::momentum(const double* phi_c, double out[3]) const {
  const auto &rho = lattice_.rho(), &ux = lattice_.ux(), &uy = lattice_.uy(), &uz = lattice_.uz();
  double px = 0, py = 0, pz = 0;
  for_each_liquid_cell([&](std::int64_t i) {
    const double m = (phi_c ? phi_c[i] : 1.0) * rho[i];
    px += m * ux[i], py += m * uy[i], pz += m * uz[i];
  });
  out[0] = px, out[1] = py, out[2] = pz;
}

}  // namespace slurry
