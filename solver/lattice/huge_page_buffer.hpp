// An owning, zero-filled array of doubles on 2 MiB boundaries, with transparent huge pages asked
// for (madvise(MADV_HUGEPAGE)): with THP in `madvise` mode a std::vector gets 4 KiB pages only.
// For the population array (and the bench's roofline probe, so both stream from the same pages).
#pragma once
#include <cstddef>

namespace slurry {

class HugePageBuffer {
 public:
  HugePageBuffer() = default;
  explicit HugePageBuffer(std::size_t n);
  HugePageBuffer(const HugePageBuffer& o);
  HugePageBuffer(HugePageBuffer&& o) noexcept;
  HugePageBuffer& operator=(HugePageBuffer o) noexcept;
  ~HugePageBuffer();

  double* data() { return p_; }
  const double* data() const { return p_; }
  std::size_t size() const { return n_; }
  double& operator[](std::size_t i) { return p_[i]; }
  double operator[](std::size_t i) const { return p_[i]; }

 private:
  double* p_ = nullptr;
  std::size_t n_ = 0;
};

}  // namespace slurry
