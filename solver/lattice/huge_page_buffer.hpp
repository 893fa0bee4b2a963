// An owning, zero-filled array of doubles on 2 MiB boundaries, with transparent huge pages asked
// for (madvise(MADV_HUGEPAGE)): with THP in `madvise` mode a std::vector gets 4 KiB pages only.
// For the population array (and the bench's roofline probe, so both stream from the same pages).
// CellField: a std::vector of one double per cell on a cache line (and, from 2 MiB on, on huge pages
// too), for the fields the lattice step reads or writes 8 cells a vector: the coupling's phi_c and
// force, the immersed boundary's and the tank's force, the lattice's own rho and u.
#pragma once
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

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

// Storage for cell fields: on a cache line, and from 2 MiB on, on 2 MiB boundaries with transparent
// huge pages asked for. A std::vector's large blocks start 16 bytes past a page (glibc), so each
// 64-byte vector load of such a field straddles two lines; the coupled step ran 1.13-1.46x as fast
// at 128^3-192^3 on 1 thread with its fields here (docs/performance.md).
void* allocate_cell_storage(std::size_t bytes);
void free_cell_storage(void* p) noexcept;

template <class T>
struct CellAllocator {
  using value_type = T;
  CellAllocator() = default;
  template <class U>
  CellAllocator(const CellAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) {
    if (n > std::size_t(PTRDIFF_MAX) / sizeof(T)) throw std::bad_array_new_length();
    return static_cast<T*>(allocate_cell_storage(n * sizeof(T)));
  }
  void deallocate(T* p, std::size_t) noexcept { free_cell_storage(p); }
  template <class U>
  bool operator==(const CellAllocator<U>&) const noexcept { return true; }
};
using CellField = std::vector<double, CellAllocator<double>>;

}  // namespace slurry
