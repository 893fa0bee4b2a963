// Comparisons the tests share: byte equality and the largest difference of two arrays of doubles
// (std::vector<double> or CellField, any allocator).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstring>

#include <gtest/gtest.h>

namespace slurry::test {

// The same doubles, bit for bit (so -0 differs from 0 and a NaN equals its own bytes).
inline bool same_bytes(const double* a, const double* b, std::size_t n) {
  return n == 0 || std::memcmp(a, b, n * sizeof(double)) == 0;  // no memcmp of null for empty arrays
}
template <class A, class B>
bool same_bytes(const A& a, const B& b) {
  return a.size() == b.size() && same_bytes(a.data(), b.data(), a.size());
}

// max_i |a_i - b_i|; a size mismatch fails the test (and the common part is compared).
template <class A, class B>
double max_abs_diff(const A& a, const B& b) {
  EXPECT_EQ(a.size(), b.size());
  double m = 0;
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) m = std::fmax(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace slurry::test
