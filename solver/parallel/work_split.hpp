// Contiguous shares of the parallel work per thread, adapted to each thread's measured speed. On a
// shared VM one core can run at 0.7 of the other for minutes; an equal split then waits for the
// slow core in every parallel region. Thread t takes items [begin(t), begin(t + 1)) of every split
// loop (particles, z planes, cells), so a thread's particles and planes stay the same region of
// space. Every loop that uses it gives the same bytes for any split: the work per item does not
// depend on the split, and sums that feed back keep a fixed order (see each caller), so the shares
// change only the time.
// Two splits: instance() for the particle modules and the coupling (measured on the interpolation),
// lattice() for the lattice step and the moments read from it (measured on the step). The cores'
// speed ratio differs between the two kinds of work: memory-bound streaming against particle
// arithmetic (two tests minutes apart measured the slower core at 0.61 of the other streaming and
// at 0.73 on particles).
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
  static WorkSplit& lattice() {
    static WorkSplit s;
    return s;
  }
  // First item of thread t of T out of n (t = T gives n).
  std::int64_t begin(int t, int T, std::int64_t n) const {
    if (t <= 0) return 0;
    if (t >= T) return n;
    const double c = T == threads_ ? shares_[T][t] : double(t) / T;
    return std::min(n, static_cast<std::int64_t>(double(n) * c));
  }
  // Called by thread t inside a measured loop: its busy time for its share.
  void record(int t, double seconds) {
    if (t < static_cast<int>(busy_.size()) / kPad) busy_[t * kPad] += seconds;
  }
  // Outside parallel regions, once per step: every kWindow calls, or sooner once a thread has
  // summed kWindowSeconds of busy time (large work, such as a 128^3 lattice step, adapts at every
  // call), move the shares half way toward equal finishing times over the busy times summed since
  // (each share floored at 1 / (4 T) before normalising, so a stalled thread keeps about that much;
  // changes under 1% are left alone, they are noise). Each thread count keeps its own shares: a
  // change of thread count takes up that count's last shares (equal the first time), so runs that
  // alternate 1 and 2 threads (the bench's core scaling) do not start from equal shares every time.
  void adapt(int T) {
    if (T != threads_) {
      take_up(T), busy_.assign(std::size_t(T) * kPad, 0.0), calls_ = 0;
      return;
    }
    if (frozen_) return;
    double busiest = 0;
    for (int t = 0; t < T; ++t) busiest = std::max(busiest, busy_[t * kPad]);
    if (++calls_ < kWindow && busiest < kWindowSeconds) return;
    calls_ = 0;
    std::vector<double>& cum = shares_[T];
    double sum = 0;
    for (int t = 0; t < T; ++t) {
      const double b = busy_[t * kPad];
      if (!(b > 0)) return;  // not measured
      sum += (cum[t + 1] - cum[t]) / b;  // items per second
    }
    std::vector<double> share(T);
    double total = 0, moved = 0;
    for (int t = 0; t < T; ++t) {
      const double s = cum[t + 1] - cum[t];
      share[t] = std::max(0.25 / T, 0.5 * s + 0.5 * (s / busy_[t * kPad]) / sum);
      total += share[t];
    }
    for (int t = 0; t < T; ++t) moved = std::max(moved, std::abs(share[t] / total - (cum[t + 1] - cum[t])));
    std::fill(busy_.begin(), busy_.end(), 0.0);
    if (moved < 0.01) return;
    for (int t = 0; t < T; ++t) cum[t + 1] = cum[t] + share[t] / total;
    cum[T] = 1.0;
  }
  // Shares by hand for their thread count, kept by adapt() while frozen (tests: the results must
  // not depend on them); unfrozen, adapt() takes over again. Empty: forget every thread count's
  // shares (equal again at the next adapt()).
  void set_shares(const std::vector<double>& cumulative, bool frozen) {
    frozen_ = frozen, busy_.assign(cumulative.size() * kPad, 0.0);
    if (cumulative.empty()) {
      shares_.clear(), threads_ = 0;
      return;
    }
    take_up(static_cast<int>(cumulative.size()) - 1);
    shares_[threads_] = cumulative;
  }
  double share(int t) const { return t < threads_ ? shares_[threads_][t + 1] - shares_[threads_][t] : 0.0; }

 private:
  static constexpr int kPad = 8;      // one cache line per thread's busy time
  static constexpr int kWindow = 10;  // steps of busy time per adjustment, at most
  static constexpr double kWindowSeconds = 0.01;  // or this much busy time of one thread
  // Makes T the current thread count, with its shares as last left (equal the first time).
  void take_up(int T) {
    if (static_cast<int>(shares_.size()) <= T) shares_.resize(T + 1);
    std::vector<double>& cum = shares_[T];
    if (static_cast<int>(cum.size()) != T + 1) {
      cum.resize(T + 1);
      for (int t = 0; t <= T; ++t) cum[t] = double(t) / T;
    }
    threads_ = T;
  }
  std::vector<std::vector<double>> shares_;  // per thread count T: cumulative shares (T + 1 values), once used
  std::vector<double> busy_;
  int threads_ = 0;  // the current thread count (0: none yet)
  bool frozen_ = false;
  int calls_ = 0;
};

// Inside a parallel region: this thread's items [b, e) of n, by the particle split or by another.
inline void my_range(std::int64_t n, std::int64_t& b, std::int64_t& e, const WorkSplit& w = WorkSplit::instance()) {
  const int T = omp_get_num_threads(), t = omp_get_thread_num();
  b = w.begin(t, T, n), e = w.begin(t + 1, T, n);
}

}  // namespace slurry
