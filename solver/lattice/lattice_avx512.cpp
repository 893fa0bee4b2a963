// The lattice step's row kernels built for AVX-512 (lattice_rows.inc, the same source as the
// baseline's): only the code of lattice_rows.inc takes the target; the headers are included before
// it, so no inline function of theirs is emitted with AVX-512 instructions for the rest of the program.
#include <immintrin.h>  // _mm512_fmadd_pd (always inline: nothing of it is emitted outside the target)

#include <algorithm>
#include <cstdint>
#include <vector>

#include "lattice/d3q19.hpp"
#include "lattice/lattice_rows.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#pragma GCC push_options
#pragma GCC target("avx512f,avx512dq,avx512vl,avx512bw,prefer-vector-width=512")
#define SLURRY_PLANES planes_avx512
#define SLURRY_ALIGNED_ROWS
#include "lattice/lattice_rows.inc"
#pragma GCC pop_options

namespace slurry::lattice_rows {
bool avx512_supported() {
  return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512bw");
}
}  // namespace slurry::lattice_rows
#else
namespace slurry::lattice_rows {
void planes_avx512(const StepPlanes& a, int z0, int z1) { planes_avx2(a, z0, z1); }
bool avx512_supported() { return false; }
}  // namespace slurry::lattice_rows
#endif
