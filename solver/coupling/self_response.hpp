// The particle's own disturbance (issue 22, PHYSICS.md Sec. 13): a force F a particle spreads through the
// kernel (-F on the liquid) moves the liquid it interpolates by delta u = -alpha F / (mu d), so eq. 8 on
// the undisturbed velocity is F = K (u_seen + alpha F/(mu d) - u_p): F = K/(1 - c) (u_seen - u_p), c = alpha K/(mu d)
// (Coupling::apply_drag adds the bare velocity's half force and the volume gain, see there).
// alpha is the lattice's own steady response, measured (measure_self_response) and tabulated here.
#pragma once

#include <cmath>

#include "coupling/mapping_kernel.hpp"

namespace slurry {

// Dilute alpha of a particle whose stencil has sum_ijk eta^2 = e2 (its own mapped volume over V_p):
// alpha = A(d/Delta, lambda/d) sqrt(e2). The square root carries the sub-cell dependence of narrow
// kernels (at lambda = 0.75 Delta alpha spans 0.041-0.090 over the positions, A within 5%); A is
// steady, isolated (the periodic images of the measuring box removed), the mean over five sub-cell
// positions; bilinear in (d/Delta, d/lambda) inside the table (d/Delta 0.75-2, lambda/d 1-3), the edge
// values outside it; 0 for uniform mapping (lambda = inf).
double dilute_self_response(double d_over_dx, double lambda_over_d, double e2);

// Oseen reduction of alpha for a particle moving through the liquid at Re_w = |slip| w / nu, w the width of
// the disturbance its force makes on the lattice: w = sqrt(lambda^2 + w0^2) (cells), w0 = kLatticeDisturbanceWidth.
// alpha(Re) = alpha(0) g(Re_w), linear between the tabulated points, g(Re_max) Re_max/Re_w beyond (Oseen's far
// field). g is measured on the moving particle (LoneSphere.CalibrateOseenReduction: a lone sphere, d = 0.75
// Delta, lambda = 3 d, at Re_inf 0.1-10, whose slip extrapolated from boxes of 48 and 96 d to the isolated
// sphere must be u_inf). The frozen particle in a stream (SelfResponse.OseenReductionFrozen) gives about
// twice the moving particle's g at Re_inf 1.85-10: docs/method.md, "Undisturbed velocity".
double oseen_reduction(double re_w);
// w0: a force spread through a kernel narrower than the lattice can hold still disturbs the liquid over about
// w0 cells, so the narrow kernels' disturbance is swept off the particle at a higher Re than lambda says.
// Fitted on the lone sphere (LoneSphere.SettlesAtUinfTimesTheBoxFactor, 27 points: d/Delta 0.75-2, lambda/d
// 1-3, Re_inf 0.1-10): with Re_lambda (w0 = 0) lambda <= 1.5 Delta was over-corrected by up to 7% (Re 1.85)
// and 10% (Re 10); w0 1.25 / 1.5 leave largest errors of 1.8% / 2.0% (d = 2 Delta, lambda = 1.5 d, Re 1.85).
inline constexpr double kLatticeDisturbanceWidth = 1.25;
inline double disturbance_width(double lambda_cells) {
  return std::sqrt(lambda_cells * lambda_cells + kLatticeDisturbanceWidth * kLatticeDisturbanceWidth);
}
// Test hook: g(Re) = g for every Re while g >= 0 (the calibration); a negative g restores the table.
void set_oseen_reduction_override(double g);

// The fraction c of the undisturbed slip the particle's own force induces at the particle, with the
// dilute alpha (times g) screened by the neighbours (docs/method.md, "Undisturbed velocity"): the neighbours'
// drag resists the disturbance like a Brinkman medium of resistance n K (n = phi_others / V_p) when the
// screening length is below the kernel, which alone gives c = phi_self / phi_others; the two combine
// harmonically, 1/c = mu d/(alpha K) + phi_others/phi_self, and c is held below kMaxSelfFraction.
inline constexpr double kMaxSelfFraction = 0.9;
inline double self_fraction(double alpha, double K_over_mu_d, double phi_self, double phi_others) {
  if (alpha <= 0.0 || K_over_mu_d <= 0.0) return 0.0;
  const double inv = 1.0 / (alpha * K_over_mu_d) + (phi_self > 0.0 ? phi_others / phi_self : 0.0);
  const double c = 1.0 / inv;
  return c < kMaxSelfFraction ? c : kMaxSelfFraction;
}

// The liquid streaming past a particle crosses its own mapped volume (phi_c < 1) faster: the
// interpolated stream reads (1 + kVolumeGain phi_self) V (frozen particle in a stream without force,
// SelfResponse measurements: 0.0135-0.024 at phi_self 0.099, 0.009 at 0.034, 0.002 at 0.0065).
inline constexpr double kVolumeGain = 0.15;

// Weight h of the kernel overlap C(r) = sum_i w_i(x) w_i(x + r) (integral 1) inside |r| < d: the share of
// a particle's interpolated solids fraction that no other centre can supply (hard spheres). The others'
// mapped volume phi_seen - phi_self is then divided by 1 - h to estimate the local solids fraction.
// Deterministic quadrature over r and the sub-cell position.
double exclusion_weight(const MappingKernel& kernel, double d);

// The measurement behind the table: one frozen particle at box centre + offset (cells) in a periodic cube
// of L cells, at rest, spreads a constant force (x) through the kernel with the scene's liquid fraction
// and mass source; a uniform counter force keeps the lattice's momentum at zero. Steps until the
// interpolated liquid velocity (j + f/2)/rho (less the box mean) changes by less than tol (relative)
// over 200 steps. That alpha is independent of tau (ValidationUndisturbed checks it); the coupling
// interpolates the bare j/rho, which at the particle reads F sum_i eta_i^2/(2 rho phi_c,i) higher, and
// adds that exactly (it is tau-dependent in units of mu d: nu d sum eta^2 / 2).
// re_slip > 0: the liquid streams past the particle at V = re_slip nu / d along +x (the particle's force
// is +x: a settling particle's frame), the Oseen reduction of the response. stretch 2: a box of
// 2L x L x L cells (the lone-sphere box's shape; images: 8 pi mu R_xx = -3.89988 / L).
// alpha_box = -delta u mu d / F; alpha = alpha_box + kStokesletImagesCube d / (8 pi L): the cube's Stokes
// images (Hasimoto's regular part of the periodic Stokeslet, 8 pi mu R_xx = -kStokesletImagesCube / L) removed.
// -8 pi mu R_xx L: the regular part at the origin of the periodic Stokeslet (Hasimoto 1959) for a cube of
// side L, and for a 2L x L x L cell along its long axis (BoxFactor.HasimotoEwaldSum recomputes both).
inline constexpr double kStokesletImagesCube = 3.78306, kStokesletImagesLong211 = 3.89988;

struct SelfResponseMeasurement {
  double alpha_box, alpha;
  double e2;               // the particle's sum_ijk eta^2 (alpha / sqrt(e2) is the table's A)
  double volume_gain = 0;  // in a stream: (u_seen - V)/V without force (the liquid through the own volume)
  long steps;
};
SelfResponseMeasurement measure_self_response(double d_over_dx, double lambda_over_d, double tau, int L,
                                              const double offset[3], double tol = 2e-5, long max_steps = 40000,
                                              double re_slip = 0.0, int stretch = 1);

// The same response in a frozen dense packing (issue 22's question whether the dilute alpha holds):
// N particles of diameter d in a box of nx x nx/2 x nx/2 cells (random packing, seed), all at rest;
// the others resist the liquid with their linear drag -K(phi_seen) u_seen (explicit: the frozen
// neighbours of a Brinkman medium), particle 0 spreads a constant force and is not dragged. Returns
// alpha (the mean over `targets` particles taken in turn as the one that spreads), the dilute alpha
// of the same stencils, c = alpha K/(mu d) with K = K(phi_seen) at a slip Re of 0.3 (the base case's
// particles) and the screening model's c (self_fraction) for the same particles.
struct DenseResponse { double alpha, alpha_dilute, c, c_model, phi_seen; };
DenseResponse measure_dense_self_response(double d, double lambda_over_d, double nu, int nx, std::size_t N,
                                          unsigned long long seed, int targets = 4);

}  // namespace slurry
