// The memory limit of the in-place lattice step, measured in the same run as the lattice (issue 25):
// 19 arrays read and written back in place, 304 B per cell update, with no arithmetic to speak of.
// Two programs that must agree: the probe (the lattice's own layout and split) and an equivalent of
// ../shared/tools/lbmperf/stream19's `update-19 + SW prefetch` (its layout and split), both with that
// program's loop; the program itself (`slurry bench --stream19`) is the independent check.
#pragma once
#include <cstdint>

#include "lattice/huge_page_buffer.hpp"

namespace slurry::bench {

// Every update multiplies each value by kUpdateFactor (as stream19 does), so both programs give the
// same bytes (unit_roofline compares them).
inline constexpr double kUpdateFactor = 1.0000001;
// Bytes a cell update of the probe moves: 19 doubles read and written back in place.
inline constexpr double kProbeBytesPerUpdate = 19 * 2 * sizeof(double);  // 304
// Both programs prefetch each array's line this many doubles ahead (2 KiB), as stream19's
// `update-19 + SW prefetch` with the distance the bench runs it at: on this VM that variant moved
// 1.06-1.2x the data of the plain loop (2026-12-25), so the plain loop is not the memory's limit.
inline constexpr std::int64_t kPrefetchDistance = 256;

// The roofline probe: the population array's layout (one huge-page buffer, population_stride between
// the 19 arrays), cells split between the threads by their measured streaming speed (a WorkSplit of
// its own, as the lattice splits its planes). Per block of 8 cells (one cache line per array) the 19
// lines are updated in turn, each stream prefetched kPrefetchDistance ahead: 19 concurrent read and
// write streams, vector loads and stores.
class RooflineProbe {
 public:
  explicit RooflineProbe(std::int64_t cells);
  void sweep();                        // one in-place update of every cell
  double sample(int sweeps = 3);       // MLUPS of `sweeps` sweeps
  std::int64_t cells() const { return n_; }
  std::int64_t stride() const { return stride_; }
  double* array(int q) { return a_.data() + q * stride_; }

 private:
  std::int64_t n_, stride_;
  HugePageBuffer a_;
};

// stream19's `update-19 + SW prefetch` rebuilt: its own arrays (2 MiB aligned, each padded by 576 B),
// equal shares of whole lines in thread order (its static OpenMP split), and the probe's loop: per
// 8 doubles of an array one prefetch and one 512-bit load, multiply and store, as the original,
// where the CPU has AVX-512 (two 256-bit ones elsewhere: this build targets x86-64-v3).
class StreamUpdate19 {
 public:
  explicit StreamUpdate19(std::int64_t cells);
  ~StreamUpdate19();
  StreamUpdate19(const StreamUpdate19&) = delete;
  StreamUpdate19& operator=(const StreamUpdate19&) = delete;
  void sweep();
  double sample(int sweeps = 3);
  std::int64_t cells() const { return n_; }
  double* array(int q) { return base_ + q * stride_; }

 private:
  std::int64_t n_, stride_;
  double* base_ = nullptr;
};

}  // namespace slurry::bench
