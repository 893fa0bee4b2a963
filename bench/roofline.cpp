#include "roofline.hpp"

#include <omp.h>
#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <new>

#include "lattice/lattice.hpp"
#include "parallel/work_split.hpp"

namespace slurry::bench {
namespace {
constexpr int Q = 19;
using Clock = std::chrono::steady_clock;

WorkSplit& probe_split() {
  static WorkSplit s;
  return s;
}

// Blocks a <= i < b of the 19 arrays at arr[q] updated in place (whole cache lines: a and b are
// multiples of 8 and the arrays start on cache lines), stream19's `update-19 + SW prefetch` loop:
// per block the 19 lines in turn, each prefetched kPrefetchDistance ahead, with vector moves of a
// line, which the two builds below make 512-bit where the CPU has AVX-512 (as the lattice's rows)
// and 256-bit elsewhere. The 19 lines unrolled, from an array of pointers: the probe's earlier loop,
// its q-arrays' offsets in a counted loop (q * stride), ran at 0.9x of this (2026-12-25, 128^3,
// 1 thread).
using Line = double __attribute__((vector_size(64)));  // 8 doubles, one cache line
__attribute__((always_inline)) inline void update_lines(double* const arr[Q], std::int64_t a, std::int64_t b) {
  const Line f = Line{} + kUpdateFactor;
  for (std::int64_t i = a; i < b; i += 8)
#pragma GCC unroll 19
    for (int q = 0; q < Q; ++q) {
      __builtin_prefetch(arr[q] + i + kPrefetchDistance, 0, 3);
      Line v;
      __builtin_memcpy(&v, arr[q] + i, sizeof v);
      v = f * v;
      __builtin_memcpy(arr[q] + i, &v, sizeof v);
    }
}
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2")))  // also in builds without -march=x86-64-v3 (sanitizers, Debug)
void update_lines_256(double* const arr[Q], std::int64_t a, std::int64_t b) { update_lines(arr, a, b); }
__attribute__((target("avx512f"))) void update_lines_512(double* const arr[Q], std::int64_t a, std::int64_t b) {
  update_lines(arr, a, b);
}
bool has_avx512() { return __builtin_cpu_supports("avx512f"); }
#else
void update_lines_256(double* const arr[Q], std::int64_t a, std::int64_t b) { update_lines(arr, a, b); }
void update_lines_512(double* const arr[Q], std::int64_t a, std::int64_t b) { update_lines(arr, a, b); }
bool has_avx512() { return false; }
#endif

// Cells i0 <= i < i1 of the 19 arrays at arr[q] updated in place: the whole cache lines inside the
// range as above, the cells before and after them one by one.
void update_cells(double* const arr[Q], std::int64_t i0, std::int64_t i1) {
  static const bool wide = has_avx512();
  auto cell = [&](std::int64_t i) {
    for (int q = 0; q < Q; ++q) arr[q][i] *= kUpdateFactor;
  };
  const std::int64_t a = std::min(i1, (i0 + 7) / 8 * 8), b = std::max(a, i1 / 8 * 8);
  for (std::int64_t i = i0; i < a; ++i) cell(i);
  if (wide) update_lines_512(arr, a, b);
  else update_lines_256(arr, a, b);
  for (std::int64_t i = b; i < i1; ++i) cell(i);
}
}  // namespace

RooflineProbe::RooflineProbe(std::int64_t cells)
    : n_(cells), stride_(population_stride(cells)), a_(std::size_t(Q * population_stride(cells))) {
  double* p = a_.data();
  const std::int64_t s = stride_;
#pragma omp parallel for schedule(static)  // first touch by the threads that stream it
  for (std::int64_t i = 0; i < n_; ++i)
    for (int q = 0; q < Q; ++q) p[q * s + i] = 1.0 + q;
}

void RooflineProbe::sweep() {
  double* arr[Q];
  for (int q = 0; q < Q; ++q) arr[q] = a_.data() + q * stride_;
  WorkSplit& w = probe_split();
  w.adapt(omp_get_max_threads());
#pragma omp parallel
  {
    const double t0 = omp_get_wtime();
    std::int64_t i0, i1;
    my_range(n_, i0, i1, w);
    update_cells(arr, i0, i1);
    w.record(omp_get_thread_num(), omp_get_wtime() - t0);
  }
}

double RooflineProbe::sample(int sweeps) {
  const auto t0 = Clock::now();
  for (int c = 0; c < sweeps; ++c) sweep();
  return sweeps * double(n_) / std::chrono::duration<double>(Clock::now() - t0).count() * 1e-6;
}

StreamUpdate19::StreamUpdate19(std::int64_t cells) : n_(cells), stride_((cells + 7) / 8 * 8 + 64 + 8) {
  const std::size_t huge = std::size_t(2) << 20;
  const std::size_t bytes = (std::size_t(stride_ * Q + 64) * 8 + huge - 1) / huge * huge;
  base_ = static_cast<double*>(std::aligned_alloc(huge, bytes));
  if (!base_) throw std::bad_alloc();
  madvise(base_, bytes, MADV_HUGEPAGE);
  const std::int64_t s = stride_;
  double* b = base_;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n_; ++i)
    for (int q = 0; q < Q; ++q) b[q * s + i] = 1.0 + q;
}

StreamUpdate19::~StreamUpdate19() { std::free(base_); }

// stream19's layout and split: its own arrays, the whole lines in equal shares in thread order (as
// OpenMP's static schedule, to a line where the lines do not divide evenly; the cells past the last
// whole line go to the last thread), updated by the probe's update_cells.
void StreamUpdate19::sweep() {
  double* a[Q];
  for (int q = 0; q < Q; ++q) a[q] = base_ + q * stride_;
#pragma omp parallel
  {
    const std::int64_t t = omp_get_thread_num(), T = omp_get_num_threads(), lines = n_ / 8;
    update_cells(a, lines * t / T * 8, t + 1 == T ? n_ : lines * (t + 1) / T * 8);
  }
}

double StreamUpdate19::sample(int sweeps) {
  const auto t0 = Clock::now();
  for (int c = 0; c < sweeps; ++c) sweep();
  return sweeps * double(n_) / std::chrono::duration<double>(Clock::now() - t0).count() * 1e-6;
}

}  // namespace slurry::bench
