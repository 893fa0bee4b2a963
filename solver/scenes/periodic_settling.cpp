#include "scenes/periodic_settling.hpp"

#include <algorithm>
#include <cmath>

#include <omp.h>

#include <fmt/format.h>

#include "coupling/self_response.hpp"
#include "io/h5archive.hpp"
#include "parallel/work_split.hpp"
#include "particles/packing.hpp"

namespace slurry {

PeriodicSettling::PeriodicSettling(const RunSpec& spec, const LatticeUnits& lu)
    : spec_(spec), lu_(lu), lattice_({lu.nx, lu.ny, lu.nz}, lu.tau, spec.trt_magic),
      drag_{lu.nu, lu.d, spec.drag_beta, spec.drag_superficial_re} {
  if (lu.resolved) {
    ib_.emplace(LatticeGrid{lu.nx, lu.ny, lu.nz}, lu.d);
    view_.emplace(LatticeGrid{lu.nx, lu.ny, lu.nz}, lu.d, spec.lambda_over_d);
  } else coupling_.emplace(LatticeGrid{lu.nx, lu.ny, lu.nz}, lu.lambda, spec.max_solids_fraction_cell);
  p_.diameter = lu.d;
  p_.mass = lu.particle_mass;
  p_.box[0] = lu.nx, p_.box[1] = lu.ny, p_.box[2] = lu.nz;
  if (spec.contacts || spec.lubrication) neighbours_.emplace(lu.neighbour_cutoff, lu.neighbour_skin);
  if (spec.contacts) contacts_.emplace(SoftSphereContact{lu.contact_stiffness});
  if (spec.lubrication) lubrication_.emplace(Lubrication{lu.nu}), lubrication_->cutoff_gap = lu.lubrication_cutoff_gap;
  const double phi = lu.solids_fraction, vp = M_PI * lu.d * lu.d * lu.d / 6.0;
  // eq. 5: net gravity -(rho_s - rho_m) g V_p e_x with rho_m = phi rho_s + (1 - phi) rho
  net_gravity_ = -(1.0 - phi) * (lu.rho_s - 1.0) * lu.g * vp;
  // resolved: the liquid inside the spheres takes the body force, the mixture's buoyancy phi (rho_s -
  // rho) g V_p, and passes it on through the boundary force; the sphere's own is its whole net weight
  if (lu.resolved) net_gravity_ = -(lu.rho_s - 1.0) * lu.g * vp;
  liquid_body_force_ = lu.g * phi * (lu.rho_s - 1.0);
  if (spec.drag_undisturbed && coupling_)  // issue 22: the particle's own disturbance, measured on the lattice
    coupling_->set_undisturbed(dilute_self_response(spec.d_over_dx, spec.lambda_over_d, 1.0),
                              std::isinf(lu.lambda) ? 0.0 : exclusion_weight(MappingKernel(lu.lambda), lu.d));
}

void PeriodicSettling::shift_velocity(double vx, double vy, double vz) {
  lattice_.initialise(1.0, vx, vy, vz);
  std::fill(p_.ux.begin(), p_.ux.end(), vx), std::fill(p_.uy.begin(), p_.uy.end(), vy);
  std::fill(p_.uz.begin(), p_.uz.end(), vz);
  measure_initial_state();
  for (int a = 0; a < 3; ++a) momentum0_[a] = prev_momentum_[a] = momentum_[a];
}

void PeriodicSettling::measure_initial_state() {
  const LatticeSums sums = lattice_.field_sums(lattice_sources(last_body_));
  measure_momentum(sums, momentum_, liquid_mass0_);
  liquid_mass_ = liquid_mass0_;
  max_speed_ = max_speed(sums);
}

void PeriodicSettling::initialise() {
  build_random_packing(p_, static_cast<std::size_t>(lu_.n_particles), spec_.seed);
  if (spec_.rotation) {
    for (auto* w : {&p_.wx, &p_.wy, &p_.wz}) w->assign(p_.size(), 0.0);  // angular velocities at rest
    if (coupling_)  // resolved: the torque comes from the boundary force, not the vorticity
      vort_x_.assign(lu_.n_cells, 0.0), vort_y_.assign(lu_.n_cells, 0.0), vort_z_.assign(lu_.n_cells, 0.0);
  }
  lattice_.initialise(1.0, 0, 0, 0);
  if (coupling_) coupling_->set_has_previous(false), coupling_->map_solids_fraction(p_);
  measure_initial_state();
  total_mass_ = liquid_mass0_ + p_.mass * double(p_.size());
  step_ = 0;
}

LatticeSources PeriodicSettling::lattice_sources(const double body[3]) const {
  LatticeSources src;
  for (int a = 0; a < 3; ++a) src.body_force[a] = body[a];
  if (ib_) {  // the boundary force on every cell; no liquid fraction, no mass source
    src.force_x = ib_->force_x(), src.force_y = ib_->force_y(), src.force_z = ib_->force_z();
    src.mass_source = false;
    return src;
  }
  src.force_x = coupling_->force_x(), src.force_y = coupling_->force_y(), src.force_z = coupling_->force_z();
  src.liquid_fraction = coupling_->liquid_fraction().data();  // weighs the liquid sums
  src.mass_source = !coupling_->uniform();  // uniform mapping: phi_c constant, the mass source vanishes exactly
  if (src.mass_source) src.liquid_fraction_prev = coupling_->liquid_fraction_prev().data();
  if (src.mass_source && spec_.mass_remedy) src.mass_correction = mass_correction_;
  return src;
}

void PeriodicSettling::measure_momentum(const LatticeSums& liquid, double out[3], double& liquid_mass) const {
  // Liquid momentum at the end of the step, like the particles': the lattice sums add the half of
  // the step's force that the collision's velocity (Guo) does not carry.
  double px = 0, py = 0, pz = 0;
  for (std::size_t k = 0; k < p_.size(); ++k) px += p_.ux[k], py += p_.uy[k], pz += p_.uz[k];
  out[0] = liquid.momentum[0] + p_.mass * px, out[1] = liquid.momentum[1] + p_.mass * py;
  out[2] = liquid.momentum[2] + p_.mass * pz;
  liquid_mass = liquid.mass;
}

void PeriodicSettling::rotate() {
  // vorticity of the liquid by central differences, interpolated with the kernel; torque of Sec. 2.5
  const int nx = lu_.nx, ny = lu_.ny, nz = lu_.nz;
  const LatticeGrid g{nx, ny, nz};
  const auto &ux = lattice_.ux(), &uy = lattice_.uy(), &uz = lattice_.uz();
#pragma omp parallel for schedule(static)
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const int xp = (x + 1) % nx, xm = (x + nx - 1) % nx, yp = (y + 1) % ny, ym = (y + ny - 1) % ny;
        const int zp = (z + 1) % nz, zm = (z + nz - 1) % nz;
        const auto i = g.index(x, y, z);
        vort_x_[i] = 0.5 * (uz[g.index(x, yp, z)] - uz[g.index(x, ym, z)] - uy[g.index(x, y, zp)] + uy[g.index(x, y, zm)]);
        vort_y_[i] = 0.5 * (ux[g.index(x, y, zp)] - ux[g.index(x, y, zm)] - uz[g.index(xp, y, z)] + uz[g.index(xm, y, z)]);
        vort_z_[i] = 0.5 * (uy[g.index(xp, y, z)] - uy[g.index(xm, y, z)] - ux[g.index(x, yp, z)] + ux[g.index(x, ym, z)]);
      }
  std::vector<double> ox(p_.size()), oy(p_.size()), oz(p_.size());
  coupling_->interpolate_field(vort_x_, ox);
  coupling_->interpolate_field(vort_y_, oy);
  coupling_->interpolate_field(vort_z_, oz);
  // I dw/dt = pi rho nu d^3 (omega/2 - w_p), I = pi rho_s d^5 / 60: exact relaxation over one step
  const double d = lu_.d, inertia = M_PI * lu_.rho_s * std::pow(d, 5) / 60.0;
  const double a = std::exp(-M_PI * lu_.nu * d * d * d / inertia);
  for (std::size_t k = 0; k < p_.size(); ++k) {
    p_.wx[k] = 0.5 * ox[k] + (p_.wx[k] - 0.5 * ox[k]) * a;
    p_.wy[k] = 0.5 * oy[k] + (p_.wy[k] - 0.5 * oy[k]) * a;
    p_.wz[k] = 0.5 * oz[k] + (p_.wz[k] - 0.5 * oz[k]) * a;
  }
}

void PeriodicSettling::contact_forces(ModuleClock& clock) {
  std::fill(p_.fx.begin(), p_.fx.end(), net_gravity_);
  std::fill(p_.fy.begin(), p_.fy.end(), 0.0);
  std::fill(p_.fz.begin(), p_.fz.end(), 0.0);
  if (neighbours_) neighbours_->update(p_, SpatialOrder::due(step_));  // a search after each re-sort
  if (lubrication_) u0x_ = p_.ux, u0y_ = p_.uy, u0z_ = p_.uz;  // start-of-step velocities
  clock.lap(Module::neighbour_search);
  if (contacts_) max_overlap_since_row_ = std::max(max_overlap_since_row_, (*contacts_)(p_, *neighbours_));
  clock.lap(Module::contacts);
}

void PeriodicSettling::step(bool keep_fields) {
  if (ib_) return step_resolved(keep_fields);
  const std::size_t N = p_.size();
  ModuleClock clock(timings_);
  WorkSplit::instance().adapt(omp_get_max_threads());  // from the last step's interpolation times
  if (SpatialOrder::due(step_)) order_.sort(p_);  // storage follows space: each thread's own particles
  clock.lap(Module::spatial_sort);
  clipped_since_row_ += coupling_->map_solids_fraction(p_);                  // phi, phi_c (eq. 10)
  clock.lap(Module::map_volume);
  lattice_.bare_velocity(u_bare_x_, u_bare_y_, u_bare_z_);  // j/rho at the start of the step
  clock.lap(Module::lattice_moments);
  coupling_->interpolate(p_, u_bare_x_, u_bare_y_, u_bare_z_);              // u, phi at particles
  clock.lap(Module::interpolate);
  contact_forces(clock);  // net weight, contacts; the start-of-step velocities for lubrication
  const double body[3] = {liquid_body_force_ + correction_[0], correction_[1], correction_[2]};
  coupling_->apply_drag(p_, drag_, 1.0, body);           // eq. 5 with F_h = F_D (eq. 8), implicit
  self_correction_since_row_ += coupling_->mean_self_fraction(), ++steps_since_row_;
  clock.lap(Module::drag);
  if (lubrication_) (*lubrication_)(p_, *neighbours_, 1.0, u0x_, u0y_, u0z_);  // radial, all lubricated pairs together (implicit, order-free)
  clock.lap(Module::lubrication);
  coupling_->spread_drag();                              // -F_D to the lattice (eq. 4)
  clock.lap(Module::spread_force);

  lattice_.step(lattice_sources(body), keep_fields || spec_.rotation);  // rotation reads u
  for (int a = 0; a < 3; ++a) last_body_[a] = body[a];
  clock.lap(Module::lattice);
  if (spec_.rotation) rotate();
  clock.lap(Module::rotation);
#pragma omp parallel
  {
    std::int64_t k0, k1;
    my_range(std::int64_t(N), k0, k1);  // the thread's own particles (WorkSplit)
    for (std::int64_t k = k0; k < k1; ++k) {  // eq. 7
      p_.x[k] = wrap(p_.x[k] + p_.ux[k], p_.box[0]);
      p_.y[k] = wrap(p_.y[k] + p_.uy[k], p_.box[1]);
      p_.z[k] = wrap(p_.z[k] + p_.uz[k], p_.box[2]);
    }
  }
  coupling_->end_step();
  ++step_;
  clock.lap(Module::integrate);
  end_step(clock);
}

void PeriodicSettling::step_resolved(bool keep_fields) {
  const std::size_t N = p_.size();
  ModuleClock clock(timings_);
  WorkSplit::instance().adapt(omp_get_max_threads());
  if (SpatialOrder::due(step_)) order_.sort(p_);
  clock.lap(Module::spatial_sort);
  lattice_.bare_velocity(u_bare_x_, u_bare_y_, u_bare_z_);  // j/rho at the start of the step
  clock.lap(Module::lattice_moments);
  contact_forces(clock);
  // Newton for the excess mass (rho_s - rho) V_p (Uhlmann 2005's rigid-body approximation of the
  // liquid inside): net weight and contacts first, then the boundary force, implicitly with the
  // liquid (ImmersedBoundary::force)
  const double m = p_.mass, inertia = m * lu_.d * lu_.d / 10.0;
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < std::int64_t(N); ++k)
    p_.ux[k] += p_.fx[k] / m, p_.uy[k] += p_.fy[k] / m, p_.uz[k] += p_.fz[k] / m;
  clock.lap(Module::integrate);
  const double body[3] = {liquid_body_force_ + correction_[0], correction_[1], correction_[2]};
  ib_->force(p_, u_bare_x_, u_bare_y_, u_bare_z_, body, 1.0 / m, 1.0 / inertia);  // no slip at the markers
  clock.lap(Module::immersed_boundary);
  lattice_.step(lattice_sources(body), keep_fields);
  for (int a = 0; a < 3; ++a) last_body_[a] = body[a];
  clock.lap(Module::lattice);
  if (lubrication_) (*lubrication_)(p_, *neighbours_, 1.0, u0x_, u0y_, u0z_);  // below the grid scale only
  clock.lap(Module::lubrication);
#pragma omp parallel for schedule(static)
  for (std::int64_t k = 0; k < std::int64_t(N); ++k) {
    p_.x[k] = wrap(p_.x[k] + p_.ux[k], p_.box[0]);
    p_.y[k] = wrap(p_.y[k] + p_.uy[k], p_.box[1]);
    p_.z[k] = wrap(p_.z[k] + p_.uz[k], p_.box[2]);
  }
  ++step_;
  clock.lap(Module::integrate);
  end_step(clock);
}

const std::vector<double>& PeriodicSettling::solids_fraction_field() {
  if (coupling_) return coupling_->solids_fraction();
  ib_->liquid_fraction(p_, liquid_);
  solids_.resize(liquid_.size());
  for (std::size_t i = 0; i < liquid_.size(); ++i) solids_[i] = 1.0 - liquid_[i];
  return solids_;
}

double PeriodicSettling::forced_volume() const {
  if (ib_) return double(lu_.n_cells);  // the lattice's every cell: the spheres hold liquid too
  double liquid_volume = 0;
  for (double v : coupling_->liquid_fraction()) liquid_volume += v;
  return liquid_volume;
}

void PeriodicSettling::end_step(ModuleClock& clock) {
  double mom[3], lm;
  measure_momentum(lattice_.sums(), mom, lm);
  if (spec_.mass_remedy && coupling_ && !coupling_->uniform()) {
    // Liquid mass (issue 21): the discrete mass source (backward-Euler d phi_c/dt, central grad phi_c)
    // does not match the link-wise streaming flux, and sum phi_c rho drifts (+0.5-2.5% over 150
    // d/u_inf at the base case). The next step adds to every cell the density that brings the sum back
    // to its initial value (a uniform relative density change at rest: no momentum, a uniform pressure
    // shift of ~1e-6 a step); what this step added is logged.
    mass_correction_since_row_ += mass_correction_;  // this step's: relative to the liquid mass
    mass_correction_ = liquid_mass0_ / lm - 1.0;
  }
  if (spec_.momentum_remedy) {
    // The liquid body force is whatever keeps the box momentum at zero (PHYSICS.md Sec. 5): the
    // impulse c of the coming step cancels the momentum now and the drift expected over the step,
    // estimated from the last steps (d_n = P_n+1 - P_n - c_n, smoothed). A plain deadbeat c = -P
    // would always leave one step of drift behind.
    const double liquid_volume = forced_volume();
    // the impulse this step's correction gave the liquid: its force density on this step's liquid volume
    correction_since_row_ += correction_[0] * liquid_volume;
    for (int a = 0; a < 3; ++a) {
      const double applied = correction_[a] * liquid_volume;
      const double d = mom[a] - prev_momentum_[a] - applied;
      drift_[a] = have_drift_ ? drift_[a] + 0.1 * (d - drift_[a]) : d;
      correction_[a] = (momentum0_[a] - mom[a] - drift_[a]) / liquid_volume;
      prev_momentum_[a] = mom[a];
    }
    have_drift_ = true;
    last_liquid_volume_ = liquid_volume;
  }
  for (int a = 0; a < 3; ++a) momentum_[a] = mom[a];
  liquid_mass_ = lm;
  // guards: NaN anywhere, or a speed beyond the incompressibility limit
  max_speed_ = max_speed(lattice_.sums());
  const double umax2 = max_speed_ * max_speed_;
  if (!std::isfinite(umax2) || !std::isfinite(lm) || !std::isfinite(mom[0]))
    failure_ = fmt::format("NaN in the liquid or particle velocities at step {}", step_);
  else if (std::sqrt(umax2) > spec_.speed_guard)
    failure_ = fmt::format("speed guard: max |u| = {:.4g} Delta/Delta_t exceeds numerics.speed_guard = {} at step {}",
                           std::sqrt(umax2), spec_.speed_guard, step_);
  clock.lap(Module::diagnostics);
}

PeriodicSettling::Memory PeriodicSettling::memory() const {
  auto bytes = [](const std::vector<double>& v) { return double(v.capacity() * sizeof(double)); };
  const double n = double(lu_.n_cells), N = double(std::max<std::size_t>(1, p_.size()));
  Memory m;
  m.lattice_per_cell = double(lattice_.bytes()) / n;
  m.coupling_per_cell = double(coupling_ ? coupling_->cell_bytes() : ib_->cell_bytes() + bytes(liquid_) + view_->bytes()) / n;
  m.scene_per_cell = (bytes(u_bare_x_) + bytes(u_bare_y_) + bytes(u_bare_z_) + bytes(vort_x_) + bytes(vort_y_) +
                      bytes(vort_z_)) / n;
  double particles = 0;
  for (const auto* v : p_.arrays()) particles += bytes(*v);
  particles += double(coupling_ ? coupling_->particle_bytes() : ib_->particle_bytes()) + bytes(u0x_) + bytes(u0y_) + bytes(u0z_);
  particles += double(p_.id.capacity() * sizeof(std::int64_t) + order_.bytes());
  if (neighbours_) particles += double(neighbours_->bytes());
  if (lubrication_) particles += double(lubrication_->bytes());
  m.per_particle = particles / N;
  m.pairs_per_particle = neighbours_ ? double(neighbours_->pairs().size()) / N : 0.0;
  return m;
}

std::string module_shares(const ModuleTimings& t) {
  double total = 0;
  for (double x : t.seconds) total += x;
  std::string out;
  for (int m = 0; m < kModules; ++m) {
    if (t.seconds[m] == 0.0) continue;
    out += fmt::format("{}{} {:.1f}%", out.empty() ? "" : ", ", kModuleNames[m], 100.0 * t.seconds[m] / total);
  }
  return out;
}

std::string PeriodicSettling::timing_report() const {
  std::string out = module_shares(timings_);
  if (neighbours_ && neighbours_->updates() > 0)
    out += fmt::format("; neighbour list searched in {} of {} steps", neighbours_->searches(), neighbours_->updates());
  return out;
}

double PeriodicSettling::max_speed(const LatticeSums& liquid) const {
  double umax2 = liquid.max_speed_sq;
  for (std::size_t k = 0; k < p_.size(); ++k)
    umax2 = std::max(umax2, p_.ux[k] * p_.ux[k] + p_.uy[k] * p_.uy[k] + p_.uz[k] * p_.uz[k]);
  return std::sqrt(umax2);  // a NaN velocity may slip past std::max: the caller checks the momentum sum
}

Sample PeriodicSettling::sample() {
  Sample s{};
  s.step = step_;
  s.t = double(step_) / lu_.steps_per_time_unit;
  if (ib_) ib_->liquid_fraction(p_, liquid_);  // resolved: the cells' liquid volume, from the spheres
  const double* phic = ib_ ? liquid_.data() : coupling_->liquid_fraction().data();
  const auto &ux = lattice_.ux(), &uy = lattice_.uy(), &uz = lattice_.uz();
  double w = 0, sx = 0, sxx = 0, syy = 0, szz = 0;
  // The liquid statistics need the fields of the last collision: the driver keeps them on the steps
  // it samples. A row taken after any other step (the last row of a diverged run) has NaN there.
  // Fluctuations about the mean in two passes (centred): a uniform field gives 0 to round-off of the
  // mean, not the ~1e-8 u_inf that sqrt(<u^2> - <u>^2) leaves.
  if (!lattice_.fields_current()) w = sx = sxx = syy = szz = NAN;
  else {
    for (std::int64_t i = 0; i < lu_.n_cells; ++i) w += phic[i], sx += phic[i] * ux[i];  // weighted by phi_c
    const double m = sx / w;
    for (std::int64_t i = 0; i < lu_.n_cells; ++i)
      sxx += phic[i] * (ux[i] - m) * (ux[i] - m), syy += phic[i] * uy[i] * uy[i], szz += phic[i] * uz[i] * uz[i];
  }
  const double U = lu_.u_inf, phi = lu_.solids_fraction;
  const double mux = sx / w;
  s.ux = std::sqrt(sxx / w) / U;
  s.uy = std::sqrt(syy / w) / U, s.uz = std::sqrt(szz / w) / U;
  const double N = double(p_.size());
  double px = 0, pxx = 0, pyy = 0, pzz = 0, seen = 0;
  // resolved: the analogue of the unresolved interpolated u_seen, the liquid coarse-grained onto cells
  // of side ~d (the unresolved grid at d = Delta) and interpolated with the kernel of half width
  // lambda_over_d x d (UnresolvedView)
  std::vector<double> filtered;
  if (view_ && lattice_.fields_current()) view_->velocity_x(p_, liquid_, ux.data(), filtered);
  const std::vector<double>& seen_x = ib_ ? filtered : coupling_->u_seen_x;
  for (std::size_t k = 0; k < p_.size(); ++k) {
    px += p_.ux[k], pyy += p_.uy[k] * p_.uy[k], pzz += p_.uz[k] * p_.uz[k];
    seen += seen_x.empty() ? 0.0 : seen_x[k];
  }
  const double mpx = px / N;
  for (std::size_t k = 0; k < p_.size(); ++k) pxx += (p_.ux[k] - mpx) * (p_.ux[k] - mpx);
  s.upx = std::sqrt(pxx / N) / U;
  s.upy = std::sqrt(pyy / N) / U, s.upz = std::sqrt(pzz / N) / U;
  s.us = (1.0 - phi) * std::abs(mux - mpx) / U;
  s.us_seen = (1.0 - phi) * std::abs(seen / N - mpx) / U;
  s.mean_ux = mux / U, s.mean_upx = mpx / U;
  // momentum, liquid mass and the largest speed were measured at the end of the step
  for (int a = 0; a < 3; ++a) s.momentum[a] = (momentum_[a] - momentum0_[a]) / (total_mass_ * U);
  s.momentum_correction_x = correction_since_row_ / (total_mass_ * U);
  s.mass_correction = mass_correction_since_row_;
  s.self_correction = steps_since_row_ > 0 ? self_correction_since_row_ / double(steps_since_row_) : 0.0;
  self_correction_since_row_ = 0, steps_since_row_ = 0;
  s.liquid_mass = liquid_mass_ / liquid_mass0_;
  s.max_u_lattice = max_speed_;
  s.max_overlap_d = max_overlap_since_row_;
  s.clipped_cells = clipped_since_row_;
  correction_since_row_ = 0, max_overlap_since_row_ = 0, clipped_since_row_ = 0, mass_correction_since_row_ = 0;
  return s;
}

void PeriodicSettling::save(io::H5Writer& w) const {
  w.put_i64("step", {step_});
  w.put("populations", lattice_.populations());
  // no rho, u: the next step computes them from the populations (files that have them still load)
  if (coupling_) {  // resolved: the boundary force is recomputed from the populations and spheres
    w.put("liquid_fraction_prev", coupling_->liquid_fraction_prev());
    w.put("force_x", coupling_->force_x(), lu_.n_cells), w.put("force_y", coupling_->force_y(), lu_.n_cells);
    w.put("force_z", coupling_->force_z(), lu_.n_cells);
  }
  w.put("px", p_.x), w.put("py", p_.y), w.put("pz", p_.z);
  w.put("pux", p_.ux), w.put("puy", p_.uy), w.put("puz", p_.uz);
  if (spec_.rotation) w.put("pwx", p_.wx), w.put("pwy", p_.wy), w.put("pwz", p_.wz);
  w.put("correction", std::vector<double>(correction_, correction_ + 3));
  w.put("accumulators", {correction_since_row_, max_overlap_since_row_, liquid_mass0_, total_mass_});
  w.put("remedy", {prev_momentum_[0], prev_momentum_[1], prev_momentum_[2], drift_[0], drift_[1], drift_[2],
                   last_liquid_volume_, have_drift_ ? 1.0 : 0.0, last_body_[0], last_body_[1], last_body_[2]});
  w.put_i64("clipped_since_row", {clipped_since_row_});
  w.put("mass_remedy", {mass_correction_, mass_correction_since_row_});
  w.put("momentum0", std::vector<double>(momentum0_, momentum0_ + 3));
  w.put("self_correction", {self_correction_since_row_, double(steps_since_row_)});
  w.put_i64("pid", p_.id);  // storage order of the particle arrays above
  if (neighbours_ && !neighbours_->searched_x().empty()) {  // the Verlet list: its search positions
    w.put("neighbour_x", neighbours_->searched_x()), w.put("neighbour_y", neighbours_->searched_y());
    w.put("neighbour_z", neighbours_->searched_z());
  }
}

void PeriodicSettling::load(const io::H5Reader& r) {
  auto expect = [&](const std::vector<double>& v, std::size_t n, const char* name) {
    if (v.size() != n)
      throw io::CorruptFile(fmt::format("restart dataset '{}' has {} values, the spec needs {}", name, v.size(), n));
    return v;
  };
  auto scalar_i64 = [&](const char* name) {  // an empty dataset is a corrupt file, not an out_of_range
    const auto v = r.get_i64(name);
    if (v.size() != 1)
      throw io::CorruptFile(fmt::format("restart dataset '{}' has {} values, expected 1", name, v.size()));
    return v[0];
  };
  const std::size_t n = lu_.n_cells, N = lu_.n_particles;
  step_ = scalar_i64("step");
  lattice_.set_populations(expect(r.get_f64("populations"), 19 * n, "populations"));
  if (coupling_) {
    coupling_->set_liquid_fraction_prev(expect(r.get_f64("liquid_fraction_prev"), n, "liquid_fraction_prev"));
    coupling_->set_has_previous(true);
    coupling_->set_force(expect(r.get_f64("force_x"), n, "force_x"), expect(r.get_f64("force_y"), n, "force_y"),
                        expect(r.get_f64("force_z"), n, "force_z"));
  }
  p_.resize(N, spec_.rotation);
  p_.x = expect(r.get_f64("px"), N, "px"), p_.y = expect(r.get_f64("py"), N, "py"), p_.z = expect(r.get_f64("pz"), N, "pz");
  p_.ux = expect(r.get_f64("pux"), N, "pux"), p_.uy = expect(r.get_f64("puy"), N, "puy");
  p_.uz = expect(r.get_f64("puz"), N, "puz");
  if (spec_.rotation) {
    p_.wx = expect(r.get_f64("pwx"), N, "pwx"), p_.wy = expect(r.get_f64("pwy"), N, "pwy");
    p_.wz = expect(r.get_f64("pwz"), N, "pwz");
    if (coupling_) vort_x_.assign(n, 0.0), vort_y_.assign(n, 0.0), vort_z_.assign(n, 0.0);
  }
  if (r.has("pid")) {  // files written before the spatial sort have none: storage order = id order
    p_.id = r.get_i64("pid");
    std::vector<bool> seen(N, false);
    if (p_.id.size() != N)
      throw io::CorruptFile(fmt::format("restart dataset 'pid' has {} values, the spec needs {}", p_.id.size(), N));
    for (const std::int64_t i : p_.id) {
      if (i < 0 || i >= static_cast<std::int64_t>(N) || seen[i])
        throw io::CorruptFile(fmt::format("restart dataset 'pid' is not a permutation of 0..{} (value {})", N - 1, i));
      seen[i] = true;
    }
  }
  auto c = expect(r.get_f64("correction"), 3, "correction");
  std::copy(c.begin(), c.end(), correction_);
  auto acc = expect(r.get_f64("accumulators"), 4, "accumulators");
  correction_since_row_ = acc[0], max_overlap_since_row_ = acc[1], liquid_mass0_ = acc[2], total_mass_ = acc[3];
  clipped_since_row_ = scalar_i64("clipped_since_row");
  auto rem = expect(r.get_f64("remedy"), 11, "remedy");
  for (int a = 0; a < 3; ++a) last_body_[a] = rem[8 + a];
  for (int a = 0; a < 3; ++a) prev_momentum_[a] = rem[a], drift_[a] = rem[3 + a];
  last_liquid_volume_ = rem[6], have_drift_ = rem[7] != 0.0;
  if (r.has("mass_remedy")) {  // files written before the mass remedy have none: no correction pending
    auto mr = expect(r.get_f64("mass_remedy"), 2, "mass_remedy");
    mass_correction_ = mr[0], mass_correction_since_row_ = mr[1];
  }
  if (r.has("self_correction")) {  // older files: nothing accumulated
    auto sc = expect(r.get_f64("self_correction"), 2, "self_correction");
    self_correction_since_row_ = sc[0], steps_since_row_ = std::int64_t(sc[1]);
  }
  if (r.has("momentum0")) {  // older files: the box started at rest
    auto m0 = expect(r.get_f64("momentum0"), 3, "momentum0");
    std::copy(m0.begin(), m0.end(), momentum0_);
  }
  // the pair list of the run's last search, in its order (files without one: a search next step)
  if (neighbours_ && r.has("neighbour_x"))
    neighbours_->restore(p_, expect(r.get_f64("neighbour_x"), N, "neighbour_x"),
                         expect(r.get_f64("neighbour_y"), N, "neighbour_y"),
                         expect(r.get_f64("neighbour_z"), N, "neighbour_z"));
  if (ib_) return;  // the resolved step reads nothing but the populations and the spheres
  // recompute the interpolation state the next step reads (u_seen used by sample())
  coupling_->map_solids_fraction(p_);
  lattice_.bare_velocity(u_bare_x_, u_bare_y_, u_bare_z_);  // j/rho at the start of the step
  coupling_->interpolate(p_, u_bare_x_, u_bare_y_, u_bare_z_);
}

}  // namespace slurry
