#include "roofline.hpp"

#include <immintrin.h>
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
  double* const p = a_.data();
  const std::int64_t s = stride_, n = n_;
  WorkSplit& w = probe_split();
  w.adapt(omp_get_max_threads());
#pragma omp parallel
  {
    const double t0 = omp_get_wtime();
    std::int64_t i0, i1;
    my_range(n, i0, i1, w);
    auto cell = [&](std::int64_t i) {  // a cell off the share's whole cache lines
      for (int q = 0; q < Q; ++q) p[q * s + i] *= kUpdateFactor;
    };
    const std::int64_t a = std::min(i1, (i0 + 7) / 8 * 8), b = std::max(a, i1 / 8 * 8);
    for (std::int64_t i = i0; i < a; ++i) cell(i);
    for (std::int64_t i = a; i < b; i += 8)
      for (int q = 0; q < Q; ++q) {
        double* __restrict line = p + q * s + i;
#pragma omp simd
        for (int j = 0; j < 8; ++j) line[j] *= kUpdateFactor;
      }
    for (std::int64_t i = b; i < i1; ++i) cell(i);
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

namespace {
// stream19's loop with 256-bit moves (the build's baseline) or, where the CPU has AVX-512, its
// original 512-bit ones.
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2")))  // also in builds without -march=x86-64-v3 (sanitizers, Debug)
#endif
void update_256(double* const a[Q], std::int64_t full) {
  const __m256d f = _mm256_set1_pd(kUpdateFactor);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < full; i += 8)
    for (int q = 0; q < Q; ++q) {  // array starts are 64 B aligned: stride is a multiple of 8
      _mm256_store_pd(a[q] + i, _mm256_mul_pd(f, _mm256_load_pd(a[q] + i)));
      _mm256_store_pd(a[q] + i + 4, _mm256_mul_pd(f, _mm256_load_pd(a[q] + i + 4)));
    }
}
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx512f"))) void update_512(double* const a[Q], std::int64_t full) {
  const __m512d f = _mm512_set1_pd(kUpdateFactor);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < full; i += 8)
    for (int q = 0; q < Q; ++q) _mm512_store_pd(a[q] + i, _mm512_mul_pd(f, _mm512_load_pd(a[q] + i)));
}
bool has_avx512() { return __builtin_cpu_supports("avx512f"); }
#else
void update_512(double* const a[Q], std::int64_t full) { update_256(a, full); }
bool has_avx512() { return false; }
#endif
}  // namespace

void StreamUpdate19::sweep() {
  double* a[Q];
  for (int q = 0; q < Q; ++q) a[q] = base_ + q * stride_;
  const std::int64_t full = n_ / 8 * 8;
  static const bool wide = has_avx512();
  if (wide) update_512(a, full);
  else update_256(a, full);
  for (std::int64_t i = full; i < n_; ++i)
    for (int q = 0; q < Q; ++q) a[q][i] *= kUpdateFactor;
}

double StreamUpdate19::sample(int sweeps) {
  const auto t0 = Clock::now();
  for (int c = 0; c < sweeps; ++c) sweep();
  return sweeps * double(n_) / std::chrono::duration<double>(Clock::now() - t0).count() * 1e-6;
}

}  // namespace slurry::bench
