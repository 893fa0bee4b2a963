// The lattice core: D3Q19 TRT with Guo forcing and a mass source (eqs. 3-4, PHYSICS.md Sec. 11).
// Knows nothing of particles: it takes per-cell liquid fraction and force fields, or none.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "lattice/huge_page_buffer.hpp"
#include "parallel/thread_rows.hpp"

namespace slurry {
namespace lattice_rows { struct StepPlanes; }
struct BoxWalls;
class WallLinks;

struct LatticeGrid {
  int nx, ny, nz;
  std::int64_t n() const { return std::int64_t(nx) * ny * nz; }
  std::int64_t index(int x, int y, int z) const { return x + std::int64_t(nx) * (y + std::int64_t(ny) * z); }
};

// Inputs of one collide-stream step. Null pointers mean "not present" (single phase, no field force).
struct LatticeSources {
  double body_force[3] = {0, 0, 0};     // uniform force density added to every cell (rho u per step)
  const double* force_x = nullptr;      // per-cell force density, added to body_force
  const double* force_y = nullptr;
  const double* force_z = nullptr;
  const double* liquid_fraction = nullptr;       // phi_c at this step (weights of LatticeSums; 1 if null)
  const double* liquid_fraction_prev = nullptr;  // phi_c at the previous step (backward Euler d phi_c/dt)
  bool mass_source = true;  // false: phi_c only weighs the sums (uniform mapping: d phi_c/dt = 0 exactly)
  // With the mass source: every cell's streamed populations gain mass_correction times its density
  // at rest (f_q += mass_correction w_q rho, momentum unchanged) before the collision: the scene's
  // liquid-mass remedy (periodic_settling.cpp), folded into the step's one pass over the populations.
  double mass_correction = 0.0;
};

// Liquid totals at the end of a step, those of its post-collision populations: mass sum phi_c (rho +
// S/2) and momentum sum phi_c (rho u + F/2 + S u/2), with rho, u those of the collision (which carry
// half of the step's Guo force F = body + field force and half of its mass source S): the other
// halves are added here, so the sums are what the populations hold (sum_q f*_q, sum_q c_q f*_q, each
// weighted by phi_c). And the largest |u|^2 (unweighted). Summed per row in four fixed lanes (lattice.cpp), the rows of a z plane
// in y order, then the planes in z order: the same bytes for any thread count.
struct LatticeSums {
  double mass = 0, momentum[3] = {0, 0, 0}, max_speed_sq = 0;
};

// Doubles from one q-array of the population array to the next for n cells: n padded so that the
// 19 streams of a cell do not share an L1 set (lattice.cpp). The bench's roofline probe uses it too.
std::int64_t population_stride(std::int64_t n);

class Lattice {
 public:
  Lattice(LatticeGrid grid, double tau, double trt_magic);
  ~Lattice();
  Lattice(Lattice&&) noexcept;
  Lattice& operator=(Lattice&&) noexcept;
  const LatticeGrid& grid() const { return grid_; }
  double tau() const { return tau_plus_; }

  // The row kernels each step parity runs (lattice_rows.hpp): the build's baseline (x86-64-v3, AVX2,
  // loops the compiler vectorises) or the AVX-512 build, whose rows of nx = 8 K cells run explicit
  // 8-cell vectors with every population access on a cache line, and whose other rows (the tank's
  // W + 1) run 8-cell vectors unaligned (lattice_rows.inc), with the Smagorinsky rates per cell too.
  // Both give the same bytes; they differ in speed only. Default: AVX-512 where the CPU has it;
  // SLURRY_LATTICE_KERNELS=avx2 or avx512 in the environment sets both parities.
  enum class Kernels { avx2, avx512 };
  void select_kernels(Kernels parity0, Kernels parity1);  // throws where AVX-512 is not available
  Kernels kernels(int parity) const { return kernel_kind_[parity]; }
  static bool avx512_available();
  static std::array<Kernels, 2> default_kernels(const LatticeGrid& grid);  // per parity, as the constructor picks

  // One fused stream + collide step, in place (AA pattern: one population array). The result is the
  // same scheme as a two-array pull step. Always sets sums(); writes the rho/u fields of the
  // collision only when write_fields (32 B a cell less to write, plus their write-allocate, on the
  // steps where nothing reads the fields: the populations and sums are the same either way).
  void step(const LatticeSources& src, bool write_fields = true);
  const LatticeSums& sums() const { return sums_; }
  // The sums of the rho/u fields as they stand (after initialise*), by the same code and order as
  // step's: equal to sums() bit for bit after a step that wrote the fields.
  LatticeSums field_sums(const LatticeSources& src) const;
  // True while rho(), ux() ... hold the last collision's values (false after a step that did not
  // write them, or after set_populations).
  bool fields_current() const { return fields_current_; }

  // Walls (walls.hpp): solid planes at index 0 of the walled axes, their links closed after every
  // step. Absent by default: the periodic box's step has no wall work at all. Call before or after
  // initialise*; the populations as they stand are made consistent with the walls at once.
  void set_walls(const BoxWalls& walls);
  const WallLinks* walls() const { return walls_.get(); }

  // Smagorinsky sub-grid model (Hou et al. 1996) in the TRT collision: tau+ per cell from the
  // local non-equilibrium momentum flux, nu_t = (C Delta)^2 |S|, tau- from the magic parameter.
  // C = 0: off (the default; the periodic box's step is then the plain one, to the byte). With C > 0
  // the baseline build runs the per-cell loop `collide`, the AVX-512 build its vector kernels with
  // the rates per cell (the same bytes). Allowed 0 <= C <= 1.
  void set_smagorinsky(double c);
  double smagorinsky() const { return smagorinsky_; }

  // Bare velocity j/rho of the streamed populations, at the start of the coming step, before any
  // force of the step. The coupling interpolates this, not the previous step's velocity: a lagged
  // liquid velocity makes the two-way drag exchange unstable in dense regions.
  void bare_velocity(std::vector<double>& ux, std::vector<double>& uy, std::vector<double>& uz) const;
  // The same j/rho at the listed cells only (cell indices, any order, repeats allowed; the same bytes
  // as bare_velocity there), the other entries left as they are: for a scene that reads a few cells
  // (the tank's impeller, without particles). The vectors are sized n() if they are not.
  void bare_velocity_at(const std::vector<std::int64_t>& cells, std::vector<double>& ux, std::vector<double>& uy,
                        std::vector<double>& uz) const;

  // Macroscopic fields of the last collision: rho and the second-order velocity (incl. half force);
  // CellFields, as the step writes them 8 cells a vector.
  const CellField& rho() const { return rho_; }
  const CellField& ux() const { return ux_; }
  const CellField& uy() const { return uy_; }
  const CellField& uz() const { return uz_; }

  // Set equilibrium at density rho0 and velocity u (fills the macroscopic fields too).
  void initialise(double rho0, double u0x, double u0y, double u0z);
  void initialise_fields(const std::vector<double>& rho, const std::vector<double>& ux,
                         const std::vector<double>& uy, const std::vector<double>& uz);

  // Populations in the canonical layout, SoA f[q * n + cell]: the post-collision populations of the
  // last step, not yet streamed (what a two-array pull scheme stores), whatever the AA parity.
  // For restart files.
  std::vector<double> populations() const;
  // Sets the populations from the canonical layout (19 n values); rho/u are left alone.
  void set_populations(std::vector<double> f);
  // Steps since initialise*/set_populations modulo 2: 0 means the array holds the canonical
  // layout, 1 that it holds the streamed populations in the opposite slots (lattice.cpp).
  int parity() const { return parity_; }
  // Bytes held: the population buffer (padded, see population_stride), rho, u and the per-plane sums.
  std::size_t bytes() const {
    return f_.size() * sizeof(double) + (rho_.capacity() + ux_.capacity() + uy_.capacity() + uz_.capacity()) * sizeof(double) +
           plane_sums_.capacity() * sizeof(LatticeSums) + row_buffer_.bytes() + walls_bytes();
  }

 private:
  LatticeGrid grid_;
  double tau_plus_, omega_plus_, omega_minus_, magic_, smagorinsky_ = 0.0;
  // rho, u and the coupling fields (std::vectors, 16 bytes past a page) stream through L1 sets 0
  // and 1: f_0 starts 4 cache lines past the (2 MiB aligned) start of f_.
  static constexpr std::int64_t kLead = 4 * 8;
  std::int64_t stride_;  // population_stride(n)
  HugePageBuffer f_;     // AA pattern, pop()[q * stride_ + cell], see lattice.cpp
  double* pop() { return f_.data() + kLead; }
  const double* pop() const { return f_.data() + kLead; }
  int parity_ = 0;
  using RowKernels = void (*)(const lattice_rows::StepPlanes&, int, int);
  RowKernels kernels_[2];
  Kernels kernel_kind_[2];
  CellField rho_, ux_, uy_, uz_;
  bool fields_current_ = true;
  LatticeSums sums_;
  std::unique_ptr<WallLinks> walls_;  // null: no walls
  std::size_t walls_bytes() const;
  std::vector<LatticeSums> plane_sums_;  // per z plane, combined in z order
  ThreadRowsOf<double> row_buffer_;      // per thread: rho, u of one row when the fields are not written, and
                                         // the row's phi_c with a ghost cell at each end (the x wrap of the gradient)
};

}  // namespace slurry
