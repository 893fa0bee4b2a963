#include "lattice/lattice.hpp"
#include "parallel/work_split.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

#include "lattice/d3q19.hpp"

#include <omp.h>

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
// the SIMD body at one parity and the scalar path at the other: both round the same (no FMA
// contraction, CMakeLists.txt), which the exact-restart test checks across parities.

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

inline int wrap(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }

// Offsets such that cell x of row (y, z) reads f_q at A[rd[q] + x] and writes f*_q to A[wr[q] + x],
// with s doubles per q-array; valid for every x when parity is 1, for 0 < x < nx - 1 when parity
// is 0 (see end_offsets).
void row_offsets(const LatticeGrid& g, std::int64_t s, int parity, int y, int z, std::int64_t rd[Q], std::int64_t wr[Q]) {
  for (int q = 0; q < Q; ++q) {
    const int qb = opposite[q];
    if (parity == 0) {
      rd[q] = q * s + g.index(0, wrap(y - cy[q], g.ny), wrap(z - cz[q], g.nz)) - cx[q];
      wr[q] = qb * s + g.index(0, wrap(y + cy[q], g.ny), wrap(z + cz[q], g.nz)) + cx[q];
    } else {
      rd[q] = qb * s + g.index(0, y, z);
      wr[q] = q * s + g.index(0, y, z);
    }
  }
}

// The parity-0 row offsets corrected for the single cell x of the row, with the periodic wrap in x
// (a parity-1 step is local: its end cells need no correction, and both callers run it as one loop).
void end_offsets(const LatticeGrid& g, int x, const std::int64_t rd_row[Q], const std::int64_t wr_row[Q],
                 std::int64_t rd[Q], std::int64_t wr[Q]) {
  for (int q = 0; q < Q; ++q) {
    rd[q] = rd_row[q] + cx[q] + wrap(x - cx[q], g.nx) - x;
    wr[q] = wr_row[q] - cx[q] + wrap(x + cx[q], g.nx) - x;
  }
}

// Density and momentum of the 19 populations.
inline void moments(const double f[Q], double& r0, double& jx, double& jy, double& jz) {
  // c_x = +1: 1 7 9 11 13, -1: 2 8 10 12 14; c_y = +1: 3 7 10 15 17, -1: 4 8 9 16 18;
  // c_z = +1: 5 11 14 15 18, -1: 6 12 13 16 17
  jx = ((f[1] - f[2]) + (f[7] - f[8])) + ((f[9] - f[10]) + (f[11] - f[12])) + (f[13] - f[14]);
  jy = ((f[3] - f[4]) + (f[7] - f[8])) + ((f[10] - f[9]) + (f[15] - f[16])) + (f[17] - f[18]);
  jz = ((f[5] - f[6]) + (f[11] - f[12])) + ((f[14] - f[13]) + (f[15] - f[16])) + (f[18] - f[17]);
  r0 = (((f[0] + f[1]) + (f[2] + f[3])) + ((f[4] + f[5]) + (f[6] + f[7]))) +
       (((f[8] + f[9]) + (f[10] + f[11])) + ((f[12] + f[13]) + (f[14] + f[15]))) + ((f[16] + f[17]) + f[18]);
}

// c_q . v with only the non-zero terms of c_q (components -1, 0, 1), in x, y, z order: the same
// value as cx v_x + cy v_y + cz v_z, without the multiplications by 0 that IEEE rules keep.
inline double cdot(int q, double vx, double vy, double vz) {
  const int c[3] = {cx[q], cy[q], cz[q]};
  const double v[3] = {vx, vy, vz};
  double s = 0.0;
  bool any = false;
  for (int a = 0; a < 3; ++a) {
    if (c[a] == 0) continue;
    const double t = c[a] > 0 ? v[a] : -v[a];
    s = any ? s + t : t;
    any = true;
  }
  return s;
}

struct Collision {
  double op, om, kp, km;  // TRT rates and the Guo half-step factors per mode
  double body[3];
  const double *fx, *fy, *fz;        // per-cell force, or null
  const double *phic, *phic_prev;    // phi_c now and before, or null
  double mass_correction;            // with phi_c: f_q += mass_correction w_q rho before the collision
  double *rho, *ux, *uy, *uz;        // macroscopic fields of the collision, from the row's start
  double* source;                    // with phi_c: the mass source S of each cell, from the row's start
};

// Collides cells x0 <= x < x1 of the row starting at cell index `row`. The phi_c neighbours along
// x come from the row's ghost copy (phix[x] = phi_c(x - 1), phix[x + 2] = phi_c(x + 1), with the
// periodic wrap); along y and z from rows ym, yp, zm, zp.
template <bool kForce, bool kPhi>
void collide(double* __restrict A, const Collision& c, const std::int64_t rd_in[Q], const std::int64_t wr_in[Q],
             std::int64_t row, const double* __restrict phix, std::int64_t rym, std::int64_t ryp,
             std::int64_t rzm, std::int64_t rzp, int x0, int x1) {
  std::int64_t rd[Q], wr[Q];
  for (int q = 0; q < Q; ++q) rd[q] = rd_in[q], wr[q] = wr_in[q];
  const double op = c.op, om = c.om, kp = c.kp, km = c.km;
  const double bx = c.body[0], by = c.body[1], bz = c.body[2];
  const double* __restrict phic = c.phic;
  const double* __restrict phic_prev = c.phic_prev;
  const double* __restrict fxp = c.fx;
  const double* __restrict fyp = c.fy;
  const double* __restrict fzp = c.fz;
  double* __restrict rho_out = c.rho;
  double* __restrict ux_out = c.ux;
  double* __restrict uy_out = c.uy;
  double* __restrict uz_out = c.uz;
  double* __restrict src_out = c.source;
  const double mcorr = c.mass_correction;
#pragma GCC ivdep  // each cell reads and writes its own 19 locations: no loop-carried dependence
  for (int x = x0; x < x1; ++x) {
    const std::int64_t i = row + x;
    double f[Q];
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) f[q] = A[rd[q] + x];
    double r0, jx, jy, jz;
    moments(f, r0, jx, jy, jz);
    double dm = 0.0;  // the remedy's mass, spread as w_q dm over the populations (no momentum)
    if constexpr (kPhi) dm = mcorr * r0, r0 += dm;
    double Fx = bx, Fy = by, Fz = bz;
    if constexpr (kForce) Fx += fxp[i], Fy += fyp[i], Fz += fzp[i];
    const double inv = 1.0 / r0;
    const double ux = (jx + 0.5 * Fx) * inv, uy = (jy + 0.5 * Fy) * inv, uz = (jz + 0.5 * Fz) * inv;
    double S = 0.0;  // mass source of eq. 3 per time step: -(rho/phi_c)(d phi_c/dt + u . grad phi_c)
    if constexpr (kPhi) {
      const double p = phic[i];
      const double gx = 0.5 * (phix[x + 2] - phix[x]);
      const double gy = 0.5 * (phic[ryp + x] - phic[rym + x]);
      const double gz = 0.5 * (phic[rzp + x] - phic[rzm + x]);
      const double dt = p - phic_prev[i];
      S = -(r0 / p) * (dt + ux * gx + uy * gy + uz * gz);
    }
    const double rho = kPhi ? r0 + 0.5 * S : r0;
    const double usq = ux * ux + uy * uy + uz * uz;
    const double uF = ux * Fx + uy * Fy + uz * Fz;
    const double base = rho * (1.0 - 1.5 * usq);  // rho (1 - u^2 / (2 cs^2))
    const double se0 = kPhi ? S - 3.0 * uF : -(3.0 * uF);  // even Guo part + source, without w_q, c terms
    // rest population: no odd part
    const double f0 = kPhi ? f[0] + w[0] * dm : f[0];
    A[wr[0] + x] = f0 - op * (f0 - w[0] * base) + kp * (w[0] * se0);
    // The 9 pairs (q, q + 1) = (q, opposite q). With f^+- = (f_q +- f_qb)/2, per pair:
    //   even = kp w (se0 + 9 cu cF) - op (f^+ - w (base + 4.5 rho cu^2))
    //   odd  = km w (3 cF + 3 S cu) - om (f^- - 3 w rho cu)
    // regrouped by powers of cu, with the per-cell factors of the two weight groups (1/18, 1/36)
    // computed once: even = E + cu (a cF + b cu) - (op/2)(f_q + f_qb), odd = cc cF + d cu - (om/2)(f_q - f_qb).
    // The same scheme; the rounding differs from the unregrouped form by a few ulps.
    const double even0 = kp * se0 + op * base;
    const double odd_u = kPhi ? km * S + om * rho : om * rho;
    double E[2], a[2], b[2], cc[2], d[2];
    for (int k = 0; k < 2; ++k) {
      const double wk = w[k == 0 ? 1 : 7];
      E[k] = wk * even0, a[k] = 9.0 * kp * wk, b[k] = (4.5 * op * wk) * rho;
      cc[k] = 3.0 * km * wk, d[k] = (3.0 * wk) * odd_u;
    }
    const double hp = 0.5 * op, hm = 0.5 * om;
#pragma GCC unroll 9
    for (int q = 1; q < Q; q += 2) {
      const int k = q < 7 ? 0 : 1;
      const double cu = cdot(q, ux, uy, uz), cF = cdot(q, Fx, Fy, Fz);
      double fa = A[rd[q] + x], fb = A[rd[q + 1] + x];  // read again, not kept from above: fewer spills
      if constexpr (kPhi) fa += w[q] * dm, fb += w[q] * dm;
      const double even = E[k] + cu * (a[k] * cF + b[k] * cu) - hp * (fa + fb);
      const double odd = cc[k] * cF + d[k] * cu - hm * (fa - fb);
      A[wr[q] + x] = fa + even + odd;
      A[wr[q + 1] + x] = fb + even - odd;
    }
    if constexpr (kPhi) src_out[x] = S;
    rho_out[x] = rho;
    ux_out[x] = ux;
    uy_out[x] = uy;
    uz_out[x] = uz;
  }
}

// Adds the nx cells of one row to the plane's sums (LatticeSums): rho, u from the row's start, the
// weights phi_c and field forces from the row's cell index. Four partial sums, cell x into lane
// x % 4 (the tail into lane 0), combined pairwise: the order is written here, not left to the
// vectoriser, so the bytes do not depend on where the row lies in memory (fields or buffer).
template <bool kWeights, bool kForce, bool kSource>
void add_row_cells(LatticeSums& s, int nx, const double* __restrict rho, const double* __restrict ux,
                   const double* __restrict uy, const double* __restrict uz, const double* __restrict phic,
                   const double* __restrict fx, const double* __restrict fy, const double* __restrict fz,
                   const double* __restrict src, const double b[3]) {
  constexpr int L = 4;
  const double bx = b[0], by = b[1], bz = b[2];
  double m[L] = {}, mx[L] = {}, my[L] = {}, mz[L] = {}, u2[L] = {};
  auto cell = [&](int x, int l) {
    const double p = kWeights ? phic[x] : 1.0;
    // rho + S/2 and F + S u: the post-collision mass, and the collision's rho u plus the halves of the
    // force and of the source's momentum S u that it does not carry
    const double h = kSource ? 0.5 * src[x] : 0.0, w = p * (rho[x] + h);
    const double Fx = kForce ? bx + fx[x] : bx, Fy = kForce ? by + fy[x] : by, Fz = kForce ? bz + fz[x] : bz;
    m[l] += w;
    mx[l] += w * ux[x] + 0.5 * p * Fx;
    my[l] += w * uy[x] + 0.5 * p * Fy;
    mz[l] += w * uz[x] + 0.5 * p * Fz;
    const double q = ux[x] * ux[x] + uy[x] * uy[x] + uz[x] * uz[x];
    u2[l] = u2[l] > q ? u2[l] : q;
  };
  int x = 0;
  for (; x + L <= nx; x += L)
    for (int l = 0; l < L; ++l) cell(x + l, l);
  for (; x < nx; ++x) cell(x, 0);
  auto sum = [](const double* a) { return (a[0] + a[1]) + (a[2] + a[3]); };
  s.mass += sum(m), s.momentum[0] += sum(mx), s.momentum[1] += sum(my), s.momentum[2] += sum(mz);
  s.max_speed_sq = std::max({s.max_speed_sq, u2[0], u2[1], u2[2], u2[3]});
}

// S: the row's mass source (from the row's start), or null where there is none.
void add_row(LatticeSums& s, int nx, std::int64_t row, const double* rho, const double* ux, const double* uy,
             const double* uz, const double* S, const LatticeSources& src) {
  const double* phic = src.liquid_fraction ? src.liquid_fraction + row : nullptr;
  const bool force = src.force_x != nullptr;
  const double *fx = force ? src.force_x + row : nullptr, *fy = force ? src.force_y + row : nullptr;
  const double* fz = force ? src.force_z + row : nullptr;
  const double* b = src.body_force;
  if (S && force) add_row_cells<true, true, true>(s, nx, rho, ux, uy, uz, phic, fx, fy, fz, S, b);
  else if (S) add_row_cells<true, false, true>(s, nx, rho, ux, uy, uz, phic, fx, fy, fz, S, b);
  else if (phic && force) add_row_cells<true, true, false>(s, nx, rho, ux, uy, uz, phic, fx, fy, fz, S, b);
  else if (phic) add_row_cells<true, false, false>(s, nx, rho, ux, uy, uz, phic, fx, fy, fz, S, b);
  else if (force) add_row_cells<false, true, false>(s, nx, rho, ux, uy, uz, phic, fx, fy, fz, S, b);
  else add_row_cells<false, false, false>(s, nx, rho, ux, uy, uz, phic, fx, fy, fz, S, b);
}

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

Lattice::Lattice(LatticeGrid grid, double tau, double trt_magic) : grid_(grid), tau_plus_(tau) {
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
  rho_ = rho, ux_ = ux, uy_ = uy, uz_ = uz;
  fields_current_ = true;
  for (std::int64_t i = 0; i < n; ++i) {
    const double usq = ux[i] * ux[i] + uy[i] * uy[i] + uz[i] * uz[i];
    for (int q = 0; q < Q; ++q) pop()[q * stride_ + i] = equilibrium(q, rho[i], ux[i], uy[i], uz[i], usq);
  }
  parity_ = 0;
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

void Lattice::step(const LatticeSources& s, bool write_fields) {
  const int nx = grid_.nx, ny = grid_.ny, nz = grid_.nz;
  Collision c;
  c.op = omega_plus_, c.om = omega_minus_;
  c.kp = 1.0 - 0.5 * c.op, c.km = 1.0 - 0.5 * c.om;  // Guo half-step factors per TRT mode
  for (int a = 0; a < 3; ++a) c.body[a] = s.body_force[a];
  c.fx = s.force_x, c.fy = s.force_y, c.fz = s.force_z;
  c.phic = s.liquid_fraction, c.phic_prev = s.liquid_fraction_prev;
  c.mass_correction = s.mass_correction, c.source = nullptr;
  c.rho = rho_.data(), c.ux = ux_.data(), c.uy = uy_.data(), c.uz = uz_.data();  // + row per row
  const bool field_force = s.force_x != nullptr, phi = s.liquid_fraction != nullptr && s.mass_source;
  auto run = field_force ? (phi ? &collide<true, true> : &collide<true, false>)
                         : (phi ? &collide<false, true> : &collide<false, false>);
  double* A = pop();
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
#pragma omp parallel
  {
  const double t0 = omp_get_wtime();
  double* buffer = write_fields ? nullptr : row_buffer_.row(omp_get_thread_num());
  double* ghost = phi ? row_buffer_.row(omp_get_thread_num()) + fields_part : nullptr;
  double* source = phi ? ghost + nx + 2 : nullptr;
  std::int64_t z0, z1;
  my_range(nz, z0, z1, split);
  for (int z = int(z0); z < int(z1); ++z) {
    LatticeSums plane;
    for (int y = 0; y < ny; ++y) {
      std::int64_t rd[Q], wr[Q], erd[Q], ewr[Q];
      const std::int64_t row = grid_.index(0, y, z);
      Collision cr = c;  // the row's outputs: the fields, or the buffer
      cr.source = source;  // the row's S, from its start (as rho_out)
      if (buffer) cr.rho = buffer, cr.ux = buffer + nx, cr.uy = buffer + 2 * nx, cr.uz = buffer + 3 * nx;
      else cr.rho += row, cr.ux += row, cr.uy += row, cr.uz += row;
      const std::int64_t rym = grid_.index(0, wrap(y - 1, ny), z), ryp = grid_.index(0, wrap(y + 1, ny), z);
      const std::int64_t rzm = grid_.index(0, y, wrap(z - 1, nz)), rzp = grid_.index(0, y, wrap(z + 1, nz));
      if (ghost) {
        const double* ph = s.liquid_fraction + row;
        ghost[0] = ph[nx - 1], ghost[nx + 1] = ph[0];
        for (int x = 0; x < nx; ++x) ghost[x + 1] = ph[x];
      }
      row_offsets(grid_, stride_, p, y, z, rd, wr);
      if (p == 1) {
        run(A, cr, rd, wr, row, ghost, rym, ryp, rzm, rzp, 0, nx);  // all 19 streams local: one loop
      } else {
        if (nx > 2) run(A, cr, rd, wr, row, ghost, rym, ryp, rzm, rzp, 1, nx - 1);
        // the two end cells of the row, with the periodic wrap in x
        for (int x = 0; x < nx; x += nx - 1) {
          end_offsets(grid_, x, rd, wr, erd, ewr);
          run(A, cr, erd, ewr, row, ghost, rym, ryp, rzm, rzp, x, x + 1);
          if (nx == 1) break;
        }
      }
      add_row(plane, nx, row, cr.rho, cr.ux, cr.uy, cr.uz, source, s);
    }
    plane_sums_[z] = plane;
  }
  split.record(omp_get_thread_num(), omp_get_wtime() - t0);
  }
  sums_ = combine(plane_sums_);
  fields_current_ = write_fields;
  parity_ = 1 - parity_;
}

}  // namespace slurry
