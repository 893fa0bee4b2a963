// CellField (lattice/huge_page_buffer.hpp): the storage of the fields the lattice step reads 8 cells
// a vector starts on a cache line, and a large one on a 2 MiB boundary, through construction, copy,
// reserve, growth, assign and shrink_to_fit; the coupling's fields are CellFields.
#include <gtest/gtest.h>

#include <cstdint>
#include <type_traits>
#include <vector>

#include "coupling/coupling.hpp"
#include "lattice/huge_page_buffer.hpp"

namespace slurry {
namespace {

std::uintptr_t offset(const double* p, std::uintptr_t align) { return reinterpret_cast<std::uintptr_t>(p) % align; }

constexpr std::uintptr_t kLine = 64, kHuge = std::uintptr_t(2) << 20;

TEST(CellField, SmallFieldsStartOnACacheLine) {
  // sizes below, at and past a line, and past glibc's mmap threshold (128 KiB), where malloc's blocks
  // start 16 bytes past a page
  for (std::size_t n : {1, 7, 8, 9, 100, 4096, 20000, 100000}) {
    CellField f(n, 1.5);
    EXPECT_EQ(offset(f.data(), kLine), 0u) << n << " doubles";
    EXPECT_EQ(f.size(), n);
    EXPECT_EQ(f[n - 1], 1.5);
  }
}

TEST(CellField, LargeFieldsStartOnAHugePage) {
  const std::size_t n = kHuge / sizeof(double) + 3;  // just past 2 MiB
  CellField f(n);
  EXPECT_EQ(offset(f.data(), kHuge), 0u);
  EXPECT_EQ(f[0], 0.0);
  EXPECT_EQ(f[n - 1], 0.0);  // value-initialised, as a std::vector
  const CellField copy = f;  // a copy gets its own storage, with the same alignment
  EXPECT_EQ(offset(copy.data(), kHuge), 0u);
  EXPECT_EQ(copy, f);
}

TEST(CellField, GrowthAssignAndResizeKeepTheAlignment) {
  CellField f;
  f.reserve(3);
  EXPECT_EQ(offset(f.data(), kLine), 0u);
  for (int i = 0; i < 70000; ++i) {  // push_back's reallocations, up to 560 KB
    f.push_back(double(i));
    ASSERT_EQ(offset(f.data(), kLine), 0u) << "size " << f.size();
  }
  EXPECT_EQ(f[69999], 69999.0);
  const std::vector<double> v(300000, 2.0);  // 2.4 MB: the huge-page path
  f.assign(v.begin(), v.end());
  EXPECT_EQ(offset(f.data(), kHuge), 0u);
  f.resize(10);
  f.shrink_to_fit();
  EXPECT_EQ(offset(f.data(), kLine), 0u);
  EXPECT_EQ(f[9], 2.0);
}

TEST(CellField, TheLatticeReadsCellFields) {
  static_assert(std::is_same_v<std::decay_t<decltype(std::declval<Coupling>().liquid_fraction())>, CellField>);
  static_assert(std::is_same_v<std::decay_t<decltype(std::declval<Coupling>().liquid_fraction_prev())>, CellField>);
  static_assert(std::is_same_v<std::decay_t<decltype(std::declval<Lattice>().ux())>, CellField>);
  LatticeGrid g{24, 12, 12};
  Coupling c(g, 1.5, 0.9);
  const Lattice lat(g, 0.6, 0.1875);
  for (const double* p : {lat.rho().data(), lat.ux().data(), lat.uy().data(), lat.uz().data()}) {
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(offset(p, kLine), 0u);
  }
  for (const double* p : {c.liquid_fraction().data(), c.liquid_fraction_prev().data(), c.force_x(), c.force_y(), c.force_z()}) {
    ASSERT_NE(p, nullptr);
    EXPECT_EQ(offset(p, kLine), 0u);
  }
}

}  // namespace
}  // namespace slurry
