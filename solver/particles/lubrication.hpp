// Radial lubrication of Sec. 2.5, all lubricated pairs together: the result does not depend on the
// order of the pairs (issue 21; it replaces a Gauss-Seidel sweep whose earlier pairs fed later ones).
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "particles/neighbour_search.hpp"
#include "particles/particles.hpp"

namespace slurry {

// F = -3/8 pi nu rho d^2 du_r (1/s - 10/d) for s < d/10, saturated at s = d/100 (resolved: 1/s - 1/s_c, s < s_c).
//
// The scheme (lubrication.cpp). Over a step the other forces (drag, contacts) took the velocities
// from u0 (start of step) to u1. For one isolated pair the radial relative velocity obeys
// dv/dt = -g v + a with g = 2 c dt / m and a = v1 - v0, whose exact solution is
//   v = v0 e^-g + (v1 - v0) phi(g),  phi(g) = (1 - e^-g) / g.
// All pairs at once: the pair impulses lambda (u_j += lambda n / 2, u_i -= lambda n / 2) solve
//   lambda_p = -beta_p (r1 + K lambda)_p - gamma_p r0_p,   i.e.   (diag(1/beta) + K) lambda = -r1 - (gamma/beta) r0,
// with r0 = B u0, r1 = B u1 the radial relative velocities, K = B B^T / 2 (1 on the diagonal,
// +-(n_p . n_q)/2 for pairs that share a particle), beta = (1 - phi)/phi and
// gamma/beta = (phi - e^-g)/(1 - phi): for an isolated pair this is the exact solution above; for
// connected pairs each pair's damping acts on the relative velocity the others leave at the end of
// the step (implicit in the coupling), so no pair order enters. The matrix is symmetric positive
// definite; it is solved by conjugate gradients with the diagonal as preconditioner until
// |residual| <= tolerance |rhs| (2-norms). As g grows, beta ~ g - 1 and the step drives the relative
// velocities to zero without overshoot (L-stable); a loaded contact still passes phi(g) of the
// contact's push (a) through, as the exact pair solution does, so contacts do not sink in.
// Three spheres in a line at g = 1.095 (middle one moving at v): 0.278 / 0.444 / 0.278 v, where the
// matrix exponential gives 0.269 / 0.462 / 0.269 v (tests/unit_lubrication.cpp).
//
// Sums run in a fixed order (per particle over its pairs in pair order; dot products over fixed
// blocks of pairs, the blocks in order), so any thread count gives the same bytes. Systems of
// fewer than 20,000 lubricated pairs are solved on one thread (lubrication.cpp).
struct Lubrication {
  explicit Lubrication(double nu_ = 0.0, double rho_ = 1.0) : nu(nu_), rho(rho_) {}
  double nu, rho;
  // Relative 2-norm residual of the pair system. The system is well conditioned (the residual falls
  // ~0.2x per iteration): 1e-10 takes 16 iterations in the base case, where the velocities' error
  // (~1e-10 of the pair impulses, ~1e-12 u_inf) is far below any observable; the pair order enters
  // only through where CG stops, so a tighter tolerance brings orders together to round-off.
  double tolerance = 1e-10;
  int max_iterations = 200;

  // The gap s_c below which the law acts, Delta; 0: d/10 (the unresolved model). The resolved coupling
  // sets one grid spacing: above it the lattice resolves the gap's flow, below it only the part the
  // lattice misses is added, the law minus its value at s_c (continuous at s_c).
  double cutoff_gap = 0.0;
  double coefficient(double s, double d) const {  // c(s) with F = -c du_r
    const bool unresolved = cutoff_gap <= 0.0;
    if (unresolved ? s >= 0.1 * d : s >= cutoff_gap) return 0.0;
    s = s > 0.01 * d ? s : 0.01 * d;  // std::fmax, inlined (a NaN gap gives 0.01 d either way)
    return 3.0 / 8.0 * M_PI * nu * rho * d * d * (1.0 / s - (unresolved ? 10.0 / d : 1.0 / cutoff_gap));
  }
  // No other forces during the step (start-of-step velocities are the current ones).
  void operator()(Particles& p, const std::vector<Pair>& pairs, double dt) const;
  // u0*: particle velocities at the start of the step (before drag and contacts); p holds u1.
  void operator()(Particles& p, const std::vector<Pair>& pairs, double dt, const std::vector<double>& u0x,
                  const std::vector<double>& u0y, const std::vector<double>& u0z) const;
  // The search's pairs within the cut-off (its active list); parallel.
  void operator()(Particles& p, const NeighbourSearch& ns, double dt, const std::vector<double>& u0x,
                  const std::vector<double>& u0y, const std::vector<double>& u0z) const;

  // Of the last call: lubricated pairs, CG iterations, relative residual reached.
  struct Stats {
    std::int64_t pairs = 0;
    int iterations = 0;
    double residual = 0;
  };
  const Stats& stats() const { return work_.stats; }
  std::size_t bytes() const;  // scratch held (capacities)

 private:
  // Scratch reused from step to step (not part of the model's state: restart files do not need it).
  struct Work {
    std::vector<int> lub;                              // lubricated pairs: indices into the pair list
    std::vector<double> inv_beta, rhs, x, r, z, d, Ad;  // per lubricated pair
    std::vector<double> nx, ny, nz;                    // per lubricated pair: its normal
    std::vector<int> cstart, centry, cfill;            // per involved particle: its lubricated pairs (CSR)
    std::vector<double> csign;                         // per CSR entry: +1 (the particle is j) or -1 (i)
    std::vector<int> involved;                         // particles with a lubricated pair, in index order
    std::vector<int> pos;                              // per particle: its index in involved, or -1
    std::vector<int> end_i, end_j;                     // per lubricated pair: its particles' indices in involved
    std::vector<double> ux, uy, uz;                    // per involved particle: B^T v
    std::vector<double> partial, partial_b;            // per block of pairs: partial dot products
    Stats stats;
  };
  mutable Work work_;
  void solve(Particles& p, const std::vector<Pair>& pairs, const int* act, std::size_t n_act, double dt, const std::vector<double>& u0x, const std::vector<double>& u0y,
             const std::vector<double>& u0z) const;
};

}  // namespace slurry
