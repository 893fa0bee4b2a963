// The lattice step's row kernels (lattice.cpp): included by exactly two translation units, lattice.cpp
// (the build's baseline, x86-64-v3: AVX2) and lattice_avx512.cpp (the same source for AVX-512,
// 512-bit vectors), each defining SLURRY_PLANES as the name of its entry. Everything else here has
// internal linkage, so the two copies never mix. The arithmetic is written out (fused multiply-adds
// only where written, no contraction or reassociation, fixed lanes in the sums), so both give the
// same bytes (unit_lattice_isa).
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "lattice/d3q19.hpp"
#include "lattice/lattice_rows.hpp"

#ifndef SLURRY_PLANES
#error "define SLURRY_PLANES before including lattice_rows.inc"
#endif

namespace slurry {
using namespace d3q19;
namespace {
// The collision's helpers are inlined into every row kernel: the kernels are many (sources, parity,
// Smagorinsky), and past GCC's unit-growth limit it left `moments` out of line in most of them.
#define SLURRY_INLINE [[gnu::always_inline]] inline

SLURRY_INLINE int wrap(int i, int n) { return i < 0 ? i + n : (i >= n ? i - n : i); }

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

// a b + c rounded once (IEEE fma): the same bytes in both builds, vectorised or not.
SLURRY_INLINE double fmadd(double a, double b, double c) { return std::fma(a, b, c); }
SLURRY_INLINE double vsqrt(double a) { return std::sqrt(a); }  // IEEE-rounded, as the vector one
#ifdef SLURRY_ALIGNED_ROWS
using Vec = double __attribute__((vector_size(64)));  // 8 cells (one cache line in the aligned rows)
SLURRY_INLINE Vec splat(double a) { return Vec{a, a, a, a, a, a, a, a}; }
SLURRY_INLINE Vec fmadd(Vec a, Vec b, Vec c) { return Vec(_mm512_fmadd_pd(__m512d(a), __m512d(b), __m512d(c))); }
SLURRY_INLINE Vec fmadd(double a, Vec b, Vec c) { return fmadd(splat(a), b, c); }
SLURRY_INLINE Vec vsqrt(Vec a) { return Vec(_mm512_sqrt_pd(__m512d(a))); }
#endif

// Density and momentum of the 19 populations.
template <class T>  // double, or a vector of them (Vec): the same expressions per lane
SLURRY_INLINE void moments(const T f[Q], T& r0, T& jx, T& jy, T& jz) {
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
template <class T>
SLURRY_INLINE T cdot(int q, T vx, T vy, T vz) {
  const int c[3] = {cx[q], cy[q], cz[q]};
  const T v[3] = {vx, vy, vz};
  T s{};
  bool any = false;
  for (int a = 0; a < 3; ++a) {
    if (c[a] == 0) continue;
    const T t = c[a] > 0 ? v[a] : -v[a];
    s = any ? s + t : t;
    any = true;
  }
  return s;
}


// The collision's rates, copied from the Collision into each kernel's locals (stores through the
// population pointer could alias the Collision's fields, so read there they would be reloaded per cell).
struct Rates {
  double op, om, kp, km;    // the row's TRT rates and Guo factors (without the Smagorinsky model)
  double smag18, tau0, magic;  // the Smagorinsky model's constants (Collision)
};
SLURRY_INLINE Rates rates_of(const Collision& c) { return {c.op, c.om, c.kp, c.km, c.smag18, c.tau0, c.magic}; }

// The Smagorinsky rates of one cell (Hou et al. 1996): tau+ = (tau0 + sqrt(tau0^2 + 18 sqrt(2) C^2
// |Pi| / rho)) / 2 with Pi the non-equilibrium momentum flux sum_q c c (f_q - f_q^eq), less the
// Guo force's part -(u F + F u)/2, and tau- from the magic parameter (Lambda = (tau+ - 1/2)(tau- - 1/2),
// so the walls stay where the magic parameter puts them). f: the streamed populations, without the
// remedy's w_q dm (the collision adds it; its dm/3 on the diagonal is in `third`). T: double, or a
// vector of them (Vec), lane by lane the same operations.
template <class T>
SLURRY_INLINE void smagorinsky_rates(const T f[Q], T dm, T rho, T ux, T uy, T uz, T Fx, T Fy, T Fz, const Rates& c, T& op,
                              T& om, T& kp, T& km) {
  const T third = (rho - dm) / 3.0;  // rho/3 - dm/3: the equilibrium's and the remedy's diagonal
  const T pxx = (((f[1] + f[2]) + (f[7] + f[8])) + ((f[9] + f[10]) + (f[11] + f[12])) + (f[13] + f[14])) - third - rho * ux * ux + ux * Fx;
  const T pyy = (((f[3] + f[4]) + (f[7] + f[8])) + ((f[9] + f[10]) + (f[15] + f[16])) + (f[17] + f[18])) - third - rho * uy * uy + uy * Fy;
  const T pzz = (((f[5] + f[6]) + (f[11] + f[12])) + ((f[13] + f[14]) + (f[15] + f[16])) + (f[17] + f[18])) - third - rho * uz * uz + uz * Fz;
  const T pxy = ((f[7] + f[8]) - (f[9] + f[10])) - rho * ux * uy + 0.5 * (ux * Fy + uy * Fx);
  const T pxz = ((f[11] + f[12]) - (f[13] + f[14])) - rho * ux * uz + 0.5 * (ux * Fz + uz * Fx);
  const T pyz = ((f[15] + f[16]) - (f[17] + f[18])) - rho * uy * uz + 0.5 * (uy * Fz + uz * Fy);
  const T pp = (pxx * pxx + pyy * pyy + pzz * pzz) + 2.0 * (pxy * pxy + pxz * pxz + pyz * pyz);
  const T tau = 0.5 * (c.tau0 + vsqrt(c.tau0 * c.tau0 + c.smag18 * vsqrt(pp) / rho));
  op = 1.0 / tau, om = 1.0 / (0.5 + c.magic / (tau - 0.5));
  kp = 1.0 - 0.5 * op, km = 1.0 - 0.5 * om;
}

// The velocity u = (j + F/2)/r0 and, with the mass source (kPhi), S of eq. 3 per time step,
// -(r0/phi_c)(d phi_c/dt + u . grad phi_c), from the central differences dx, dy, dz = phi_c(+1) -
// phi_c(-1) (twice grad phi_c) and dphi = phi_c - phi_c before; rho = r0 + S/2. One division,
// 1/(r0 phi_c), gives both 1/r0 and r0/phi_c (phi_c >= 0.01: the coupling clips the solids fraction
// at physics.max_solids_fraction_cell <= 0.99). T: double, or a vector of them (Vec), lane by lane.
template <bool kPhi, class T>
SLURRY_INLINE void velocity_and_source(T r0, T jx, T jy, T jz, T Fx, T Fy, T Fz, T p, T dx, T dy, T dz, T dphi, T& ux,
                                T& uy, T& uz, T& S, T& rho) {
  T inv, rop{};
  if constexpr (kPhi) {
    const T r = 1.0 / (r0 * p);
    inv = p * r, rop = (r0 * r0) * r;
  } else {
    inv = 1.0 / r0;
  }
  ux = fmadd(0.5, Fx, jx) * inv, uy = fmadd(0.5, Fy, jy) * inv, uz = fmadd(0.5, Fz, jz) * inv;
  S = T{};
  if constexpr (kPhi) S = -rop * fmadd(0.5, fmadd(ux, dx, fmadd(uy, dy, uz * dz)), dphi);
  rho = kPhi ? fmadd(0.5, S, r0) : r0;
}

// The collision (TRT, Guo forcing, the source) per pair (q, qb = q + 1 = opposite q), f^+- = (f_q +- f_qb)/2:
//   f*_q = f_q - op (f^+ - w (base + 4.5 rho cu^2)) + kp w (se0 + 9 cu cF)      (even part)
//              - om (f^- - 3 w rho cu) + km w (3 cF + 3 S cu)                   (odd part)
// with base = rho (1 - u^2 / (2 cs^2)) and se0 = S - 3 u . F, written as f*_q = al f_q + be f_qb + T1 + T2
// and f*_qb = al f_qb + be f_q + T1 - T2 with al = 1 - (op + om)/2, be = (om - op)/2,
// T1 = w G + cu (a cF + b cu), T2 = cc cF + d cu, and the remedy's mass w_q dm folded into G (it
// enters as (al + be) w dm = (1 - op) w dm), in fused multiply-adds. The rest population has no odd
// part: f*_0 = (1 - op) f_0 + w_0 G. Per cell, these terms; per weight group k (w_1 = 1/18 on the
// axes, w_7 = 1/36 on the diagonals) E, a, b, cc, d. R: the rates' type, double (one set for the
// row) or T (the Smagorinsky model's, per cell).
template <class T, class R = double>
struct CollisionTerms {
  T G, E[2], b[2], d[2];
  R a[2], cc[2], al, be, keep;  // keep = 1 - op
};
template <bool kPhi, class T, class R>
SLURRY_INLINE CollisionTerms<T, R> collision_terms(T ux, T uy, T uz, T Fx, T Fy, T Fz, T rho, T S, T dm, R op, R om, R kp, R km) {
  CollisionTerms<T, R> t;
  const T usq = ux * ux + uy * uy + uz * uz;
  const T uF = ux * Fx + uy * Fy + uz * Fz;
  const T base = rho * (1.0 - 1.5 * usq);
  const T se0 = kPhi ? S - 3.0 * uF : -(3.0 * uF);
  t.G = kp * se0 + op * base;
  if constexpr (kPhi) t.G += (1.0 - op) * dm;
  const T odd_u = kPhi ? km * S + om * rho : om * rho;
  for (int k = 0; k < 2; ++k) {
    const double wk = w[k == 0 ? 1 : 7];
    t.E[k] = wk * t.G, t.a[k] = 9.0 * kp * wk, t.b[k] = (4.5 * op * wk) * rho;
    t.cc[k] = 3.0 * km * wk, t.d[k] = (3.0 * wk) * odd_u;
  }
  t.al = 1.0 - 0.5 * (op + om), t.be = 0.5 * (om - op), t.keep = 1.0 - op;
  return t;
}
template <class T, class R>
SLURRY_INLINE T collide_rest(const CollisionTerms<T, R>& t, T f0) { return fmadd(t.keep, f0, w[0] * t.G); }
// f*_q and f*_qb of pair q (weight group k = q < 7 ? 0 : 1), cu = c_q . u, cF = c_q . F.
template <class T, class R>
SLURRY_INLINE void collide_pair(const CollisionTerms<T, R>& t, int k, T cu, T cF, T fa, T fb, T& out_a, T& out_b) {
  const T t1 = fmadd(cu, fmadd(t.a[k], cF, t.b[k] * cu), t.E[k]), t2 = fmadd(t.cc[k], cF, t.d[k] * cu);
  out_a = fmadd(t.al, fa, fmadd(t.be, fb, t1 + t2));
  out_b = fmadd(t.al, fb, fmadd(t.be, fa, t1 - t2));
}

// The collision's terms of a cell (or 8 of them, T = Vec) with the row's rates, or (kSgs) the
// Smagorinsky model's from the cell's own streamed populations f.
template <bool kPhi, bool kSgs, class T>
SLURRY_INLINE CollisionTerms<T, std::conditional_t<kSgs, T, double>> cell_terms(const T f[Q], T dm, T rho, T ux, T uy, T uz, T Fx,
                                                                         T Fy, T Fz, T S, const Rates& c) {
  if constexpr (kSgs) {
    T op, om, kp, km;
    smagorinsky_rates(f, dm, rho, ux, uy, uz, Fx, Fy, Fz, c, op, om, kp, km);
    return collision_terms<kPhi>(ux, uy, uz, Fx, Fy, Fz, rho, S, dm, op, om, kp, km);
  } else {
    return collision_terms<kPhi>(ux, uy, uz, Fx, Fy, Fz, rho, S, dm, c.op, c.om, c.kp, c.km);
  }
}

// Collides cells x0 <= x < x1 of the row starting at cell index `row`. The phi_c neighbours along
// x come from the row's ghost copy (phix[x] = phi_c(x - 1), phix[x + 2] = phi_c(x + 1), with the
// periodic wrap); along y and z from rows ym, yp, zm, zp. kSgs: the Smagorinsky rates per cell.
template <bool kForce, bool kPhi, bool kSgs = false>
void collide(double* __restrict A, const Collision& c, const std::int64_t rd_in[Q], const std::int64_t wr_in[Q],
             std::int64_t row, const double* __restrict phix, std::int64_t rym, std::int64_t ryp,
             std::int64_t rzm, std::int64_t rzp, int x0, int x1) {
  std::int64_t rd[Q], wr[Q];
  for (int q = 0; q < Q; ++q) rd[q] = rd_in[q], wr[q] = wr_in[q];
  const Rates rates = rates_of(c);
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
    double p = 1.0, dx = 0.0, dy = 0.0, dz = 0.0, dphi = 0.0, ux, uy, uz, S, rho;
    if constexpr (kPhi) {
      p = phic[i], dphi = p - phic_prev[i];
      dx = phix[x + 2] - phix[x], dy = phic[ryp + x] - phic[rym + x], dz = phic[rzp + x] - phic[rzm + x];
    }
    velocity_and_source<kPhi>(r0, jx, jy, jz, Fx, Fy, Fz, p, dx, dy, dz, dphi, ux, uy, uz, S, rho);
    const auto t = cell_terms<kPhi, kSgs>(f, dm, rho, ux, uy, uz, Fx, Fy, Fz, S, rates);
    A[wr[0] + x] = collide_rest(t, f[0]);
#pragma GCC unroll 9
    for (int q = 1; q < Q; q += 2) {
      const double cu = cdot(q, ux, uy, uz), cF = cdot(q, Fx, Fy, Fz);
      const double fa = A[rd[q] + x], fb = A[rd[q + 1] + x];  // read again, not kept from above: fewer spills
      collide_pair(t, q < 7 ? 0 : 1, cu, cF, fa, fb, A[wr[q] + x], A[wr[q + 1] + x]);
    }
    if constexpr (kPhi) src_out[x] = S;
    rho_out[x] = rho;
    ux_out[x] = ux;
    uy_out[x] = uy;
    uz_out[x] = uz;
  }
}

// A parity-0 row of nx = 8 K cells (rows start on cache lines), 8 cells a vector, with every load
// and store of the populations on a cache line: the streams with c_x = +1 read x - 1 and write x + 1,
// those with c_x = -1 the other way, so a vector is put together from two aligned ones in registers
// (the previous or next block of the stream; across the row's ends, the periodic wrap), and a
// shifted store is held until the block it completes is known (the first block's until the end).
// Each cell reads and writes only its own 19 locations, which lie in the blocks of this row alone,
// so holding stores back is safe. The arithmetic is `collide`'s, the same templates
// (velocity_and_source, cell_terms with smagorinsky_rates and collision_terms, collide_pair) lane by
// lane: the same bytes.
#ifdef SLURRY_ALIGNED_ROWS
SLURRY_INLINE Vec vload(const double* p) {
  Vec v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
SLURRY_INLINE void vstore(double* p, Vec v) { __builtin_memcpy(p, &v, sizeof v); }
SLURRY_INLINE Vec with_prev(Vec prev, Vec cur) { return __builtin_shufflevector(prev, cur, 7, 8, 9, 10, 11, 12, 13, 14); }
SLURRY_INLINE Vec with_next(Vec cur, Vec next) { return __builtin_shufflevector(cur, next, 1, 2, 3, 4, 5, 6, 7, 8); }

// The software prefetch distance of every stream, in doubles (16 cache lines), at both parities.
// At 128^3 the parity-0 step ran at 1.08x with it (1 thread; distances of 64-192 doubles alike),
// and on 2026-12-25 the parity-1 step at 1.2-1.3x single phase, 1 and 2 threads, and 1.15x coupled at
// 2 threads (performance_log.md): the hardware prefetchers alone leave the memory short of work.
constexpr int kPrefetchAhead = 128;
// The distance of the non-temporal prefetches (below): 8 lines. Against 16, coupled parity 1 ran
// 1.03-1.2x and the coupled step at 192^3 1.1x (1 thread, five rounds alternated, 2026-12-25); 4 and
// 12 lines read alike within the noise.
constexpr int kPrefetchAheadOnce = 64;

// A stream's line kPrefetchAhead doubles past p (prefetches do not fault), with the locality hint
// kLocality (3: into every cache level; 0: non-temporal, prefetchnta, kPrefetchAheadOnce past p).
// The kernels issue it next to the stream's load, which holds the stream's row pointer in a
// register for both: issued as a block of 19 before the loads, GCC reloaded each pointer from the
// stack twice (1.03-1.05x, 2026-12-25).
template <int kLocality = 3>
SLURRY_INLINE void prefetch_ahead(const double* p) {
  __builtin_prefetch(p + (kLocality == 0 ? kPrefetchAheadOnce : kPrefetchAhead), 0, kLocality);
}

// The locality of the streams a step reads once (the populations, phi_c before, the force). With the
// mass source, non-temporal: phi_c's rows are read again, as the z -+ 1 neighbours of the planes
// before and after, and the once-read streams then leave them in the caches. Coupled parity 1 ran
// 1.04-1.24x, the coupled step 1.0-1.1x at 128^3-192^3 (1 thread, rounds alternated, 2026-12-25;
// reports/performance_log.md); single phase, with nothing to keep, lost 0-5% with it: full hint.
template <bool kPhi>
inline constexpr int kOnceLocality = kPhi ? 0 : 3;

// The coupling fields' lines kPrefetchAhead doubles past cell i: phi_c itself with the full hint.
template <bool kForce, bool kPhi>
SLURRY_INLINE void prefetch_fields(const Collision& c, std::int64_t i) {
  constexpr int L = kOnceLocality<kPhi>;
  if constexpr (kPhi) prefetch_ahead(c.phic + i), prefetch_ahead<L>(c.phic_prev + i);
  if constexpr (kForce) prefetch_ahead<L>(c.fx + i), prefetch_ahead<L>(c.fy + i), prefetch_ahead<L>(c.fz + i);
}

// The force of cells i .. i + 7: the body force, plus the field force (kForce).
template <bool kForce>
SLURRY_INLINE void block_force(const Collision& c, std::int64_t i, Vec& Fx, Vec& Fy, Vec& Fz) {
  Fx = splat(c.body[0]), Fy = splat(c.body[1]), Fz = splat(c.body[2]);
  if constexpr (kForce) Fx += vload(c.fx + i), Fy += vload(c.fy + i), Fz += vload(c.fz + i);
}

// kShift false: a parity-1 row (all local, no shifts), by the same code. kSgs: the Smagorinsky rates.
template <bool kForce, bool kPhi, bool kShift = true, bool kSgs = false>
void collide_row_aligned(double* A, const Collision& c, const std::int64_t rd[Q], const std::int64_t wr[Q],
                         std::int64_t row, const double* phix, std::int64_t rym, std::int64_t ryp,
                         std::int64_t rzm, std::int64_t rzp, int nx) {
  const Rates rates = rates_of(c);
  const double mcorr = c.mass_correction;
  // stream q's row as cell x reads it, B[q][x - c_x]; it writes stream q at C(q)[x + c_x], which is
  // B[opposite q] (at both parities the location a cell writes f*_q to is the one it read f_qb from:
  // 19 row pointers, not 38)
  double* B[Q];
  for (int q = 0; q < Q; ++q) B[q] = A + rd[q] + (kShift ? cx[q] : 0);
  auto C = [&](int q) { return B[opposite[q]]; };
  const int K = nx / 8;
  Vec held[Q], first[Q], phi_before;  // phi_before: the previous block's phi_c (its lane 7 is x - 1's)
  for (int k = 0; k < K; ++k) {
    const int x = 8 * k;
    const std::int64_t i = row + x;
    Vec f[Q];
    prefetch_fields<kForce, kPhi>(c, i);
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) {
      prefetch_ahead<kOnceLocality<kPhi>>(B[q] + x);
      if (!kShift || cx[q] == 0) {
        f[q] = vload(B[q] + x);
      } else if (cx[q] > 0) {  // lane 7 of the block before (the row's last for block 0): this chunk's
        f[q] = with_prev(vload(B[q] + (k > 0 ? x - 8 : nx - 8)), vload(B[q] + x));
      } else {  // lane 0 of the block after (the row's first after the last)
        f[q] = with_next(vload(B[q] + x), vload(B[q] + (k + 1 < K ? x + 8 : 0)));
      }
    }
    Vec r0, jx, jy, jz;
    moments(f, r0, jx, jy, jz);
    Vec dm = splat(0.0);
    if constexpr (kPhi) dm = mcorr * r0, r0 += dm;
    Vec Fx, Fy, Fz;
    block_force<kForce>(c, i, Fx, Fy, Fz);
    Vec p = splat(1.0), dx{}, dy{}, dz{}, dphi{}, ux, uy, uz, S, rho;
    if constexpr (kPhi) {
      p = vload(c.phic + i), dphi = p - vload(c.phic_prev + i);
      // phi_c at x - 1 and x + 1: the row's own blocks shifted in registers, as the streams are; the
      // first and last blocks read the ghost copy (the periodic wrap, or a wall's mirror image)
      const Vec left = k == 0 ? vload(phix + x) : with_prev(phi_before, p);
      const Vec right = k + 1 == K ? vload(phix + x + 2) : with_next(p, vload(c.phic + i + 8));
      phi_before = p;
      dx = right - left, dy = vload(c.phic + ryp + x) - vload(c.phic + rym + x);
      dz = vload(c.phic + rzp + x) - vload(c.phic + rzm + x);
    }
    velocity_and_source<kPhi>(r0, jx, jy, jz, Fx, Fy, Fz, p, dx, dy, dz, dphi, ux, uy, uz, S, rho);
    const auto t = cell_terms<kPhi, kSgs>(f, dm, rho, ux, uy, uz, Fx, Fy, Fz, S, rates);
    Vec out[Q];  // `collide`'s collision, lane by lane
    out[0] = collide_rest(t, f[0]);
#pragma GCC unroll 9
    for (int q = 1; q < Q; q += 2)
      collide_pair(t, q < 7 ? 0 : 1, cdot(q, ux, uy, uz), cdot(q, Fx, Fy, Fz), f[q], f[q + 1], out[q], out[q + 1]);
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) {
      if (!kShift || cx[q] == 0) {
        vstore(C(q) + x, out[q]);
      } else {
        if (k == 0) first[q] = out[q];
        else if (cx[q] > 0) vstore(C(q) + x, with_prev(held[q], out[q]));      // cells x - 1 .. x + 6
        else vstore(C(q) + x - 8, with_next(held[q], out[q]));                 // cells x - 7 .. x
        held[q] = out[q];
      }
    }
    if constexpr (kPhi) vstore(c.source + x, S);
    vstore(c.rho + x, rho), vstore(c.ux + x, ux), vstore(c.uy + x, uy), vstore(c.uz + x, uz);
  }
  for (int q = 0; q < Q && kShift; ++q) {  // the blocks across the wrap: cell nx - 1 into block 0, cell 0 into the last
    if (cx[q] > 0) vstore(C(q), with_prev(held[q], first[q]));
    if (cx[q] < 0) vstore(C(q) + nx - 8, with_next(held[q], first[q]));
  }
}

// The row kernel for these sources at one parity (kShift: parity 0).
template <bool kShift, bool kSgs>
auto aligned_row_kernel(bool field_force, bool phi) {
  return field_force ? (phi ? &collide_row_aligned<true, true, kShift, kSgs> : &collide_row_aligned<true, false, kShift, kSgs>)
                     : (phi ? &collide_row_aligned<false, true, kShift, kSgs> : &collide_row_aligned<false, false, kShift, kSgs>);
}
template <bool kShift>
auto aligned_row_kernel(bool field_force, bool phi, bool sgs) {
  return sgs ? aligned_row_kernel<kShift, true>(field_force, phi) : aligned_row_kernel<kShift, false>(field_force, phi);
}

// Cells x0 <= x < x1 of any row (any nx, any alignment: the tank's rows of W + 1 cells), `collide`'s
// offsets, 8 cells a vector with unaligned loads and stores, the remainder by `collide` itself: the
// same templates lane by lane, so the same bytes. Each cell reads and writes only its own 19
// locations and a vector's loads all come before its stores, so the update stays in place.
template <bool kForce, bool kPhi, bool kSgs>
void collide_cells_vec(double* A, const Collision& c, const std::int64_t rd[Q], const std::int64_t wr[Q],
                       std::int64_t row, const double* phix, std::int64_t rym, std::int64_t ryp, std::int64_t rzm,
                       std::int64_t rzp, int x0, int x1) {
  const Rates rates = rates_of(c);
  const double mcorr = c.mass_correction;
  int x = x0;
  for (; x + 8 <= x1; x += 8) {
    const std::int64_t i = row + x;
    prefetch_fields<kForce, kPhi>(c, i);
    Vec f[Q];
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) prefetch_ahead<kOnceLocality<kPhi>>(A + rd[q] + x), f[q] = vload(A + rd[q] + x);
    Vec r0, jx, jy, jz;
    moments(f, r0, jx, jy, jz);
    Vec dm = splat(0.0);
    if constexpr (kPhi) dm = mcorr * r0, r0 += dm;
    Vec Fx, Fy, Fz;
    block_force<kForce>(c, i, Fx, Fy, Fz);
    Vec p = splat(1.0), dx{}, dy{}, dz{}, dphi{}, ux, uy, uz, S, rho;
    if constexpr (kPhi) {
      p = vload(c.phic + i), dphi = p - vload(c.phic_prev + i);
      dx = vload(phix + x + 2) - vload(phix + x), dy = vload(c.phic + ryp + x) - vload(c.phic + rym + x);
      dz = vload(c.phic + rzp + x) - vload(c.phic + rzm + x);
    }
    velocity_and_source<kPhi>(r0, jx, jy, jz, Fx, Fy, Fz, p, dx, dy, dz, dphi, ux, uy, uz, S, rho);
    const auto t = cell_terms<kPhi, kSgs>(f, dm, rho, ux, uy, uz, Fx, Fy, Fz, S, rates);
    vstore(A + wr[0] + x, collide_rest(t, f[0]));
#pragma GCC unroll 9
    for (int q = 1; q < Q; q += 2) {
      Vec a, b;
      collide_pair(t, q < 7 ? 0 : 1, cdot(q, ux, uy, uz), cdot(q, Fx, Fy, Fz), f[q], f[q + 1], a, b);
      vstore(A + wr[q] + x, a), vstore(A + wr[q + 1] + x, b);
    }
    if constexpr (kPhi) vstore(c.source + x, S);
    vstore(c.rho + x, rho), vstore(c.ux + x, ux), vstore(c.uy + x, uy), vstore(c.uz + x, uz);
  }
  if (x < x1) collide<kForce, kPhi, kSgs>(A, c, rd, wr, row, phix, rym, ryp, rzm, rzp, x, x1);
}
#endif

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
  using V4 = double __attribute__((vector_size(32)));  // lane l: the cells x = l mod 4, as written
  auto load = [](const double* p) {
    V4 v;
    __builtin_memcpy(&v, p, sizeof v);
    return v;
  };
  const double bx = b[0], by = b[1], bz = b[2];
  V4 vm{}, vmx{}, vmy{}, vmz{}, vu2{};
  int x = 0;
  for (; x + L <= nx; x += L) {
    const V4 p = kWeights ? load(phic + x) : V4{1.0, 1.0, 1.0, 1.0};
    // rho + S/2 and F + S u: the post-collision mass, and the collision's rho u plus the halves of the
    // force and of the source's momentum S u that it does not carry
    const V4 h = kSource ? 0.5 * load(src + x) : V4{0.0, 0.0, 0.0, 0.0}, w = p * (load(rho + x) + h);
    const V4 Fx = kForce ? bx + load(fx + x) : V4{bx, bx, bx, bx};
    const V4 Fy = kForce ? by + load(fy + x) : V4{by, by, by, by};
    const V4 Fz = kForce ? bz + load(fz + x) : V4{bz, bz, bz, bz};
    const V4 vx = load(ux + x), vy = load(uy + x), vz = load(uz + x);
    vm += w;
    vmx += w * vx + 0.5 * p * Fx;
    vmy += w * vy + 0.5 * p * Fy;
    vmz += w * vz + 0.5 * p * Fz;
    const V4 q = vx * vx + vy * vy + vz * vz;
    vu2 = vu2 > q ? vu2 : q;
  }
  double m[L], mx[L], my[L], mz[L], u2[L];
  for (int l = 0; l < L; ++l) m[l] = vm[l], mx[l] = vmx[l], my[l] = vmy[l], mz[l] = vmz[l], u2[l] = vu2[l];
  for (; x < nx; ++x) {  // the tail, into lane 0
    const double p = kWeights ? phic[x] : 1.0;
    const double h = kSource ? 0.5 * src[x] : 0.0, w = p * (rho[x] + h);
    const double Fx = kForce ? bx + fx[x] : bx, Fy = kForce ? by + fy[x] : by, Fz = kForce ? bz + fz[x] : bz;
    m[0] += w;
    mx[0] += w * ux[x] + 0.5 * p * Fx;
    my[0] += w * uy[x] + 0.5 * p * Fy;
    mz[0] += w * uz[x] + 0.5 * p * Fz;
    const double q = ux[x] * ux[x] + uy[x] * uy[x] + uz[x] * uz[x];
    u2[0] = u2[0] > q ? u2[0] : q;
  }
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

}  // namespace

namespace lattice_rows {
// A thread's planes z0 <= z < z1 of one step (Lattice::step).
void SLURRY_PLANES(const StepPlanes& a, int z0, int z1) {
  const LatticeGrid& g = a.grid;
  const int nx = g.nx, ny = g.ny, nz = g.nz;
  double* const buffer = a.buffer;
  double* const ghost = a.ghost;
  double* const source = a.source;
  const bool sgs = a.c.smag18 > 0.0;
  // The baseline runs `collide`, a loop the compiler vectorises; the AVX-512 build runs rows of nx =
  // 8 K cells in aligned 8-cell vectors, and any other row (or its end cells) 8 cells a vector
  // unaligned (a Vec is one register there; in the baseline's it would be two, and slower).
#ifdef SLURRY_ALIGNED_ROWS
#define SLURRY_CELLS collide_cells_vec
#else
#define SLURRY_CELLS collide
#endif
  auto run = sgs ? (a.field_force ? (a.phi ? &SLURRY_CELLS<true, true, true> : &SLURRY_CELLS<true, false, true>)
                                  : (a.phi ? &SLURRY_CELLS<false, true, true> : &SLURRY_CELLS<false, false, true>))
                 : (a.field_force ? (a.phi ? &SLURRY_CELLS<true, true, false> : &SLURRY_CELLS<true, false, false>)
                                  : (a.phi ? &SLURRY_CELLS<false, true, false> : &SLURRY_CELLS<false, false, false>));
#undef SLURRY_CELLS
  void (*aligned_row)(double*, const Collision&, const std::int64_t*, const std::int64_t*, std::int64_t,
                      const double*, std::int64_t, std::int64_t, std::int64_t, std::int64_t, int) = nullptr;
#ifdef SLURRY_ALIGNED_ROWS
  if (nx % 8 == 0)
    aligned_row = a.parity == 0 ? aligned_row_kernel<true>(a.field_force, a.phi, sgs) : aligned_row_kernel<false>(a.field_force, a.phi, sgs);
#endif
  // row_offsets of a row away from the y and z ends, less the row's index (the same for all of them)
  std::int64_t inner_rd[Q] = {}, inner_wr[Q] = {};
  if (ny > 2 && nz > 2) {
    row_offsets(g, a.stride, a.parity, 1, 1, inner_rd, inner_wr);
    for (int q = 0; q < Q; ++q) inner_rd[q] -= g.index(0, 1, 1), inner_wr[q] -= g.index(0, 1, 1);
  }
  for (int z = z0; z < z1; ++z) {
    LatticeSums plane;
    for (int y = 0; y < ny; ++y) {
      std::int64_t rd[Q], wr[Q], erd[Q], ewr[Q];
      const std::int64_t row = g.index(0, y, z);
      Collision cr = a.c;  // the row's outputs: the fields, or the buffer
      cr.source = source;  // the row's S, from its start (as rho_out)
      if (buffer) cr.rho = buffer, cr.ux = buffer + nx, cr.uy = buffer + 2 * nx, cr.uz = buffer + 3 * nx;
      else cr.rho += row, cr.ux += row, cr.uy += row, cr.uz += row;
      std::int64_t rym = g.index(0, wrap(y - 1, ny), z), ryp = g.index(0, wrap(y + 1, ny), z);
      std::int64_t rzm = g.index(0, y, wrap(z - 1, nz)), rzp = g.index(0, y, wrap(z + 1, nz));
      // at a wall the solid plane's phi_c is not the liquid's: the mirror image across the wall
      // (zero normal gradient of phi_c) stands in for it, on the rows of y, z = 1 and n - 1
      if (a.walled[1]) rym = y == 1 ? row : rym, ryp = y == ny - 1 ? row : ryp;
      if (a.walled[2]) rzm = z == 1 ? row : rzm, rzp = z == nz - 1 ? row : rzp;
      if (ghost) {
        const double* ph = a.src->liquid_fraction + row;
        ghost[0] = ph[nx - 1], ghost[nx + 1] = ph[0];
        for (int x = 0; x < nx; ++x) ghost[x + 1] = ph[x];
        if (a.walled[0]) ghost[1] = ph[1], ghost[nx + 1] = ph[nx - 1];  // cells x = 1 and nx - 1
      }
      if (y > 0 && y + 1 < ny && z > 0 && z + 1 < nz) {  // an inner row: no wrap in y or z
        for (int q = 0; q < Q; ++q) rd[q] = inner_rd[q] + row, wr[q] = inner_wr[q] + row;
      } else {
        row_offsets(g, a.stride, a.parity, y, z, rd, wr);
      }
      if (aligned_row) {
        aligned_row(a.A, cr, rd, wr, row, ghost, rym, ryp, rzm, rzp, nx);
      } else if (a.parity == 1) {
        run(a.A, cr, rd, wr, row, ghost, rym, ryp, rzm, rzp, 0, nx);  // all 19 streams local: one loop
      } else {
        if (nx > 2) run(a.A, cr, rd, wr, row, ghost, rym, ryp, rzm, rzp, 1, nx - 1);
        // the two end cells of the row, with the periodic wrap in x
        for (int x = 0; x < nx; x += nx - 1) {
          end_offsets(g, x, rd, wr, erd, ewr);
          run(a.A, cr, erd, ewr, row, ghost, rym, ryp, rzm, rzp, x, x + 1);
          if (nx == 1) break;
        }
      }
      add_row(plane, nx, row, cr.rho, cr.ux, cr.uy, cr.uz, source, *a.src);
    }
    a.plane_sums[z] = plane;
  }
}
}  // namespace lattice_rows
}  // namespace slurry
#undef SLURRY_INLINE
