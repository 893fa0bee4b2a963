// Shared helpers for scene-level tests: build a spec from overrides, solve eq. A3.
#pragma once
#include <cmath>
#include <string>

#include <fmt/format.h>
#include <vector>

#include "io/spec.hpp"
#include "scenes/lattice_units.hpp"
#include "scenes/periodic_settling.hpp"

namespace slurry::test {

inline RunSpec spec_with(const std::vector<std::string>& overrides) {
  return parse_run_spec("scene: periodic_settling\n", overrides, "test");
}

// Root of eq. A3 for us/u_inf: x = (1 - phi)^(beta + 2) (1 + 0.15 Re_inf^0.687) / (1 + 0.15 Re_d^0.687),
// Re = x Re_inf is the superficial-slip Reynolds number; the drag law sees Re_d = Re / (1 - phi) with
// the interstitial definition, Re_d = Re with the superficial one (PHYSICS.md Sec. 4). Bisection.
inline double a3_root(double phi, double re_inf, double beta, bool superficial) {
  auto g = [&](double x) {
    const double re = x * re_inf, re_d = superficial ? re : re / (1.0 - phi);
    return x - std::pow(1.0 - phi, beta + 2.0) * (1.0 + 0.15 * std::pow(re_inf, 0.687)) /
                   (1.0 + 0.15 * std::pow(re_d, 0.687));
  };
  double lo = 0.0, hi = 1.0;  // g(0) < 0, g(1) > 0
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace slurry::test
