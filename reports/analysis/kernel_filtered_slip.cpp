// The resolved analogue of the unresolved us_seen at several lambda/d, from one resolved snapshot
// (issue 20): the liquid coarse-grained onto cells of side ~d and interpolated with the mapping kernel
// of half width lambda, by the solver's own UnresolvedView (what a resolved run's series writes as
// us_seen for its one numerics.lambda_over_d), for lambda/d 1, 1.5, 2, 3, inf; also the snapshot's us.
// Build: g++ -O2 -std=c++20 -I solver reports/analysis/kernel_filtered_slip.cpp solver/coupling/unresolved_view.cpp -o /tmp/kfs
// Input: the snapshot's datasets as raw little-endian doubles in DIR (h5dump -d /solids_fraction -b LE
//   -o DIR/phi.bin SNAP.h5; likewise /ux -> ux.bin, /particles/{x,y,z,ux} -> px, py, pz, pux .bin).
// Run:   /tmp/kfs DIR d_cells nx ny nz      (positions are in d, velocities in u_inf, as snapshots store)
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "coupling/unresolved_view.hpp"

std::vector<double> load(const std::string& f) {
  std::ifstream in(f, std::ios::binary);
  std::vector<double> v;
  double x;
  while (in.read(reinterpret_cast<char*>(&x), 8)) v.push_back(x);
  return v;
}

int main(int argc, char** argv) {
  if (argc != 6) return std::fprintf(stderr, "usage: %s DIR d_cells nx ny nz\n", argv[0]), 2;
  const std::string dir = argv[1];
  const double d = std::atof(argv[2]);
  const slurry::LatticeGrid grid{std::atoi(argv[3]), std::atoi(argv[4]), std::atoi(argv[5])};
  const auto phi = load(dir + "/phi.bin"), ux = load(dir + "/ux.bin");
  slurry::Particles p;
  p.x = load(dir + "/px.bin"), p.y = load(dir + "/py.bin"), p.z = load(dir + "/pz.bin");
  const auto pux = load(dir + "/pux.bin");
  if (std::int64_t(phi.size()) != grid.n() || ux.size() != phi.size() || pux.size() != p.x.size())
    return std::fprintf(stderr, "sizes do not match the grid\n"), 1;
  for (std::size_t k = 0; k < p.x.size(); ++k) p.x[k] *= d, p.y[k] *= d, p.z[k] *= d;  // in cells
  std::vector<double> liquid(phi.size());
  double sphi = 0, wl = 0, wu = 0, mp = 0;
  for (std::size_t i = 0; i < phi.size(); ++i) liquid[i] = 1 - phi[i], sphi += phi[i], wl += liquid[i], wu += liquid[i] * ux[i];
  for (double v : pux) mp += v;
  mp /= double(pux.size());
  const double phis = sphi / double(phi.size());
  std::printf("phi %.4f  us %.4f (dimensionless, / u_inf)\n", phis, (1 - phis) * std::fabs(wu / wl - mp));
  for (double lod : {1.0, 1.5, 2.0, 3.0, double(INFINITY)}) {
    slurry::UnresolvedView view(grid, d, lod);
    std::vector<double> seen;
    view.velocity_x(p, liquid, ux.data(), seen);
    double s = 0;
    for (double v : seen) s += v;
    std::printf("lambda/d %.1f  us_seen %.4f (dimensionless, / u_inf)\n", lod, (1 - phis) * std::fabs(s / double(seen.size()) - mp));
  }
}
