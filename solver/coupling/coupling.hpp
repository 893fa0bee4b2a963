// Two-way coupling (Sec. 2.4): the only module that sees both the lattice and the particles.
// Maps particle volume to phi (eq. 10 weights), interpolates u and phi to particles, integrates the
// drag implicitly and spreads -F_D back with the same weights.
#pragma once
#include <cstdint>
#include <vector>

#include "coupling/drag.hpp"
#include "coupling/mapping_kernel.hpp"
#include "lattice/huge_page_buffer.hpp"
#include "lattice/lattice.hpp"
#include "parallel/thread_rows.hpp"
#include "particles/particles.hpp"

namespace slurry {

class Coupling {
 public:
  // lambda = +inf selects uniform mapping (every cell weight 1/cells, coded as global averages).
  Coupling(LatticeGrid grid, double lambda, double max_solids_fraction_cell);
  bool uniform() const { return uniform_; }
  // Walls (issue 23): on a walled axis the plane 0 is solid (lattice/walls.hpp), so a stencil's
  // weights along it are cut to the liquid cells on the particle's side of the wall (1 .. n-1,
  // unwrapped: never through the solid plane to the far side) and renormalised to sum to 1: the
  // liquid receives exactly the volume and the force the particle spreads, and interpolation is a
  // weighted mean over liquid cells. Local mapping only (a walled scene refuses uniform mapping).
  // Off on every axis by default: the periodic box's stencils are unchanged.
  void set_walls(bool x, bool y, bool z);

  // Map particle volumes: phi (solids), phi_c = 1 - phi. Keeps the previous phi_c for d phi_c/dt.
  // Returns the number of cells whose phi was clipped. On the first call phi_c_prev = phi_c.
  std::int64_t map_solids_fraction(const Particles& p);
  // Interpolate the liquid velocity and solids fraction to every particle.
  void interpolate(const Particles& p, const std::vector<double>& ux, const std::vector<double>& uy,
                   const std::vector<double>& uz);
  // Drag, integrated exactly for its linear part together with the liquid's response (see .cpp).
  // u_seen must be the bare liquid velocity j/rho of the step; liquid_accel the acceleration of
  // the liquid by its body force. Updates p.u*, stores the mean drag force of the step in drag_*;
  // F_other = p.f* (gravity, contacts).
  void apply_drag(Particles& p, const DragLaw& law, double dt, const double liquid_accel[3]);
  // physics.drag.velocity: undisturbed (issue 22, coupling/self_response.hpp): eq. 8 on the interpolated
  // velocity less the particle's own disturbance, alpha F/(mu d) (dilute alpha, screened by the
  // neighbours), and on its neighbours' mapped volume, (phi_seen - phi_self)/(1 - exclusion). Local
  // mapping only (with uniform mapping the self-contribution is the box mean, which the remedy removes).
  // alpha_per_sqrt_e2: the table's A (a particle's alpha is A sqrt(sum eta^2) of its stencil).
  void set_undisturbed(double alpha_per_sqrt_e2, double exclusion) {
    alpha_ = alpha_per_sqrt_e2, exclusion_ = exclusion, undisturbed_ = !uniform_;
  }
  bool undisturbed() const { return undisturbed_; }
  // Mean over particles of c = alpha F/(mu d) / |undisturbed slip| in the last apply_drag (0 when interpolated).
  double mean_self_fraction() const { return mean_self_fraction_; }
  // Spread -F_D / Delta^3 with the kernel weights; the lattice force field is fs / phi_c (eq. 4).
  void spread_drag();
  // Interpolate an arbitrary cell field to the particles (vorticity for rotation); out holds one
  // value per particle and must be sized by the caller.
  void interpolate_field(const std::vector<double>& f, std::vector<double>& out) const;

  // The fields the lattice step reads (CellField: on cache lines, lattice/huge_page_buffer.hpp).
  const CellField& liquid_fraction() const { return phic_; }
  const CellField& liquid_fraction_prev() const { return phic_prev_; }
  void set_liquid_fraction_prev(const std::vector<double>& v) { phic_prev_.assign(v.begin(), v.end()); }
  const std::vector<double>& solids_fraction() const { return phi_; }
  void set_force(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& z) {
    fsx_.assign(x.begin(), x.end()), fsy_.assign(y.begin(), y.end()), fsz_.assign(z.begin(), z.end());
  }
  const double* force_x() const { return fsx_.data(); }
  const double* force_y() const { return fsy_.data(); }
  const double* force_z() const { return fsz_.data(); }
  // Per particle, last interpolation: liquid velocity seen and local solids fraction.
  std::vector<double> u_seen_x, u_seen_y, u_seen_z, phi_seen;
  std::vector<double> drag_x, drag_y, drag_z;
  void set_has_previous(bool b) { have_prev_ = b; }
  // Bytes held by the coupling (capacities): the per-cell fields (phi, phi_c, previous phi_c, force)
  // and the per-particle arrays (stencils, interpolated values, drag, spreading order).
  std::size_t cell_bytes() const;
  std::size_t particle_bytes() const;
  // Call after the lattice step: phi_c becomes the previous one.
  void end_step() { phic_prev_ = phic_; have_prev_ = true; }

 private:
  void size_stencils(const Particles& p);
  // Called by every thread of a parallel region: the stencils of this thread's particles, then the
  // plane lists by a counting sort over (plane, slab rank) with per-thread counts (see .cpp).
  void build_stencils_and_planes(const Particles& p);
  // Planes [z0, z1) of thread t of T: contiguous ranges of about equal numbers of plane entries.
  void plane_range(int t, int T, int& z0, int& z1) const;
  // Visits the cells of particle k's stencil with weight scale * eta_ijk (eq. 10), skipping zero rows.
  template <class F>
  void for_each_weight(std::size_t k, double scale, F&& f) const {
    for (int c = 0; c < W_; ++c) for_each_weight_in_plane(k, c, scale, f);
  }
  // The part of particle k's stencil in its c-th z plane (same arithmetic and order as above).
  // Along x it visits the reach_x_[k] cells the kernel reaches, not the zero tail of the W (at
  // lambda = 1.5 Delta: 4 of 5), which adds exactly 0 (the same bytes as visiting it). In a stencil
  // of W > kContiguousRow cells whose x cells do not wrap, every row is visited by index i0 + a
  // rather than through the offset table: the same cells in the same order, and spreading becomes
  // a vector loop. Measured on one process against the table alone (coupling's particle work,
  // 1 thread): 1/1.39 of the time at 13 cells (d = 2 Delta, lambda = 3 d), 1/1.28 at 9, 1/1.08 and
  // 1/1.05 at 7, no change at 5 and 3% more at 4. Narrower stencils (lambda < 2.5 Delta) take the
  // table loop alone: W_ is the same for every particle, so the choice is one predictable branch.
  template <class F>
  void for_each_weight_in_plane(std::size_t k, int c, double scale, F&& f) const {
    if (W_ > kContiguousRow) weights_in_plane<true>(k, c, scale, f);
    else weights_in_plane<false>(k, c, scale, f);
  }
  template <bool kWide, class F>
  void weights_in_plane(std::size_t k, int c, double scale, F& f) const {
    const int reach = reach_x_[k];
    const double* __restrict wx = &w_[k * 3 * W_];
    const double* __restrict wy = wx + W_;
    const std::int32_t* __restrict ix = &cell_[k * 3 * W_];
    const std::int32_t* __restrict iy = ix + W_;
    const double wzs = wx[2 * W_ + c] * scale;
    if (wzs == 0.0) return;
    const std::int64_t zoff = ix[2 * W_ + c];
    // the particle's x cells do not wrap (the same for all its rows): contiguous from ix[0]
    const bool contiguous = kWide && reach >= kContiguousRow && ix[reach - 1] == ix[0] + reach - 1;
    for (int b = 0; b < W_; ++b) {
      const double wyz = wy[b] * wzs;
      if (wyz == 0.0) continue;
      const std::int64_t row = iy[b] + zoff;
      if (contiguous) {
        const std::int64_t i0 = row + ix[0];  // a loop the compiler vectorises
        for (int a = 0; a < reach; ++a) f(i0 + a, wx[a] * wyz);
      } else {
        for (int a = 0; a < reach; ++a) f(row + ix[a], wx[a] * wyz);
      }
    }
  }
  // Plane-owner spreading: each z plane of the grid is written by one thread only, which adds the
  // contributions of the particles whose stencil covers it in the canonical order (see .cpp).
  template <class F> void for_each_plane_entry(int z, F&& f) const {
    for (int e = plane_start_[z]; e < plane_start_[z + 1]; ++e) f(std::size_t(plane_entries_[e].k), plane_entries_[e].c);
  }
  static constexpr int kContiguousRow = 6;  // cells along x from which a row is visited by index
  LatticeGrid grid_;
  bool uniform_;
  bool walled_[3] = {false, false, false}, any_wall_ = false;
  MappingKernel kernel_;
  int W_ = 0;
  double max_phi_;
  // Per particle, contiguous (fewer cache lines to pass between the threads that write them and
  // the plane owners that read them): W weights per axis (x, y, z), and the wrapped cell offsets
  // (32-bit: the constructor refuses grids of more cells).
  std::vector<double> w_;
  std::vector<std::int32_t> cell_;
  std::vector<std::int32_t> reach_x_;           // per particle: cells with a weight along x (<= W)
  int groups_ = 0;                              // z slabs of the canonical summation order
  std::vector<int> rank_of_group_;              // position of each slab in the canonical order
  std::vector<int> slab_;                       // per particle: wrapped z start plane, slab rank
  ThreadRows plane_count_;                      // per thread and (plane, rank): entries, then fill positions
  struct PlaneEntry { int k, c; };              // particle k's c-th z plane of its stencil
  std::vector<int> plane_start_;
  std::vector<PlaneEntry> plane_entries_;       // per z plane, in the canonical order
  std::vector<double> phi_;
  CellField phic_, phic_prev_, fsx_, fsy_, fsz_;
  bool have_prev_ = false;
  double global_phi_ = 0;
  bool undisturbed_ = false;
  double alpha_ = 0, exclusion_ = 0, mean_self_fraction_ = 0, lambda_ = 0;
  std::vector<double> self_fraction_;  // c of each particle in the last apply_drag (undisturbed mode)
};

}  // namespace slurry
