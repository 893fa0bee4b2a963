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

// At least `bytes` (rounded up to `align`, a power of two) on an `align` boundary; with huge pages
// asked for where align is kHugePage (advice only: without THP the block works on 4 KiB pages).
// *rounded: the block's size.
void* aligned_block(std::size_t bytes, std::size_t align, std::size_t* rounded) {
  if (bytes > std::size_t(PTRDIFF_MAX) - align) throw std::bad_alloc();  // no wrap in the rounding
  *rounded = (std::max<std::size_t>(bytes, 1) + align - 1) / align * align;
  void* p = std::aligned_alloc(align, *rounded);
  if (!p) throw std::bad_alloc();
  if (align == kHugePage) madvise(p, *rounded, MADV_HUGEPAGE);  // before the first touch
  return p;
}
}  // namespace

HugePageBuffer::HugePageBuffer(std::size_t n) : n_(n) {
  if (n == 0) return;
  if (n > std::size_t(PTRDIFF_MAX) / sizeof(double)) throw std::bad_alloc();
  std::size_t bytes = 0;
  p_ = static_cast<double*>(aligned_block(n * sizeof(double), kHugePage, &bytes));
  std::memset(p_, 0, bytes);  // first touch here, after the advice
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
  std::size_t rounded = 0;
  return aligned_block(bytes, bytes >= kHugePage ? kHugePage : kLine, &rounded);  // the vector touches it first
}

void free_cell_storage(void* p) noexcept { std::free(p); }

}  // namespace slurry
