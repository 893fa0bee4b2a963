#include "lattice/huge_page_buffer.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

namespace slurry {

namespace {
constexpr std::size_t kHugePage = std::size_t(2) << 20;
}

HugePageBuffer::HugePageBuffer(std::size_t n) : n_(n) {
  if (n == 0) return;
  if (n > (std::size_t(PTRDIFF_MAX) - kHugePage) / sizeof(double)) throw std::bad_alloc();
  const std::size_t bytes = (n * sizeof(double) + kHugePage - 1) / kHugePage * kHugePage;
  p_ = static_cast<double*>(std::aligned_alloc(kHugePage, bytes));
  if (!p_) throw std::bad_alloc();
  madvise(p_, bytes, MADV_HUGEPAGE);  // advice only: without THP the buffer still works on 4 KiB pages
  std::memset(p_, 0, bytes);          // first touch here, after the advice
}

HugePageBuffer::HugePageBuffer(const HugePageBuffer& o) : HugePageBuffer(o.n_) {
  if (n_) std::memcpy(p_, o.p_, n_ * sizeof(double));
}

HugePageBuffer::HugePageBuffer(HugePageBuffer&& o) noexcept
    : p_(std::exchange(o.p_, nullptr)), n_(std::exchange(o.n_, 0)) {}

HugePageBuffer& HugePageBuffer::operator=(HugePageBuffer o) noexcept {
  std::swap(p_, o.p_);
  std::swap(n_, o.n_);
  return *this;
}

HugePageBuffer::~HugePageBuffer() { std::free(p_); }

void* allocate_cell_storage(std::size_t bytes) {
  constexpr std::size_t kLine = 64;
  const bool huge = bytes >= kHugePage;
  const std::size_t align = huge ? kHugePage : kLine;
  if (bytes > std::size_t(PTRDIFF_MAX) - align) throw std::bad_alloc();  // no wrap in the rounding
  const std::size_t rounded = (std::max<std::size_t>(bytes, 1) + align - 1) / align * align;
  void* p = std::aligned_alloc(align, rounded);
  if (!p) throw std::bad_alloc();
  if (huge) madvise(p, rounded, MADV_HUGEPAGE);  // before the vector's first touch; advice only
  return p;
}

void free_cell_storage(void* p) noexcept { std::free(p); }

}  // namespace slurry
