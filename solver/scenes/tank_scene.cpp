#include "scenes/tank_scene.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "coupling/driven_surface.hpp"
#include "io/h5archive.hpp"
#include "io/snapshot.hpp"

namespace slurry {

namespace {
TankGeometry geometry_of(const RunSpec& s) {
  TankGeometry g;
  g.W = s.tank_side;
  return g;
}
constexpr double kSpeedGuard = 0.25;  // as the box's numerics.speed_guard default: |u| that stops a run
}  // namespace

LatticeUnits derive_tank_units(const RunSpec& s) {
  if (s.snapshot_every > 0)
    throw SpecError(fmt::format("run.snapshot_every = {}: the stirred tank writes its snapshots at tank.snapshot_revolutions "
                                "(a list, e.g. [1, 4, 16, 40]); run.snapshot_every must be 0 for it", s.snapshot_every));
  const TankGeometry g = geometry_of(s);
  LatticeUnits lu;
  lu.nx = g.W + 1, lu.ny = g.W + 1, lu.nz = g.H() + 1;
  lu.n_cells = std::int64_t(lu.nx) * lu.ny * lu.nz;
  const double n = tank_revolutions_per_step(g, s.tank_tip_speed);
  lu.nu = tank_viscosity(g, s.tank_reynolds, s.tank_tip_speed);
  lu.tau = 0.5 + 3.0 * lu.nu;
  lu.u_inf = s.tank_tip_speed;  // the velocity scale: the tip speed
  lu.d = g.D();                 // the length scale: the impeller diameter
  lu.steps_per_time_unit = 1.0 / n;  // steps per revolution
  lu.total_steps = std::llround(s.duration * lu.steps_per_time_unit);
  auto interval = [&](double t) { return std::max<std::int64_t>(1, std::llround(t * lu.steps_per_time_unit)); };
  lu.sample_interval = interval(s.sample_every);
  lu.restart_interval = interval(s.restart_every);
  // populations (19 doubles, padded), rho, u, the force field and bare velocity (7 more per cell)
  lu.memory_bytes = double(lu.n_cells) * (19 + 4 + 6) * 8.0;
  try {  // the scene's own refusals (stability limits, sizes) as spec errors
    check_tank_parameters(g, s.tank_reynolds, s.tank_tip_speed, s.tank_smagorinsky);
    for (double r : s.tank_snapshot_revolutions)
      if (r > s.duration)
        throw std::invalid_argument(fmt::format("tank.snapshot_revolutions: {} is past run.duration = {} revolutions "
                                                "(allowed: entries in (0, run.duration])", r, s.duration));
    if (s.tank_solids_fraction > 0 && std::isinf(s.lambda_over_d))
      throw std::invalid_argument("numerics.lambda_over_d = inf: uniform mapping has no walls; the tank's particles need a "
                                  "local kernel (allowed: a finite lambda_over_d)");
    if (s.tank_solids_fraction > 0 && s.drag_undisturbed)
      throw std::invalid_argument("physics.drag.velocity = undisturbed: not built for the tank (its response coefficient is "
                                  "the periodic box's); allowed: interpolated");
    if (s.tank_solids_fraction > 0 && s.resolved_coupling)
      throw std::invalid_argument("physics.coupling = resolved: the tank's particles are unresolved (allowed: unresolved)");
    if (s.tank_solids_fraction > 0 && s.rotation)
      throw std::invalid_argument("physics.rotation = true: the tank's particles do not rotate yet (its vorticity is the "
                                  "periodic box's; docs/tank.md); set it false for the tank");
    if (s.tank_solids_fraction > 0) {
      const TankSuspensionUnits u = derive_tank_suspension(g, s.tank_reynolds, s.tank_tip_speed, tank_suspension_parameters(s));
      lu.n_particles = u.n_particles;
      lu.rho_s = s.tank_density_ratio, lu.g = u.g, lu.particle_mass = u.particle_mass, lu.contact_stiffness = u.contact_stiffness;
      lu.lambda = s.lambda_over_d * u.d;
      lu.solids_fraction = double(u.n_particles) * M_PI * u.d * u.d * u.d / 6.0 / (double(g.W) * g.W * g.H());
      // the coupling's phi, phi_c, previous phi_c and force (6 per cell; the bare velocity is the
      // liquid's), and the box's per-particle model at the bed's fraction (the densest packing the
      // particles are in). A run's peak RSS is higher by the packing's scratch (W 64: 282 MB
      // measured against 151 MB estimated; W 110: 1.23 GB against 0.75 GB).
      lu.memory_bytes += double(lu.n_cells) * 6 * 8.0 +
                         double(u.n_particles) * unresolved_particle_bytes(lu.lambda, s.tank_bed_fraction, s.contacts, s.lubrication, false);
    }
  } catch (const std::invalid_argument& e) {
    throw SpecError(fmt::format("tank.*: {}", e.what()));
  }
  return lu;
}

TankSuspensionParameters tank_suspension_parameters(const RunSpec& s) {
  TankSuspensionParameters p;
  p.solids_fraction = s.tank_solids_fraction, p.shields = s.tank_shields, p.d_over_D = s.tank_d_over_D;
  p.density_ratio = s.tank_density_ratio, p.bed_fraction = s.tank_bed_fraction;
  p.lambda_over_d = s.lambda_over_d, p.max_solids_fraction_cell = s.max_solids_fraction_cell;
  p.contact_time_steps = s.contact_time_steps, p.drag_beta = s.drag_beta, p.superficial_re = s.drag_superficial_re;
  p.contacts = s.contacts, p.lubrication = s.lubrication, p.seed = s.seed, p.max_weight_overlap = s.max_weight_overlap;
  p.mass_remedy = s.mass_remedy;
  return p;
}

std::string tank_units_json(const RunSpec& s, const LatticeUnits& lu) {
  const TankGeometry g = geometry_of(s);
  std::string particles;
  if (s.tank_solids_fraction > 0) {
    const TankSuspensionUnits u = derive_tank_suspension(g, s.tank_reynolds, s.tank_tip_speed, tank_suspension_parameters(s));
    const double ar = std::pow(s.tank_reynolds * s.tank_d_over_D, 2) / s.tank_shields;
    particles = fmt::format(", \"d_lattice\": {:.6g}, \"solids_fraction\": {:.6g}, \"g_lattice\": {:.6g}, \"archimedes\": {:.4g}, "
                            "\"particle_reynolds\": {:.4g}, \"contact_stiffness_lattice\": {:.6g}, \"bed_height_cells\": {:.4g}, "
                            "\"suspended_above_cells\": {:.4g}, \"lambda_lattice\": {:.6g}, \"bed_weight_overlap_d\": {:.4g}, "
                            "\"impact_overlap_d\": {:.4g}",
                            u.d, lu.solids_fraction, u.g, ar, u.particle_reynolds, u.contact_stiffness, u.bed_height,
                            u.suspended_height, lu.lambda, u.bed_weight_overlap,
                            // two particles closing head-on at the tip speed: v / omega, omega = sqrt(2) pi / t_c (reduced mass m/2)
                            s.tank_tip_speed * s.contact_time_steps / (std::sqrt(2.0) * M_PI * u.d));
  }
  return fmt::format(
      "{{\"scene\": \"stirred_tank\", \"cells\": [{}, {}, {}], \"n_cells\": {}, \"particles\": {}, \"tank_side_cells\": {}, "
      "\"liquid_height_cells\": {}, \"impeller_diameter_cells\": {:.6g}, \"impeller_markers\": {}, \"tau\": {:.6f}, "
      "\"nu_lattice\": {:.6g}, \"tip_speed_lattice\": {}, \"lattice_reynolds_tip\": {:.4g}, \"steps_per_revolution\": {:.6g}, "
      "\"total_steps\": {}, \"smagorinsky\": {}, \"memory_bytes\": {:.0f}, "
      "\"modules\": [\"lattice\", \"walls\", \"impeller\"{}{}]{}}}",
      lu.nx, lu.ny, lu.nz, lu.n_cells, lu.n_particles, g.W, g.H(), g.D(), pitched_blade_impeller(g).size(), lu.tau, lu.nu,
      s.tank_tip_speed, s.tank_tip_speed / lu.nu, lu.steps_per_time_unit, lu.total_steps, s.tank_smagorinsky,
      lu.memory_bytes, s.tank_smagorinsky > 0 ? ", \"smagorinsky\"" : "",
      s.tank_solids_fraction > 0 ? fmt::format(", \"coupling\", \"wall_contacts\", \"impeller_contacts\"{}{}{}",
                                               s.contacts ? ", \"contacts\"" : "", s.lubrication ? ", \"lubrication\"" : "",
                                               s.mass_remedy ? ", \"mass_remedy\"" : "")
                                 : std::string(),
      particles);
}

TankScene::TankScene(const RunSpec& spec, const LatticeUnits& lu)
    : spec_(spec), lu_(lu), tank_(geometry_of(spec), spec.tank_reynolds, spec.tank_tip_speed, spec.tank_smagorinsky) {
  if (spec.tank_solids_fraction > 0) particles_.emplace(tank_, tank_suspension_parameters(spec));
  for (double r : spec.tank_snapshot_revolutions) snapshot_steps_.push_back(std::llround(r * lu.steps_per_time_unit));
}

bool TankScene::snapshot_due() const {
  return std::binary_search(snapshot_steps_.begin(), snapshot_steps_.end(), tank_.steps());
}

void TankScene::write_snapshot(const std::string& dir) const {
  const Lattice& L = tank_.lattice();
  const auto& gr = L.grid();
  const std::size_t n = std::size_t(gr.n());
  const double v = spec_.tank_tip_speed;
  std::vector<double> ux(n, 0.0), uy(n, 0.0), uz(n, 0.0), phi(n, 0.0);
  for (int z = 1; z < gr.nz; ++z)
    for (int y = 1; y < gr.ny; ++y)
      for (int x = 1; x < gr.nx; ++x) {
        const auto i = gr.index(x, y, z);
        ux[i] = L.ux()[i] / v, uy[i] = L.uy()[i] / v, uz[i] = L.uz()[i] / v;
        if (particles_) phi[i] = particles_->coupling().solids_fraction()[i];
      }
  const Particles* p = particles_ ? &particles_->particles() : nullptr;
  const std::size_t N = p ? p->size() : 0;
  const double d = p ? p->diameter : 1.0;
  std::vector<double> px(N), py(N), pz(N), pux(N), puy(N), puz(N);
  for (std::size_t k = 0; k < N; ++k) {  // snapshot row i is particle id i
    const auto i = std::size_t(p->id[k]);
    px[i] = p->x[k] / d, py[i] = p->y[k] / d, pz[i] = p->z[k] / d;
    pux[i] = p->ux[k] / v, puy[i] = p->uy[k] / v, puz[i] = p->uz[k] / v;
  }
  io::SnapshotFields f{gr.nx, gr.ny, gr.nz, 1.0 / d, ux.data(), uy.data(), uz.data(), phi.data(), N,
                       px.data(), py.data(), pz.data(), pux.data(), puy.data(), puz.data(), 1.0};
  io::write_snapshot(dir, tank_.steps(), tank_.revolutions(), f);
}

void TankScene::initialise() {
  if (particles_) particles_->initialise();
  mass0_ = liquid_mass();
}

void TankScene::step_as_scheduled() {
  if (particles_) {
    particles_->step(tank_, true);
    if (auto e = particles_->escaped(); !e.empty()) failure_ = fmt::format("{} at step {}", e, tank_.steps());
  } else {
    tank_.step();
  }
  // Np: the drive torque on the liquid plus the impeller's contacts on the particles (their share logged apart)
  const double np_contacts = particles_ ? tank_.power_number_of(particles_->impeller_contact_torque()) : 0.0;
  np_since_row_ += tank_.power_number() + np_contacts, np_contacts_since_row_ += np_contacts, ++steps_since_row_;
  if (lu_.sample_due(tank_.steps()) || tank_.steps() % lu_.restart_interval == 0) {
    const double m = max_speed_ = tank_.max_speed();  // the row of this step reuses it
    max_speed_step_ = tank_.steps();
    if (!std::isfinite(m) || m > kSpeedGuard)
      failure_ = fmt::format("max |u| = {:.4g} (lattice units) at step {}: past the speed guard {}", m, tank_.steps(), kSpeedGuard);
  }
}

std::string TankScene::sample_row() {
  const double ke = tank_.kinetic_energy();
  const double v = spec_.tank_tip_speed, W = spec_.tank_side;
  const double np = steps_since_row_ > 0 ? np_since_row_ / double(steps_since_row_) : tank_.power_number();
  const double np_contacts = steps_since_row_ > 0 ? np_contacts_since_row_ / double(steps_since_row_) : 0.0;
  np_since_row_ = 0, np_contacts_since_row_ = 0, steps_since_row_ = 0;
  double mom[3];
  tank_.momentum(particles_ ? particles_->coupling().liquid_fraction().data() : nullptr, mom);
  if (particles_) {
    const Particles& p = particles_->particles();
    for (std::size_t k = 0; k < p.size(); ++k) mom[0] += p.mass * p.ux[k], mom[1] += p.mass * p.uy[k], mom[2] += p.mass * p.uz[k];
  }
  const double mom_unit = v * W * W * W;
  std::string row = fmt::format("{:.6f},{},{:.9e},{:.9e},{:.12e},{:.6e},{:.6e},{:.6e},{:.6e}", tank_.revolutions(), tank_.steps(),
                                np, ke / (0.5 * v * v * W * W * W), mass0_ > 0 ? liquid_mass() / mass0_ : 1.0,
                                (max_speed_step_ == tank_.steps() ? max_speed_ : tank_.max_speed()) / v,
                                mom[0] / mom_unit, mom[1] / mom_unit, mom[2] / mom_unit);
  if (particles_) {
    const TankParticleSample p = particles_->sample();
    row += fmt::format(",{:.6f},{:.6f},{:.6f},{:.6f},{:.6e},{:.6e},{:.9e}", p.suspended_fraction, p.cloud_height,
                       p.mean_height, p.floor_fraction, p.max_overlap_d, p.mass_correction, np_contacts);
  }
  return row + "\n";
}

std::string TankScene::timing_report() const {
  if (!particles_) return "(the tank reports no module times yet)";
  const NeighbourSearch& n = particles_->neighbour_search();
  return fmt::format("{} (lattice: the impeller's forcing and the lattice step); neighbour list searched in {} of {} steps",
                     module_shares(particles_->timings()), n.searches(), n.updates());
}

void TankScene::save(io::H5Writer& w) const {
  tank_.save(w);
  if (particles_) particles_->save(w);
  w.put("row_accumulators", {np_since_row_, double(steps_since_row_), mass0_, np_contacts_since_row_});
}

void TankScene::load(const io::H5Reader& r) {
  tank_.load(r);
  if (particles_) particles_->load(r, tank_);
  const auto a = r.get_f64("row_accumulators");
  if (a.size() != 3 && a.size() != 4)  // 3: files of before the contacts' Np share (none pending)
    throw io::CorruptFile("restart dataset 'row_accumulators' has " + std::to_string(a.size()) + " values, expected 4");
  np_since_row_ = a[0], steps_since_row_ = std::int64_t(a[1]), mass0_ = a[2], np_contacts_since_row_ = a.size() > 3 ? a[3] : 0.0;
}

}  // namespace slurry
