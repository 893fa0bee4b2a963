// Dense random initial packings (PHYSICS.md Sec. 7): random placement, then growth with overlap
// relaxation (a Lubachevsky-Stillinger-like growth without dynamics). Seeded and reproducible.
#pragma once
#include <cstdint>

#include "particles/particles.hpp"

namespace slurry {

struct PackingResult {
  double max_overlap_over_d;
  int iterations;
};

// Places n particles of p.diameter in p.box; max overlap below tol * d. Throws std::runtime_error
// if it cannot (solids fraction too high for the method).
PackingResult build_random_packing(Particles& p, std::size_t n, std::uint64_t seed, double tol = 1e-4);

}  // namespace slurry
