#include "lattice/lattice.hpp"
#include "parallel/work_split.hpp"

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>

#include <omp.h>

#include "lattice/d3q19.hpp"
#include "lattice/lattice_rows.hpp"
#include "lattice/walls.hpp"

#define SLURRY_PLANES planes_avx2
#include "lattice/lattice_rows.inc"

// In-place streaming, AA pattern (Bailey et al. 2009): one population array A, two kinds of step.
// The canonical layout is the one a two-array pull scheme stores: P[q][x] = f*_q(x), the
// post-collision populations of the last step, not yet streamed (the next step pulls P[q][x - c_q]).
//   parity 0 (A = P):
//     cell x reads f_q = A[q][x - c_q], collides, writes f*_q to A[qb][x + c_q]
//   parity 1 (A[qb][x] = P[q][x - c_q]: streamed, in the opposite slot):
//     cell x reads f_q = A[qb][x], collides, writes f*_q to A[q][x]            (all local)
// Either way each cell reads and writes the same 19 locations, which no other cell touches, so the
// update is in place and race-free; after a parity-1 step A = P again. Both kinds feed the
// collision the same f_q(x) as a two-array pull step would. Per row the 19 read and write offsets
// are computed once; the x loop is a plain SIMD loop over contiguous memory. A parity-1 step is
// local, so a whole row is one loop from its first cell (64-byte aligned when nx is a multiple of 8:
// the q-arrays start on cache lines, population_stride); a parity-0 step handles
// the periodic wrap in x by giving the two end cells of a row their own offsets. A cell may so take
// the SIMD body at one parity and the scalar path at the other: both round the same (fused
// multiply-adds only where the source writes them, std::fma, and no contraction: CMakeLists.txt),
// which the exact-restart test checks across parities. The row kernels
// live in lattice_rows.inc, built twice (this file: the baseline; lattice_avx512.cpp: AVX-512, whose
// rows of nx = 8 K cells run 8-cell vectors on cache-line boundaries at both parities, the parity-0
// shifts done in registers, and other rows 8 cells a vector unaligned); Lattice::select_kernels
// chooses per parity, the bytes are the same.

namespace slurry {
using namespace d3q19;

// Doubles per q-array: n rounded up to 4 KiB, plus kPadLines cache lines. With a stride that is a
// multiple of 4 KiB (n = 2^k, 64^3, 192^3) the 19 streams of a cell map to one L1 set (12 ways)
// and alias in the 4 KiB store-to-load check; the pad puts each stream 2 sets past the last.
std::int64_t population_stride(std::int64_t n) {
  constexpr std::int64_t kPadLines = 2;
  return (n + 511) / 512 * 512 + 8 * kPadLines;
}

namespace {
LatticeSums combine(const std::vector<LatticeSums>& planes) {
  LatticeSums t;
  for (const auto& s : planes) {
    t.mass += s.mass;
    for (int a = 0; a < 3; ++a) t.momentum[a] += s.momentum[a];
    t.max_speed_sq = std::max(t.max_speed_sq, s.max_speed_sq);
  }
  return t;
}

// j/rho of the populations cells x0 <= x < x1 would read.
void bare_cells(const double* __restrict A, const std::int64_t rd_in[Q], std::int64_t row, double* __restrict vx,
                double* __restrict vy, double* __restrict vz, int x0, int x1) {
  std::int64_t rd[Q];
  for (int q = 0; q < Q; ++q) rd[q] = rd_in[q];
#pragma GCC ivdep  // reads only
  for (int x = x0; x < x1; ++x) {
    double f[Q];
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) f[q] = A[rd[q] + x];
    double r0, jx, jy, jz;
    moments(f, r0, jx, jy, jz);
    const double inv = 1.0 / r0;
    vx[row + x] = jx * inv, vy[row + x] = jy * inv, vz[row + x] = jz * inv;
  }
}

}  // namespace

bool Lattice::avx512_available() { return lattice_rows::avx512_supported(); }

void Lattice::select_kernels(Kernels parity0, Kernels parity1) {
  const Kernels k[2] = {parity0, parity1};
  for (int p = 0; p < 2; ++p) {
    if (k[p] == Kernels::avx512 && !avx512_available())
      throw std::invalid_argument("lattice kernels: avx512 asked for, but this CPU or build has no AVX-512 (allowed: avx2)");
    kernel_kind_[p] = k[p];
    kernels_[p] = k[p] == Kernels::avx512 ? &lattice_rows::planes_avx512 : &lattice_rows::planes_avx2;
  }
}

std::array<Lattice::Kernels, 2> Lattice::default_kernels(const LatticeGrid&) {  // the same for any nx
  const char* env = std::getenv("SLURRY_LATTICE_KERNELS");
  const std::string choice = env ? env : "auto";
  if (choice == "avx2") return {Kernels::avx2, Kernels::avx2};
  if (choice == "avx512") return {Kernels::avx512, Kernels::avx512};
  if (choice != "auto" && !choice.empty())
    throw std::invalid_argument("SLURRY_LATTICE_KERNELS = '" + choice + "' (allowed: auto, avx2, avx512)");
  const Kernels best = avx512_available() ? Kernels::avx512 : Kernels::avx2;
  return {best, best};
}

Lattice::Lattice(LatticeGrid grid, double tau, double trt_magic) : grid_(grid), tau_plus_(tau), magic_(trt_magic) {
  const auto k = default_kernels(grid);
  select_kernels(k[0], k[1]);
  omega_plus_ = 1.0 / tau;
  const double tau_minus = 0.5 + trt_magic / (tau - 0.5);  // Lambda = (tau+ - 1/2)(tau- - 1/2)
  omega_minus_ = 1.0 / tau_minus;
  const auto n = grid_.n();
  stride_ = population_stride(n);
  f_ = HugePageBuffer(std::size_t(Q * stride_ + kLead));
  rho_.assign(n, 1.0);
  ux_.assign(n, 0.0);
  uy_.assign(n, 0.0);
  uz_.assign(n, 0.0);
  initialise(1.0, 0, 0, 0);
}

Lattice::~Lattice() = default;
Lattice::Lattice(Lattice&&) noexcept = default;
Lattice& Lattice::operator=(Lattice&&) noexcept = default;

void Lattice::set_walls(const BoxWalls& walls) {
  walls_ = walls.any() ? std::make_unique<WallLinks>(grid_, stride_, walls) : nullptr;
  if (walls_) walls_->apply(pop(), 1 - parity_);  // as if the last step had closed them
}

void Lattice::set_smagorinsky(double c) {
  if (!(c >= 0.0 && c <= 1.0))
    throw std::invalid_argument("Smagorinsky constant C = " + std::to_string(c) + " (allowed: 0 <= C <= 1; 0: off)");
  smagorinsky_ = c;
}

std::size_t Lattice::walls_bytes() const { return walls_ ? walls_->bytes() : 0; }

static inline double equilibrium(int q, double rho, double ux, double uy, double uz, double usq) {
  const double cu = cx[q] * ux + cy[q] * uy + cz[q] * uz;
  return w[q] * rho * (1.0 + 3.0 * cu + 4.5 * cu * cu - 1.5 * usq);
}

void Lattice::initialise(double rho0, double u0x, double u0y, double u0z) {
  const auto n = grid_.n();
  std::vector<double> r(n, rho0), a(n, u0x), b(n, u0y), c(n, u0z);
  initialise_fields(r, a, b, c);
}

void Lattice::initialise_fields(const std::vector<double>& rho, const std::vector<double>& ux,
                                const std::vector<double>& uy, const std::vector<double>& uz) {
  const auto n = grid_.n();
  for (const auto* v : {&rho, &ux, &uy, &uz})
    if (std::int64_t(v->size()) != n)
      throw std::invalid_argument("Lattice::initialise_fields: a field of " + std::to_string(v->size()) +
                                  " values for a grid of " + std::to_string(n) + " cells");
  rho_.assign(rho.begin(), rho.end()), ux_.assign(ux.begin(), ux.end());
  uy_.assign(uy.begin(), uy.end()), uz_.assign(uz.begin(), uz.end());
  fields_current_ = true;
  for (std::int64_t i = 0; i < n; ++i) {
    const double usq = ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i];
    for (int q = 0; q < Q; ++q) pop()[q * stride_ + i] = equilibrium(q, rho[i], ux[i], uy[i], uz[i], usq);
  }
  parity_ = 0;
  if (walls_) walls_->apply(pop(), 1);
}

std::vector<double> Lattice::populations() const {
  const std::int64_t n = grid_.n();
  std::vector<double> out(Q * n);
  if (parity_ == 0) {
    for (int q = 0; q < Q; ++q)
      for (std::int64_t i = 0; i < n; ++i) out[q * n + i] = pop()[q * stride_ + i];
    return out;
  }
  for (int z = 0; z < grid_.nz; ++z)
    for (int y = 0; y < grid_.ny; ++y)
      for (int x = 0; x < grid_.nx; ++x)
        for (int q = 0; q < Q; ++q) {  // P[q][x] = A[qb][x + c_q]
          const auto to = grid_.index(wrap(x + cx[q], grid_.nx), wrap(y + cy[q], grid_.ny), wrap(z + cz[q], grid_.nz));
          out[q * n + grid_.index(x, y, z)] = pop()[opposite[q] * stride_ + to];
        }
  return out;
}

void Lattice::set_populations(std::vector<double> f) {
  const std::int64_t n = grid_.n();
  if (std::int64_t(f.size()) != Q * n)
    throw std::invalid_argument("Lattice::set_populations: expected 19 values per cell");
  for (int q = 0; q < Q; ++q)
    for (std::int64_t i = 0; i < n; ++i) pop()[q * stride_ + i] = f[q * n + i];
  parity_ = 0;
  fields_current_ = false;
}

LatticeSums Lattice::field_sums(const LatticeSources& src) const {
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  std::vector<LatticeSums> planes(nz);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y) {
      const std::int64_t row = grid_.index(0, y, z);
      add_row(planes[z], nx, row, &rho_[row], &ux_[row], &uy_[row], &uz_[row], nullptr, src);  // no step: no source
    }
  return combine(planes);
}

void Lattice::bare_velocity(std::vector<double>& vx, std::vector<double>& vy, std::vector<double>& vz) const {
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  const std::int64_t n = grid_.n();
  vx.resize(n), vy.resize(n), vz.resize(n);
  const double* A = pop();
  const int p = parity_;
#pragma omp parallel
  {
  std::int64_t z0, z1;
  my_range(nz, z0, z1, WorkSplit::lattice());  // the thread's planes, as in step()
  for (int z = int(z0); z < int(z1); ++z)
    for (int y = 0; y < ny; ++y) {
      std::int64_t rd[Q], wr[Q], erd[Q], ewr[Q];
      const std::int64_t row = grid_.index(0, y, z);
      row_offsets(grid_, stride_, p, y, z, rd, wr);
      if (p == 1) {
        bare_cells(A, rd, row, vx.data(), vy.data(), vz.data(), 0, nx);  // all local: one loop
      } else {
        if (nx > 2) bare_cells(A, rd, row, vx.data(), vy.data(), vz.data(), 1, nx - 1);
        for (int x = 0; x < nx; x += nx - 1) {  // the two end cells of the row, with the wrap in x
          end_offsets(grid_, x, rd, wr, erd, ewr);
          bare_cells(A, erd, row, vx.data(), vy.data(), vz.data(), x, x + 1);
          if (nx == 1) break;
        }
      }
    }
  }
}

void Lattice::bare_velocity_at(const std::vector<std::int64_t>& cells, std::vector<double>& vx, std::vector<double>& vy,
                               std::vector<double>& vz) const {
  const int nx = grid_.nx, ny = grid_.ny;
  const std::int64_t n = grid_.n();
  if (std::int64_t(vx.size()) != n) vx.resize(n);
  if (std::int64_t(vy.size()) != n) vy.resize(n);
  if (std::int64_t(vz.size()) != n) vz.resize(n);
  std::int64_t rd[Q], wr[Q], erd[Q], ewr[Q], row = -1;
  for (const std::int64_t i : cells) {  // bare_velocity's cell alone: its row's offsets (once for a run of
    const int x = int(i % nx);          // cells in one row, as a stencil lists them), at parity 0 those of its x
    if (i - x != row) row = i - x, row_offsets(grid_, stride_, parity_, int(i / nx % ny), int(i / (std::int64_t(nx) * ny)), rd, wr);
    if (parity_ == 0) end_offsets(grid_, x, rd, wr, erd, ewr);
    bare_cells(pop(), parity_ == 0 ? erd : rd, row, vx.data(), vy.data(), vz.data(), x, x + 1);
  }
}

void Lattice::step(const LatticeSources& s, bool write_fields) {
  const int nx = grid_.nx, nz = grid_.nz;
  Collision c;
  c.op = omega_plus_, c.om = omega_minus_;
  c.kp = 1.0 - 0.5 * c.op, c.km = 1.0 - 0.5 * c.om;  // Guo half-step factors per TRT mode
  for (int a = 0; a < 3; ++a) c.body[a] = s.body_force[a];
  c.fx = s.force_x, c.fy = s.force_y, c.fz = s.force_z;
  c.phic = s.liquid_fraction, c.phic_prev = s.liquid_fraction_prev;
  c.mass_correction = s.mass_correction, c.source = nullptr;
  c.rho = rho_.data(), c.ux = ux_.data(), c.uy = uy_.data(), c.uz = uz_.data();  // + row per row
  c.smag18 = 18.0 * std::sqrt(2.0) * smagorinsky_ * smagorinsky_, c.tau0 = tau_plus_, c.magic = magic_;
  const bool field_force = s.force_x != nullptr, phi = s.liquid_fraction != nullptr && s.mass_source;
  const int p = parity_;
  plane_sums_.resize(nz);
  // Without the fields, a row's rho, u go to a per-thread buffer that stays in L1 for add_row.
  // With phi_c, each row's phi_c is copied there with one ghost cell at each end (the x wrap).
  const std::size_t fields_part = write_fields ? 0 : 4 * std::size_t(nx);
  // and the row's mass source S after it (the sums add the half of it the collision's rho lacks).
  if (!write_fields || phi) row_buffer_.resize(omp_get_max_threads(), fields_part + (phi ? 2 * std::size_t(nx) + 2 : 0));

  // The thread's planes by the lattice's own split (WorkSplit::lattice()), adapted to the cores'
  // streaming speeds measured here; the planes differ from those of its particles only near the
  // share boundaries.
  WorkSplit& split = WorkSplit::lattice();
  split.adapt(omp_get_max_threads());
  lattice_rows::StepPlanes shared{grid_, stride_, p, pop(), c, &s, phi, field_force, nullptr, nullptr, nullptr,
                                  plane_sums_.data()};
  if (walls_) for (int a = 0; a < 3; ++a) shared.walled[a] = walls_->walls().walled(a);
#pragma omp parallel
  {
  const double t0 = omp_get_wtime();
  lattice_rows::StepPlanes a = shared;
  double* buffer = write_fields ? nullptr : row_buffer_.row(omp_get_thread_num());
  double* ghost = phi ? row_buffer_.row(omp_get_thread_num()) + fields_part : nullptr;
  double* source = phi ? ghost + nx + 2 : nullptr;
  std::int64_t z0, z1;
  my_range(nz, z0, z1, split);
  a.buffer = buffer, a.ghost = ghost, a.source = source;
  kernels_[p](a, int(z0), int(z1));
  split.record(omp_get_thread_num(), omp_get_wtime() - t0);
  }
  if (walls_) walls_->apply(pop(), p);  // the links into the solid planes (walls.hpp)
  sums_ = combine(plane_sums_);
  fields_current_ = write_fields;
  parity_ = 1 - parity_;
}

}  // namespace slurry
