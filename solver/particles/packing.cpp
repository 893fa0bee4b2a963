#include "particles/packing.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "particles/neighbour_search.hpp"

namespace slurry {
namespace {
double uniform01(std::mt19937_64& g) { return double(g() >> 11) * 0x1.0p-53; }  // portable, unlike std::uniform_real

// Gauss-Seidel pass: pushes overlapping pairs (centre distance below dd) apart. Returns max overlap.
double relax_pass(Particles& p, NeighbourSearch& ns, double dd) {
  const auto& pairs = ns.find_pairs(p);
  double worst = 0.0;
  for (const Pair& c : pairs) {
    const double dx = min_image(p.x[c.j] - p.x[c.i], p.box[0]);
    const double dy = min_image(p.y[c.j] - p.y[c.i], p.box[1]);
    const double dz = min_image(p.z[c.j] - p.z[c.i], p.box[2]);
    const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double ov = dd - r;
    if (ov <= 0 || r == 0) continue;
    worst = std::max(worst, ov);
    const double s = 0.5 * ov * 1.02 / r;  // slight over-relaxation speeds convergence
    p.x[c.i] = wrap(p.x[c.i] - s * dx, p.box[0]), p.x[c.j] = wrap(p.x[c.j] + s * dx, p.box[0]);
    p.y[c.i] = wrap(p.y[c.i] - s * dy, p.box[1]), p.y[c.j] = wrap(p.y[c.j] + s * dy, p.box[1]);
    p.z[c.i] = wrap(p.z[c.i] - s * dz, p.box[2]), p.z[c.j] = wrap(p.z[c.j] + s * dz, p.box[2]);
  }
  return worst;
}
}  // namespace

PackingResult build_random_packing(Particles& p, std::size_t n, std::uint64_t seed, double tol) {
  std::mt19937_64 rng(seed);
  p.resize(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    p.x[i] = uniform01(rng) * p.box[0];
    p.y[i] = uniform01(rng) * p.box[1];
    p.z[i] = uniform01(rng) * p.box[2];
  }
  const double d = p.diameter;
  const double target = d * (1.0 + tol);  // relax to a slightly larger diameter: overlaps at d end <= 0
  NeighbourSearch ns(target * 1.0001);
  int iters = 0;
  // grow from half the diameter to the target in stages, relaxing each stage
  const int stages = 30;
  for (int s = 0; s <= stages; ++s) {
    const double dd = target * (0.5 + 0.5 * double(s) / stages);
    const double stage_tol = s == stages ? tol * d : 0.02 * dd;
    for (int k = 0; k < 20000; ++k) {
      ++iters;
      if (relax_pass(p, ns, dd) <= stage_tol) break;
      if (k == 19999)
        throw std::runtime_error(fmt::format("packing did not converge at diameter {:.4f} d after {} passes",
                                             dd / d, iters));
    }
  }
  // measure the final overlap against the true diameter
  double worst = 0.0;
  for (const Pair& c : ns.find_pairs(p)) worst = std::max(worst, d - c.dist);
  return {worst / d, iters};
}

}  // namespace slurry
