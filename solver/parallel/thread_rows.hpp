// Per-thread rows (int counters, double scratch), each row starting on a cache line of its own, so that rows
// different threads write never share a line (two threads writing one line pass it between the
// cores on every write: ~250 ns a pass on the 2-core development VM).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slurry {

template <class T>
class ThreadRowsOf {
 public:
  // `threads` rows of at least `per_row` values; the contents are left as they were (callers fill them).
  void resize(int threads, std::size_t per_row) {
    stride_ = (per_row + kLine - 1) / kLine * kLine;
    data_.resize(std::size_t(threads) * stride_ + kLine);
    const auto misalign = reinterpret_cast<std::uintptr_t>(data_.data()) % 64;
    offset_ = misalign == 0 ? 0 : (64 - misalign) / sizeof(T);
  }
  T* row(int t) { return data_.data() + offset_ + std::size_t(t) * stride_; }
  std::size_t bytes() const { return data_.capacity() * sizeof(T); }

 private:
  static_assert(64 % sizeof(T) == 0, "a cache line holds a whole number of values");
  static constexpr std::size_t kLine = 64 / sizeof(T);  // values per cache line
  std::vector<T> data_;
  std::size_t offset_ = 0, stride_ = 0;  // values to the first line boundary; values per row
};
using ThreadRows = ThreadRowsOf<int>;

}  // namespace slurry
