// Shared by the parts of `slurry bench`: min/median/max of repeated samples and their JSON form,
// and the coupling fields of a coupled lattice step.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "lattice/huge_page_buffer.hpp"
#include "lattice/lattice.hpp"

namespace slurry::bench {

struct Stats { double min, median, max; };
inline Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v.front(), v[v.size() / 2], v.back()};
}
inline std::string json(const Stats& s) {
  return fmt::format("{{\"min\": {:.4g}, \"median\": {:.4g}, \"max\": {:.4g}}}", s.min, s.median, s.max);
}

// The coupling fields a coupled lattice step really reads: phi_c, previous phi_c, a force field.
struct CoupledFields {
  CellField phic, prev, fx, fy, fz;  // the coupling's own storage (coupling/coupling.hpp)
  explicit CoupledFields(std::int64_t n) : phic(n), prev(n), fx(n, 1e-6), fy(n, 0.0), fz(n, 0.0) {
    for (std::int64_t i = 0; i < n; ++i) phic[i] = 0.65 + 0.05 * std::sin(0.1 * double(i)), prev[i] = phic[i];
  }
  LatticeSources sources() const {
    LatticeSources s;
    s.liquid_fraction = phic.data(), s.liquid_fraction_prev = prev.data();
    s.force_x = fx.data(), s.force_y = fy.data(), s.force_z = fz.data();
    return s;
  }
};

}  // namespace slurry::bench
