// Per-thread rows of int counters, each row starting on a cache line of its own, so that rows
// different threads write never share a line (two threads writing one line pass it between the
// cores on every write: ~250 ns a pass on the 2-core development VM).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace slurry {

class ThreadRows {
 public:
  // `threads` rows of at least `per_row` ints; the contents are left as they were (callers fill them).
  void resize(int threads, std::size_t per_row) {
    stride_ = (per_row + kLine - 1) / kLine * kLine;
    data_.resize(std::size_t(threads) * stride_ + kLine);
    const auto misalign = reinterpret_cast<std::uintptr_t>(data_.data()) % 64;
    offset_ = misalign == 0 ? 0 : (64 - misalign) / sizeof(int);
  }
  int* row(int t) { return data_.data() + offset_ + std::size_t(t) * stride_; }
  std::size_t bytes() const { return data_.capacity() * sizeof(int); }

 private:
  static constexpr std::size_t kLine = 64 / sizeof(int);  // ints per cache line
  std::vector<int> data_;
  std::size_t offset_ = 0, stride_ = 0;  // ints to the first line boundary; ints per row
};

}  // namespace slurry
