// Contiguous shares of the parallel work per thread, adapted to each thread's measured speed. On a
// shared VM one core can run at 0.7 of the other for minutes; an equal split then waits for the
// slow core in every parallel region. Thread t takes items [begin(t), begin(t + 1)) of every split
// loop (particles, z planes, cells), so a thread's particles and planes stay the same region of
// space. Every loop that uses it gives the same bytes for any split: the work per item does not
// depend on the split, and sums that feed back keep a fixed order (see each caller), so the shares
// change only the time.
#pragma once
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace slurry {

class WorkSplit {
 public:
  static WorkSplit& instance() {
    static WorkSplit s;
    return s;
  }
  // First item of thread t of T out of n (t = T gives n).
  std::int64_t begin(int t, int T, std::int64_t n) const {
    if (t <= 0) return 0;
    if (t >= T) return n;
    const double c = static_cast<int>(cum_.size()) == T + 1 ? cum_[t] : double(t) / T;
    return std::min(n, static_cast<std::int64_t>(double(n) * c));
  }
  // Called by thread t inside a measured loop: its busy time for its share.
  void record(int t, double seconds) {
    if (t < static_cast<int>(busy_.size()) / kPad) busy_[t * kPad] += seconds;
  }
  // Outside parallel regions, once per step: every kWindow calls, move the shares half way toward
  // equal finishing times over the busy times summed since (each share floored at 1 / (4 T) before
  // normalising, so a stalled thread keeps about that much; changes under 1% are left alone, they
  // are noise). A change of thread count starts equal again.
  void adapt(int T) {
    if (frozen_ && static_cast<int>(cum_.size()) == T + 1) return;
    if (static_cast<int>(cum_.size()) != T + 1) {
      cum_.resize(T + 1), busy_.assign(std::size_t(T) * kPad, 0.0), calls_ = 0;
      for (int t = 0; t <= T; ++t) cum_[t] = double(t) / T;
      return;
    }
    if (++calls_ < kWindow) return;
    calls_ = 0;
    double sum = 0;
    for (int t = 0; t < T; ++t) {
      const double b = busy_[t * kPad];
      if (!(b > 0)) return;  // not measured
      sum += (cum_[t + 1] - cum_[t]) / b;  // items per second
    }
    std::vector<double> share(T);
    double total = 0, moved = 0;
    for (int t = 0; t < T; ++t) {
      const double s = cum_[t + 1] - cum_[t];
      share[t] = std::max(0.25 / T, 0.5 * s + 0.5 * (s / busy_[t * kPad]) / sum);
      total += share[t];
    }
    for (int t = 0; t < T; ++t) moved = std::max(moved, std::abs(share[t] / total - (cum_[t + 1] - cum_[t])));
    std::fill(busy_.begin(), busy_.end(), 0.0);
    if (moved < 0.01) return;
    for (int t = 0; t < T; ++t) cum_[t + 1] = cum_[t] + share[t] / total;
    cum_[T] = 1.0;
  }
  // Shares by hand, kept by adapt() while frozen (tests: the results must not depend on them);
  // unfrozen, or after a change of thread count, adapt() takes over again.
  void set_shares(const std::vector<double>& cumulative, bool frozen) {
    cum_ = cumulative, frozen_ = frozen, busy_.assign(cum_.size() * kPad, 0.0);
  }
  double share(int t) const { return cum_.size() > std::size_t(t + 1) ? cum_[t + 1] - cum_[t] : 0.0; }

 private:
  static constexpr int kPad = 8;      // one cache line per thread's busy time
  static constexpr int kWindow = 10;  // steps of busy time per adjustment
  std::vector<double> cum_, busy_;
  bool frozen_ = false;
  int calls_ = 0;
};

// Inside a parallel region: this thread's items [b, e) of n.
inline void my_range(std::int64_t n, std::int64_t& b, std::int64_t& e) {
  const int T = omp_get_num_threads(), t = omp_get_thread_num();
  const WorkSplit& w = WorkSplit::instance();
  b = w.begin(t, T, n), e = w.begin(t + 1, T, n);
}

}  // namespace slurry
