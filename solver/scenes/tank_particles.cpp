#include "scenes/tank_particles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "io/h5archive.hpp"
#include "parallel/work_split.hpp"
#include "particles/packing.hpp"
#include "scenes/lattice_units.hpp"  // schiller_naumann

namespace slurry {

namespace {
double blade_bottom(const TankGeometry& g) {  // height of the blades' lowest point above the floor, cells
  return g.clearance_over_W * g.W - 0.5 * g.blade_height_over_D * g.D() * std::cos(g.pitch_deg * M_PI / 180.0);
}
}  // namespace

TankSuspensionUnits derive_tank_suspension(const TankGeometry& g, double re, double tip, const TankSuspensionParameters& s) {
  TankSuspensionUnits u;
  const double D = g.D(), W = g.W, H = g.H();
  u.d = s.d_over_D * D;
  if (!(u.d >= 0.75 && u.d <= 2.0))
    throw std::invalid_argument(fmt::format("tank.d_over_D = {}: d = {:.4g} cells at D = {:.4g} cells (allowed: d / Delta in "
                                            "[0.75, 2], so d_over_D in [{:.4g}, {:.4g}] at this tank.side_cells)",
                                            s.d_over_D, u.d, D, 0.75 / D, 2.0 / D));
  const double vp = M_PI * u.d * u.d * u.d / 6.0;
  u.n_particles = std::llround(s.solids_fraction * W * W * H / vp);
  const double n = tank_revolutions_per_step(g, tip), nu = tank_viscosity(g, re, tip);
  u.g = n * n * D * D / (s.shields * u.d * (s.density_ratio - 1.0));  // the Shields number's definition
  u.particle_mass = s.density_ratio * vp;
  u.contact_stiffness = M_PI * M_PI * u.particle_mass / (s.contact_time_steps * s.contact_time_steps);
  // the packing's box (W - d)^2 x (bed - d) at the bed fraction holds the centres d/2 off the walls
  u.bed_height = double(u.n_particles) * vp / (s.bed_fraction * (W - u.d) * (W - u.d)) + u.d;
  u.suspended_height = u.bed_height + 0.5 * u.d;
  if (u.n_particles > 0 && u.bed_height < 3.0 * u.d)
    throw std::invalid_argument(fmt::format("tank.solids_fraction = {}: the bed would be {:.3g} d high (allowed: at least 3 d; "
                                            "raise the solids fraction or lower tank.bed_fraction)", s.solids_fraction, u.bed_height / u.d));
  if (u.suspended_height > blade_bottom(g))
    throw std::invalid_argument(fmt::format("tank.solids_fraction = {} with tank.bed_fraction = {}: the bed's top plus d/2 "
                                            "({:.4g} cells) reaches the blades ({:.4g} cells above the floor); allowed: a bed below them",
                                            s.solids_fraction, s.bed_fraction, u.suspended_height, blade_bottom(g)));
  // the bottom of the bed carries the layers above it (the box's weight limit, per layer stacked)
  u.bed_weight_overlap = (u.bed_height / u.d) * (s.density_ratio - 1.0) * u.g * vp / (u.contact_stiffness * u.d);
  if (s.contacts && u.n_particles > 0 && u.bed_weight_overlap > s.max_weight_overlap)
    throw std::invalid_argument(fmt::format(
        "tank.shields = {}: the bed's bottom layer would overlap by {:.3g} d under the {:.3g} layers above it, over "
        "numerics.max_weight_overlap = {} d (allowed: tank.shields >= {:.3g} at these sizes, or a shorter "
        "physics.contact_time_steps)", s.shields, u.bed_weight_overlap, u.bed_height / u.d, s.max_weight_overlap,
        s.shields * u.bed_weight_overlap / s.max_weight_overlap));
  // a lone sphere's settling Reynolds number, eq. A1 solved by fixed point
  double re_p = 1.0;
  for (int i = 0; i < 100; ++i)
    re_p = (s.density_ratio - 1.0) * u.g * vp / (3.0 * M_PI * nu * nu * schiller_naumann(re_p));
  u.particle_reynolds = re_p;
  return u;
}

TankParticles::TankParticles(const StirredTankLiquid& liquid, const TankSuspensionParameters& s)
    : s_(s), g_(liquid.geometry()),
      u_(derive_tank_suspension(liquid.geometry(), liquid.reynolds(), liquid.tip_speed(), s)),
      coupling_(liquid.lattice().grid(), s.lambda_over_d * u_.d, s.max_solids_fraction_cell),
      drag_{liquid.viscosity(), u_.d, s.drag_beta, s.superficial_re},
      neighbours_(1.1 * u_.d, 0.2 * u_.d), grid_(liquid.lattice().grid()) {
  coupling_.set_walls(true, true, true);
  const double W = g_.W, H = g_.H(), k = u_.contact_stiffness;
  if (s.contacts) contacts_.emplace(SoftSphereContact{k});
  if (s.lubrication) lubrication_.emplace(Lubrication{liquid.viscosity()});
  // the half-way walls at 1 and W + 1 (x, y), the floor at 1 and the lid at H + 1 (z)
  wall_contact_.stiffness = k;
  for (int a = 0; a < 3; ++a)
    wall_contact_.planes.push_back({a, 1.0, +1}), wall_contact_.planes.push_back({a, (a == 2 ? H : W) + 1.0, -1});
  if (s.lubrication) wall_lubrication_.emplace(WallLubrication{wall_contact_.planes, liquid.viscosity()});
  const double D = g_.D();
  const double pitch = g_.pitch_deg * M_PI / 180.0, rs = g_.shaft_radius_over_D * D, chord = g_.blade_height_over_D * D;
  impeller_ = ImpellerContact{.centre = {1.0 + 0.5 * W, 1.0 + 0.5 * W, 1.0 + g_.clearance_over_W * W},
                              .blades = g_.blades, .pitch = pitch, .hub_radius = rs, .tip_radius = 0.5 * D,
                              .chord = chord, .half_thickness = 0.35, .shaft_radius = rs,
                              .shaft_top = H - g_.clearance_over_W * W, .stiffness = k,  // the lid, H + 1, over the centre
                              .hub_bottom = blade_bottom(g_) - g_.clearance_over_W * W};  // the blades' lowest point
  p_.diameter = u_.d, p_.mass = u_.particle_mass;
}

void TankParticles::set_search_box() {
  // the grid plus twice the search range on every axis: no pair through a wall is within reach of its image
  const double margin = 2.0 * (1.1 + 0.2) * u_.d + 2.0;
  p_.box[0] = grid_.nx + margin, p_.box[1] = grid_.ny + margin, p_.box[2] = grid_.nz + margin;
}

void TankParticles::initialise() {
  // a periodic packing of (W - d) x (W - d) x (h - d), moved d/2 off the walls: no pair that was
  // apart through the packing's periodic images can touch once the images are gone
  const double W = g_.W, d = u_.d;
  p_.box[0] = p_.box[1] = W - d, p_.box[2] = u_.bed_height - d;
  build_random_packing(p_, std::size_t(u_.n_particles), s_.seed);
  for (std::size_t i = 0; i < p_.size(); ++i) p_.x[i] += 1.0 + 0.5 * d, p_.y[i] += 1.0 + 0.5 * d, p_.z[i] += 1.0 + 0.5 * d;
  set_search_box();
  coupling_.set_has_previous(false);
  coupling_.map_solids_fraction(p_);
  step_ = 0;
}

std::string TankParticles::describe(std::size_t k) const {
  return fmt::format("particle {} at ({:.4g}, {:.4g}, {:.4g}) cells, velocity ({:.3g}, {:.3g}, {:.3g})", p_.id[k], p_.x[k],
                     p_.y[k], p_.z[k], p_.ux[k], p_.uy[k], p_.uz[k]);
}

std::string TankParticles::escaped() const {
  const double lo = 0.5, hx = grid_.nx + 0.5, hy = grid_.ny + 0.5, hz = grid_.nz + 0.5;  // half a cell past the walls
  for (std::size_t k = 0; k < p_.size(); ++k)
    if (!(p_.x[k] > lo && p_.x[k] < hx && p_.y[k] > lo && p_.y[k] < hy && p_.z[k] > lo && p_.z[k] < hz) ||
        !std::isfinite(p_.ux[k] + p_.uy[k] + p_.uz[k]))
      return describe(k) + ": outside the tank or not finite";
  return "";
}

void TankParticles::step(StirredTankLiquid& liquid, bool keep_fields) {
  ModuleClock clock(timings_);
  WorkSplit::instance().adapt(omp_get_max_threads());  // from the last step's interpolation times, as the box
  step_ = liquid.steps();
  if (SpatialOrder::due(step_)) order_.sort(p_);
  clock.lap(Module::spatial_sort);
  coupling_.map_solids_fraction(p_);
  if (s_.mass_remedy && mass0_ == 0) mass0_ = liquid_mass(liquid.lattice());  // the bed as packed, the liquid at rest
  clock.lap(Module::map_volume);
  liquid.prepare_step();
  clock.lap(Module::lattice_moments);
  coupling_.interpolate(p_, liquid.bare_ux(), liquid.bare_uy(), liquid.bare_uz());
  clock.lap(Module::interpolate);
  const double weight = -(s_.density_ratio - 1.0) * u_.g * M_PI * u_.d * u_.d * u_.d / 6.0;
  std::fill(p_.fx.begin(), p_.fx.end(), 0.0), std::fill(p_.fy.begin(), p_.fy.end(), 0.0);
  std::fill(p_.fz.begin(), p_.fz.end(), weight);
  if (contacts_ || lubrication_) neighbours_.update(p_, SpatialOrder::due(step_));
  if (lubrication_) u0x_ = p_.ux, u0y_ = p_.uy, u0z_ = p_.uz;
  clock.lap(Module::neighbour_search);
  double overlap = 0;
  if (contacts_) overlap = (*contacts_)(p_, neighbours_);
  overlap = std::max(overlap, wall_contact_(p_));
  const double angle = liquid.omega() * double(liquid.steps());  // the impeller's forcing angle this step
  overlap = std::max(overlap, impeller_(p_, angle, &impeller_torque_));
  max_overlap_since_row_ = std::max(max_overlap_since_row_, overlap);
  if (overlap > kReportedOverlap && !reported_since_row_) {  // once a row: a diagnostic, off the usual path
    spdlog::warn("step {}: an overlap of {:.3g} d ({} d is reported): {}", step_, overlap, kReportedOverlap, deepest_contact(angle));
    reported_since_row_ = true;
  }
  clock.lap(Module::contacts);
  const double none[3] = {0, 0, 0};  // no liquid body force in a walled tank
  coupling_.apply_drag(p_, drag_, 1.0, none);
  clock.lap(Module::drag);
  if (lubrication_) {
    (*lubrication_)(p_, neighbours_, 1.0, u0x_, u0y_, u0z_);
    (*wall_lubrication_)(p_, 1.0, u0x_, u0y_, u0z_);
  }
  clock.lap(Module::lubrication);
  impeller_.reflect_approach(p_, angle, liquid.omega(), &impeller_torque_);  // the step's velocities are final here
  clock.lap(Module::contacts);
  coupling_.spread_drag();
  clock.lap(Module::spread_force);
  LatticeSources src;
  src.force_x = coupling_.force_x(), src.force_y = coupling_.force_y(), src.force_z = coupling_.force_z();
  src.liquid_fraction = coupling_.liquid_fraction().data();
  src.liquid_fraction_prev = coupling_.liquid_fraction_prev().data();
  if (s_.mass_remedy) src.mass_correction = mass_correction_;
  liquid.step(&src, keep_fields);  // the impeller's forcing and the lattice step
  if (s_.mass_remedy && liquid.lattice().fields_current()) {
    // The mass source's discrete mismatch (issue 21) drifts sum phi_c rho by ~1e-4 per revolution here;
    // as in the box, the next step adds to every cell at rest the relative density that brings it
    // back (the walls take no mass, so this is the whole drift).
    mass_correction_since_row_ += mass_correction_;
    mass_correction_ = mass0_ / liquid_mass(liquid.lattice()) - 1.0;
  }
  clock.lap(Module::lattice);
  for (std::size_t k = 0; k < p_.size(); ++k) p_.x[k] += p_.ux[k], p_.y[k] += p_.uy[k], p_.z[k] += p_.uz[k];
  coupling_.end_step();
  step_ = liquid.steps();
  clock.lap(Module::integrate);
}

std::string TankParticles::deepest_contact(double angle) const {
  const Particles& p = p_;
  double deepest = 0;
  std::string what = "none";
  if (contacts_)
    for (const Pair& c : neighbours_.pairs())
      if (const double delta = p.diameter - c.dist; delta > deepest) deepest = delta, what = describe(c.i) + " with " + describe(c.j);
  for (const WallPlane& w : wall_contact_.planes)
    for (std::size_t i = 0; i < p.size(); ++i)
      if (const double delta = 0.5 * p.diameter - w.distance(p, i); delta > deepest)
        deepest = delta, what = describe(i) + fmt::format(" with the wall {} = {}", "xyz"[w.axis], w.position);
  impeller_.for_each_contact(p, angle, [&](std::size_t i, double delta, const double*, int part) {
    if (delta <= deepest) return;
    deepest = delta;
    what = describe(i) + " with " + (part == impeller_.blades ? std::string("the hub and shaft") : fmt::format("blade {}", part));
  });
  return what;
}

TankParticleSample TankParticles::sample() {
  TankParticleSample s{};
  const double H = g_.H(), d = u_.d;
  const std::size_t N = p_.size();
  std::vector<double> h(N);
  double sum = 0;
  std::size_t suspended = 0, floor = 0;
  for (std::size_t k = 0; k < N; ++k) {
    h[k] = p_.z[k] - 1.0;
    sum += h[k];
    suspended += h[k] > u_.suspended_height;
    floor += h[k] - 0.5 * d < 0.1 * d;  // within the lubrication range of the floor
  }
  s.suspended_fraction = N ? double(suspended) / N : 0.0;
  s.floor_fraction = N ? double(floor) / N : 0.0;
  s.mean_height = N ? sum / N / H : 0.0;
  if (N) {  // 95% of the solids lie below the cloud height
    const std::size_t q = std::min(N - 1, std::size_t(std::ceil(0.95 * double(N))) - 1);
    std::nth_element(h.begin(), h.begin() + std::ptrdiff_t(q), h.end());
    s.cloud_height = h[q] / H;
  }
  s.max_overlap_d = max_overlap_since_row_;
  s.mass_correction = mass_correction_since_row_;
  max_overlap_since_row_ = 0, mass_correction_since_row_ = 0, reported_since_row_ = false;
  return s;
}

double TankParticles::liquid_mass(const Lattice& l) const {
  const auto& gr = l.grid();
  const auto& pc = coupling_.liquid_fraction();
  double m = 0;
  for (int z = 1; z < gr.nz; ++z)
    for (int y = 1; y < gr.ny; ++y)
      for (int x = 1; x < gr.nx; ++x) {
        const auto i = gr.index(x, y, z);
        m += pc[i] * l.rho()[i];
      }
  return m;
}

std::size_t TankParticles::bytes() const {
  std::size_t b = coupling_.cell_bytes() + coupling_.particle_bytes() + neighbours_.bytes() + order_.bytes();
  for (const auto* v : p_.arrays()) b += v->capacity() * sizeof(double);
  b += (u0x_.capacity() + u0y_.capacity() + u0z_.capacity()) * sizeof(double) + p_.id.capacity() * sizeof(std::int64_t);
  if (lubrication_) b += lubrication_->bytes();
  return b;
}

void TankParticles::save(io::H5Writer& w) const {
  w.put("px", p_.x), w.put("py", p_.y), w.put("pz", p_.z);
  w.put("pux", p_.ux), w.put("puy", p_.uy), w.put("puz", p_.uz);
  w.put_i64("pid", p_.id);
  w.put("liquid_fraction_prev", coupling_.liquid_fraction_prev());
  w.put("particle_accumulators", {max_overlap_since_row_});
  w.put("mass_remedy", {mass0_, mass_correction_, mass_correction_since_row_});
  if (!neighbours_.searched_x().empty())
    w.put("neighbour_x", neighbours_.searched_x()), w.put("neighbour_y", neighbours_.searched_y()),
        w.put("neighbour_z", neighbours_.searched_z());
}

void TankParticles::load(const io::H5Reader& r, const StirredTankLiquid& liquid) {
  const std::size_t N = std::size_t(u_.n_particles), n = std::size_t(liquid.lattice().grid().n());
  auto get = [&](const char* name, std::size_t count) {
    auto v = r.get_f64(name);
    if (v.size() != count)
      throw io::CorruptFile(fmt::format("restart dataset '{}' has {} values, this tank needs {}", name, v.size(), count));
    return v;
  };
  p_.resize(N, false);
  set_search_box();
  p_.x = get("px", N), p_.y = get("py", N), p_.z = get("pz", N);
  p_.ux = get("pux", N), p_.uy = get("puy", N), p_.uz = get("puz", N);
  p_.id = r.get_i64("pid");
  if (p_.id.size() != N) throw io::CorruptFile(fmt::format("restart dataset 'pid' has {} values, this tank needs {}", p_.id.size(), N));
  std::vector<bool> seen(N, false);
  for (const std::int64_t i : p_.id) {
    if (i < 0 || i >= std::int64_t(N) || seen[std::size_t(i)])
      throw io::CorruptFile(fmt::format("restart dataset 'pid' is not a permutation of 0..{} (value {})", N - 1, i));
    seen[std::size_t(i)] = true;
  }
  coupling_.set_liquid_fraction_prev(get("liquid_fraction_prev", n));
  coupling_.set_has_previous(true);
  max_overlap_since_row_ = get("particle_accumulators", 1)[0];
  if (r.has("mass_remedy")) {  // files written before the tank's mass remedy have none: it starts from this state
    const auto m = get("mass_remedy", 3);
    mass0_ = m[0], mass_correction_ = m[1], mass_correction_since_row_ = m[2];
  }
  if (r.has("neighbour_x")) neighbours_.restore(p_, get("neighbour_x", N), get("neighbour_y", N), get("neighbour_z", N));
  step_ = liquid.steps();
}

}  // namespace slurry
