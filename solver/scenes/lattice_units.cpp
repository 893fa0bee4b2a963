#include "scenes/lattice_units.hpp"

#include <cmath>

#include <fmt/format.h>

#include "coupling/immersed_boundary.hpp"
#include "particles/contacts.hpp"

namespace slurry {

namespace {
constexpr double kMaxTau = 5.0;  // above it the lattice is inaccurate and slow: refused
// Every derived quantity; refuses only specs that cannot be built at all (box, particles, kernel).
LatticeUnits derive_unchecked(const RunSpec& s) {
  LatticeUnits lu;
  lu.d = s.d_over_dx;
  lu.resolved = s.resolved_coupling;
  const double d_lo = lu.resolved ? kResolvedDMin : 0.75, d_hi = lu.resolved ? kResolvedDMax : 2.0;
  if (s.d_over_dx < d_lo || s.d_over_dx > d_hi)
    throw SpecError(fmt::format(
        "numerics.d_over_dx = {}: physics.coupling: {} takes d/Delta in [{}, {}]{}", s.d_over_dx,
        lu.resolved ? "resolved" : "unresolved", d_lo, d_hi,
        lu.resolved ? " (spheres resolved by 8-24 cells)" : " (the method's range; set physics.coupling: resolved for 8-24)"));
  const double nx_real = s.d_over_dx / s.d_over_nx;
  lu.nx = static_cast<int>(std::lround(nx_real));
  const double* shape = s.box_shape;
  const bool paper_box = shape[0] == 2 * shape[1] && shape[0] == 2 * shape[2];
  if (paper_box) {  // today's box and message: nx even, ny = nz = nx/2
    if (std::abs(nx_real - lu.nx) > 1e-6 * nx_real || lu.nx % 2 != 0 || lu.nx < 4)
      throw SpecError(fmt::format(
          "numerics.d_over_dx / suspension.d_over_nx = {:.6g} cells: the box length nx must be an even whole "
          "number of cells >= 4 (ny = nz = nx/2); choose d_over_nx = d_over_dx / nx, e.g. {:.10g} for nx = {}",
          nx_real, s.d_over_dx / (2 * std::max(2L, std::lround(nx_real / 2))), 2 * std::max(2L, std::lround(nx_real / 2))));
    lu.ny = lu.nz = lu.nx / 2;
  } else {
    auto cells = [&](double l, const char* axis) {
      const double real = nx_real * l / shape[0];
      const long c = std::lround(real);
      if (std::abs(std::lround(nx_real) - nx_real) > 1e-6 * nx_real || std::abs(real - c) > 1e-6 * real || c < 4)
        throw SpecError(fmt::format(
            "suspension.box_shape = [{}, {}, {}] with numerics.d_over_dx / suspension.d_over_nx = {:.6g} cells along x: "
            "{} = {:.6g} cells must be a whole number >= 4; choose d_over_nx and box_shape so that every side is a whole "
            "number of cells", shape[0], shape[1], shape[2], nx_real, axis, real));
      return int(c);
    };
    lu.nx = cells(shape[0], "nx"), lu.ny = cells(shape[1], "ny"), lu.nz = cells(shape[2], "nz");
  }
  lu.n_cells = std::int64_t(lu.nx) * lu.ny * lu.nz;
  const double vp = M_PI * lu.d * lu.d * lu.d / 6.0;
  lu.n_particles = std::llround(s.solids_fraction * double(lu.n_cells) / vp);
  if (lu.n_particles < 1)
    throw SpecError(fmt::format("suspension.solids_fraction = {}: gives no particle in a box of {} cells",
                                s.solids_fraction, lu.n_cells));
  lu.solids_fraction = double(lu.n_particles) * vp / double(lu.n_cells);
  // resolved: the spheres are not mapped; the kernel only filters us_seen, periodically (UnresolvedView)
  lu.lambda = std::isinf(s.lambda_over_d) || lu.resolved ? INFINITY : s.lambda_over_d * lu.d;
  if (!std::isinf(lu.lambda) && 2 * lu.lambda >= std::min(lu.ny, lu.nz))
    throw SpecError(fmt::format("numerics.lambda_over_d = {}: the kernel width 2 lambda = {:.3g} cells must be "
                                "below the box width ny = {} cells; use a smaller lambda_over_d or a larger box",
                                s.lambda_over_d, 2 * lu.lambda, lu.ny));
  lu.u_inf = s.u_inf_lattice;
  lu.nu = lu.u_inf * lu.d / s.re_inf;
  lu.tau = 3.0 * lu.nu + 0.5;
  lu.rho_s = s.density_ratio;
  // resolved: the lattice fills the spheres with liquid of density 1 that moves with them (the
  // rigid-body approximation of Uhlmann 2005), so the particle equations carry the excess mass only
  lu.particle_mass = (lu.resolved ? lu.rho_s - 1.0 : lu.rho_s) * vp;
  // eq. A1: g (rho_s - rho) pi d^3/6 = 3 pi rho nu d u_inf (1 + 0.15 Re^0.687)
  lu.g = 18.0 * lu.nu * lu.u_inf * schiller_naumann(s.re_inf) / ((lu.rho_s - 1.0) * lu.d * lu.d);
  lu.steps_per_time_unit = lu.d / lu.u_inf;
  lu.total_steps = std::llround(s.duration * lu.steps_per_time_unit);
  auto interval = [&](double t) { return std::max<std::int64_t>(1, std::llround(t * lu.steps_per_time_unit)); };
  lu.sample_interval = interval(s.sample_every);
  lu.restart_interval = interval(s.restart_every);
  lu.snapshot_interval = s.snapshot_every > 0 ? interval(s.snapshot_every) : 0;
  const double tc = s.contact_time_steps;
  lu.contact_stiffness = M_PI * M_PI * lu.particle_mass / (tc * tc);
  // PHYSICS.md Sec. 6: net weight (1 - phi)(rho_s - rho) g V_p over k, in units of d
  // (resolved: the whole net weight (rho_s - rho) g V_p, the mixture's buoyancy reaching it through the liquid)
  lu.weight_overlap = (lu.resolved ? 1.0 : 1.0 - lu.solids_fraction) * (lu.rho_s - 1.0) * lu.g * vp /
                      lu.contact_stiffness / lu.d;
  // saturated lubrication (s <= d/100) relaxes a pair at 2 c / m per step
  lu.lubrication_cutoff_gap = lu.resolved ? kResolvedLubricationGap : 0.0;
  Lubrication lub{lu.nu};
  lub.cutoff_gap = lu.lubrication_cutoff_gap;
  lu.lubrication_damping = 2.0 * lub.coefficient(0.0, lu.d) / lu.particle_mass;
  lu.neighbour_cutoff = lu.resolved ? std::max(1.1 * lu.d, lu.d + 1.5 * kResolvedLubricationGap) : 1.1 * lu.d;
  lu.neighbour_skin = 0.2 * lu.d;
  // Allocation estimate by module; PeriodicSettling::memory counts the real containers and
  // tests/unit_memory_estimate.cpp keeps the two within 15%. Per cell, doubles:
  // populations (19, in place), rho and u (4), phi, phi_c and previous phi_c (3), force (3), the
  // bare velocity the coupling interpolates (3); rotation: vorticity (3).
  const double per_cell = (19 + 4 + 3 + 3 + 3) * 8.0 + (s.rotation ? 24.0 : 0.0);
  // Per particle: state (9 doubles; rotation 3 more and 3 interpolated vorticities), its id (8 B)
  // and the spatial sort's scratch (key pair 16 B, one double, one id); coupling:
  // interpolated u and phi, drag (7 doubles) and, with a local kernel of W = floor(2 lambda) + 2
  // cells per side, 3W weights (8 B), 3W cell offsets (4 B), W plane entries (8 B), the start
  // slab (8 B) and the cells reached along x (4 B); neighbour search: cell order and positions
  // (4 words, 32 B), the incidence count of
  // each thread (4 B, one thread counted), the positions of the last search (3 doubles) and about
  // 6 phi pairs per particle within 1.1 d (2.05 at phi = 0.35), times (1 + skin / cut-off)^3 for
  // the Verlet list's radius, each kept in the pair list and a thread buffer (40 B each, 1.5 for
  // vector growth), twice in the incidence lists and once in the active list (4 B); lubrication:
  // start velocities (3), and the pair system's scratch: per pair within the cut-off (6 phi per
  // particle) 12 doubles and 5 ints (96 + 20 B: 7 CG vectors, normal, CSR sign twice; index, ends, CSR entry twice),
  // per particle 3 doubles and 4 ints (28 B: B^T v, slot, CSR start and fill).
  const double pairs = 6.0 * lu.solids_fraction * std::pow(1.0 + lu.neighbour_skin / lu.neighbour_cutoff, 3);
  double per_particle = unresolved_particle_bytes(lu.lambda, lu.solids_fraction, s.contacts, s.lubrication, s.rotation);
  lu.memory_bytes = per_cell * double(lu.n_cells) + per_particle * double(lu.n_particles);
  if (lu.resolved) {
    // Per cell, doubles: populations (19), rho and u (4), the immersed boundary's force (3), the
    // bare velocity it interpolates (3), the liquid fraction of the samples (1). Per sphere: state
    // (9, rotation 3 more), id and sort scratch (40 B), force and torque (6), the slab lists (12 B)
    // and 3 doubles per marker.
    lu.markers_per_sphere = ImmersedBoundary::markers_for(lu.d);
    per_particle = 9 * 8.0 + (s.rotation ? 24.0 : 0.0) + 40.0 + 6 * 8.0 + 12.0 + 24.0 * lu.markers_per_sphere;
    if (s.contacts || s.lubrication) per_particle += 32.0 + 4.0 + 4.0 + 24.0 + pairs * (2 * 40.0 * 1.5 + 3 * 4.0);
    if (s.lubrication) per_particle += 3 * 8.0 + 6.0 * lu.solids_fraction * (12 * 8.0 + 5 * 4.0) + 3 * 8.0 + 4 * 4.0;
    lu.memory_bytes = (19 + 4 + 3 + 3 + 1) * 8.0 * double(lu.n_cells) + per_particle * double(lu.n_particles);
  }
  return lu;
}

// The limits scale as known powers of u_inf: tau - 1/2 as u, the weight overlap as u^2 (g ~ u^2),
// the lubrication damping as u (nu ~ u); so the window follows from the values at the spec's u.
VelocityWindow window_from(const RunSpec& s, const LatticeUnits& lu) {
  const double u = s.u_inf_lattice;
  VelocityWindow w{u * s.min_tau_margin / (lu.tau - 0.5), INFINITY, "none"};
  auto cap = [&](double hi, const char* name) {
    if (hi < w.hi) w.hi = hi, w.hi_limit = name;
  };
  cap(u * (kMaxTau - 0.5) / (lu.tau - 0.5), "max_tau");  // tau <= 5 (derive_unchecked), binding at low Re_inf and large d
  if (s.contacts) cap(u * std::sqrt(s.max_weight_overlap / lu.weight_overlap), "max_weight_overlap");
  if (s.lubrication) cap(u * s.max_lubrication_damping / lu.lubrication_damping, "max_lubrication_damping");
  double lo = 0, hi = INFINITY;  // clip to what the schema accepts
  if (schema_range("numerics.u_inf_lattice", lo, hi)) w.lo = std::max(w.lo, lo), cap(hi, "schema_max");
  return w;
}

// numerics.u_inf_lattice: auto picks at most this (u_inf at Mach 0.087; the suspension's speeds stay
// well below u_inf, and the speed guard watches the real maximum).
constexpr double kAutoCeiling = 0.05;
// The overlap model, fitted to the base case's peak max_overlap_d over 150 d/u_inf (d = Delta,
// lambda/d 1-3, seeds 1-3; bench/model_ab.sh): 0.028-0.040 at u_inf_lattice 0.02 (largest 0.040) and
// 0.0117-0.0134 at 0.0086: a stack of ~2 net weights, and collisions at ~0.39 u_inf, which overlap
// by v t_c / pi. At the runs' own lengths it also bounds the shorter runs at 0.01 (0.012 in 22
// d/u_inf) and 0.005 (0.005 in 12).
constexpr double kStackedWeights = 2.0, kCollisionSpeed = 0.39;
// auto evaluates the limits that scale with u_inf at this velocity (any value would do).
constexpr double kReferenceU = 0.02;

// auto: the largest u_inf meeting every limit; names the binding one. Throws when none does.
double choose_u_inf(const RunSpec& s, std::string& limit) {
  RunSpec r = s;
  r.u_inf_auto = false, r.u_inf_lattice = kReferenceU;
  const LatticeUnits ref = derive_unchecked(r);
  const VelocityWindow w = window_from(r, ref);
  double u = kAutoCeiling;
  limit = "ceiling";
  if (w.hi < u) u = w.hi, limit = w.hi_limit;
  if (s.contacts) {  // peak(u) = a u^2 + b u = target, a and b from the reference
    const double a = kStackedWeights * ref.weight_overlap / (kReferenceU * kReferenceU);
    const double b = kCollisionSpeed * s.contact_time_steps / (M_PI * ref.d);
    const double hi = (-b + std::sqrt(b * b + 4 * a * s.overlap_target)) / (2 * a);
    if (hi < u) u = hi, limit = "overlap_target";
  }
  if (u < w.lo)
    throw SpecError(fmt::format(
        "numerics.u_inf_lattice = auto: no value meets every limit here: tau - 1/2 >= numerics.min_tau_margin = {} "
        "needs u_inf_lattice >= {:.3g}, and {} allows at most {:.3g}; raise numerics.d_over_dx or relax {}",
        s.min_tau_margin, w.lo, limit, u, limit == "overlap_target" ? "numerics.overlap_target" : "that limit"));
  return u;
}
}  // namespace

double expected_peak_overlap(const RunSpec& s, const LatticeUnits& lu, double u) {
  if (!s.contacts) return 0.0;
  const double k = u / lu.u_inf;
  return kStackedWeights * lu.weight_overlap * k * k + kCollisionSpeed * u * s.contact_time_steps / (M_PI * lu.d);
}

VelocityWindow stable_u_inf_window(const RunSpec& spec) {
  RunSpec s = spec;
  if (s.u_inf_auto) s.u_inf_lattice = kReferenceU;  // the window does not depend on the value it is evaluated at
  return window_from(s, derive_unchecked(s));
}

LatticeUnits derive_lattice_units(const RunSpec& spec) {
  RunSpec s = spec;
  std::string limit = "given";
  if (spec.u_inf_auto) s.u_inf_lattice = choose_u_inf(spec, limit);
  LatticeUnits lu = derive_unchecked(s);
  lu.u_inf_limit = limit;
  lu.expected_peak_overlap = expected_peak_overlap(s, lu, lu.u_inf);
  const VelocityWindow win = window_from(s, lu);
  if (lu.tau > kMaxTau)
    throw SpecError(fmt::format("derived tau = {:.3g} exceeds 5 (inaccurate, slow): lower numerics.u_inf_lattice "
                                "(now {}) or raise suspension.re_inf", lu.tau, s.u_inf_lattice));
  auto advice = [&] {
    if (win.lo > win.hi)
      return fmt::format("no numerics.u_inf_lattice passes all limits here (needs >= {:.3g} for tau and <= {:.3g} "
                         "for the contacts); raise numerics.d_over_dx or relax the limit", win.lo, win.hi);
    return fmt::format("choose numerics.u_inf_lattice in [{:.3g}, {:.3g}] (now {})", win.lo, win.hi, s.u_inf_lattice);
  };
  if (lu.tau - 0.5 < s.min_tau_margin)
    throw SpecError(fmt::format(
        "derived tau - 1/2 = {:.3g} (nu = u_inf d / Re_inf = {:.3g}) is below the stability floor "
        "numerics.min_tau_margin = {}: {}", lu.tau - 0.5, lu.nu, s.min_tau_margin, advice()));
  if (s.contacts && lu.weight_overlap > s.max_weight_overlap)
    throw SpecError(fmt::format(
        "numerics.u_inf_lattice = {}: one particle's net weight compresses a contact by {:.3g} d, above "
        "numerics.max_weight_overlap = {} d (it grows as u_inf_lattice^2 / Re_inf): {}",
        s.u_inf_lattice, lu.weight_overlap, s.max_weight_overlap, advice()));
  if (s.lubrication && lu.lubrication_damping > s.max_lubrication_damping)
    throw SpecError(fmt::format(
        "numerics.u_inf_lattice = {}: saturated lubrication damps a pair by {:.3g} per time step, above "
        "numerics.max_lubrication_damping = {} (loaded contacts sink in and the run diverges; it grows as "
        "u_inf_lattice / Re_inf): {}",
        s.u_inf_lattice, lu.lubrication_damping, s.max_lubrication_damping, advice()));
  return lu;
}

std::string lattice_units_json(const RunSpec& s, const LatticeUnits& lu) {
  std::string modules = lu.resolved ? "\"lattice\", \"immersed_boundary\"" : "\"lattice\", \"coupling\"";
  if (s.contacts) modules += ", \"contacts\"";
  if (s.lubrication) modules += ", \"lubrication\"";
  if (s.rotation) modules += ", \"rotation\"";
  if (s.momentum_remedy) modules += ", \"momentum_remedy\"";
  if (s.mass_remedy && !std::isinf(lu.lambda)) modules += ", \"mass_remedy\"";
  // resolved: what the run reports on its cost, and the unresolved-only keys it does not use
  std::string resolved;
  if (lu.resolved)
    resolved = fmt::format(", \"coupling\": \"resolved\", \"cells_per_diameter\": {}, \"markers_per_sphere\": {}, "
                           "\"lubrication_cutoff_gap_lattice\": {}, \"us_seen_lambda_over_d\": {}, \"ignored_keys\": ["
                           "\"physics.drag.beta\", \"physics.drag.reynolds\", \"physics.drag.velocity\", "
                           "\"physics.mass_remedy\", \"physics.max_solids_fraction_cell\"]",
                           lu.d, lu.markers_per_sphere, lu.lubrication_cutoff_gap,
                           std::isinf(s.lambda_over_d) ? std::string("\"inf\"") : fmt::format("{}", s.lambda_over_d));
  return fmt::format(
      "{{\"scene\": \"{}\", \"cells\": [{}, {}, {}], \"n_cells\": {}, \"particles\": {}, "
      "\"solids_fraction_actual\": {:.6f}, \"d_lattice\": {}, \"lambda_lattice\": {}, \"tau\": {:.6f}, "
      "\"nu_lattice\": {:.6g}, \"g_lattice\": {:.6g}, \"u_inf_lattice\": {}, \"steps_per_d_over_u_inf\": {:.6g}, "
      "\"total_steps\": {}, \"contact_stiffness_lattice\": {:.6g}, \"weight_overlap_d\": {:.4g}, \"expected_peak_overlap_d\": {:.4g}, \"u_inf_lattice_limit\": \"{}\", \"lubrication_damping\": {:.4g}, \"memory_bytes\": {:.0f}, \"modules\": [{}]{}}}",
      s.scene, lu.nx, lu.ny, lu.nz, lu.n_cells, lu.n_particles, lu.solids_fraction, lu.d,
      std::isinf(lu.lambda) ? std::string("\"inf\"") : fmt::format("{}", lu.lambda), lu.tau, lu.nu, lu.g, lu.u_inf,
      lu.steps_per_time_unit, lu.total_steps, lu.contact_stiffness, lu.weight_overlap, lu.expected_peak_overlap,
      lu.u_inf_limit, lu.lubrication_damping, lu.memory_bytes, modules, resolved);
}

double unresolved_particle_bytes(double lambda, double phi, bool contacts, bool lubrication, bool rotation) {
  // the comment above derive_lattice_units' estimate says what each term is; the pair list's
  // radius is the cut-off 1.1 d plus the skin 0.2 d
  const double W = std::isinf(lambda) ? 0.0 : std::floor(2.0 * lambda) + 2.0;
  const double pairs = 6.0 * phi * std::pow(1.0 + 0.2 / 1.1, 3);
  double b = 9 * 8.0 + (rotation ? 48.0 : 0.0) + (8.0 + 16.0 + 8.0 + 8.0) + 7 * 8.0 + (W > 0 ? 44.0 * W + 12.0 : 0.0);
  if (contacts || lubrication) b += 32.0 + 4.0 + 4.0 + 24.0 + pairs * (2 * 40.0 * 1.5 + 3 * 4.0);
  if (lubrication) b += 3 * 8.0 + 6.0 * phi * (12 * 8.0 + 5 * 4.0) + 3 * 8.0 + 4 * 4.0;
  return b;
}

}  // namespace slurry
