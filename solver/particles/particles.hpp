// Particle state, structure of arrays. Knows nothing of the lattice.
#pragma once
#include <array>
#include <cstdint>
#include <numeric>
#include <vector>

namespace slurry {

struct Particles {
  double diameter = 1, mass = 1;
  double box[3] = {1, 1, 1};  // periodic box lengths
  std::vector<double> x, y, z;      // centres
  std::vector<double> ux, uy, uz;   // linear velocities
  std::vector<double> fx, fy, fz;   // non-hydrodynamic force of this step (gravity, contacts)
  std::vector<double> wx, wy, wz;   // angular velocities; empty unless the scene has rotation
  // Identity of each stored particle (its index in the initial packing): storage is re-sorted in
  // space (particles/spatial_order.hpp), outputs are written in id order.
  std::vector<std::int64_t> id;

  std::size_t size() const { return x.size(); }
  // Every per-particle double array (those of modules that are off are empty): the one list that
  // whatever carries or counts particle state (the spatial sort, the memory count) goes through.
  // The last 3 (angular velocities) exist only with rotation.
  template <class Self>  // Particles or const Particles
  static auto arrays_of(Self& p) {
    return std::array{&p.x, &p.y, &p.z, &p.ux, &p.uy, &p.uz, &p.fx, &p.fy, &p.fz, &p.wx, &p.wy, &p.wz};
  }
  auto arrays() { return arrays_of(*this); }
  auto arrays() const { return arrays_of(*this); }
  void resize(std::size_t n, bool rotation) {
    const auto all = arrays();
    for (std::size_t a = 0; a < all.size(); ++a)
      if (rotation || a < all.size() - 3) all[a]->assign(n, 0.0);
    id.resize(n);
    std::iota(id.begin(), id.end(), 0);
  }
};

// Minimum-image wrap of a separation component.
inline double min_image(double d, double L) {
  if (d > 0.5 * L) return d - L;
  if (d < -0.5 * L) return d + L;
  return d;
}
inline double wrap(double x, double L) {
  if (x >= L) x -= L;
  if (x < 0) x += L;
  if (x >= L) x = 0;  // x was -tiny: x + L rounds to L
  return x;
}

}  // namespace slurry
