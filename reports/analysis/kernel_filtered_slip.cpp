// The resolved analogue of the unresolved us_seen, from a resolved snapshot (issue 20): the liquid
// velocity filtered around each sphere centre by the clipped-polynomial mapping kernel of half width
// lambda (eqs. 9-10, the unresolved method's own weights), weighted by the liquid fraction, for
// lambda/d 1, 1.5, 2, 3; also the snapshot's us. Used for the closing note of 2026-12-23 (issue 20);
// the series' own us_seen of resolved runs filters over a cube of side d instead.
// Build: g++ -O2 -I solver reports/analysis/kernel_filtered_slip.cpp -o /tmp/kfs
// Input: the snapshot's datasets as raw little-endian doubles in DIR (h5dump -d /solids_fraction -b LE
//   -o DIR/phi.bin SNAP.h5; likewise /ux -> ux.bin, /particles/{x,y,z,ux} -> px, py, pz, pux .bin).
// Run:   /tmp/kfs DIR d_cells nx ny nz      (positions are in d, velocities in u_inf, as snapshots store)
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>
#include <string>
#include "coupling/mapping_kernel.hpp"
std::vector<double> load(const std::string& f) { std::ifstream in(f, std::ios::binary); std::vector<double> v; double x; while (in.read((char*)&x, 8)) v.push_back(x); return v; }
int main(int argc, char** argv) {
  const std::string dir = argv[1]; const double d = atof(argv[2]); const int nx = atoi(argv[3]), ny = atoi(argv[4]), nz = atoi(argv[5]);
  auto phi = load(dir + "/phi.bin"), ux = load(dir + "/ux.bin"), px = load(dir + "/px.bin"), py = load(dir + "/py.bin"), pz = load(dir + "/pz.bin"), pux = load(dir + "/pux.bin");
  const std::size_t N = px.size(); double mp = 0; for (double v : pux) mp += v; mp /= N;
  double sphi = 0, wl = 0, wu = 0; for (std::size_t i = 0; i < phi.size(); ++i) { double l = 1 - phi[i]; wl += l; wu += l * ux[i]; sphi += phi[i]; }
  const double phis = sphi / phi.size();
  std::printf("phi %.4f  us %.4f\n", phis, (1 - phis) * std::fabs(wu / wl - mp));
  for (double lod : {1.0, 1.5, 2.0, 3.0}) {
    slurry::MappingKernel k(lod * d); const int W = k.width(); std::vector<double> wx(W), wy(W), wz(W);
    double seen = 0;
    for (std::size_t p = 0; p < N; ++p) {
      int sx, sy, sz; k.weights(px[p] * d, sx, wx.data()); k.weights(py[p] * d, sy, wy.data()); k.weights(pz[p] * d, sz, wz.data());
      double num = 0, den = 0;
      for (int c = 0; c < W; ++c) { if (wz[c] == 0) continue; int z = ((sz + c) % nz + nz) % nz;
        for (int b = 0; b < W; ++b) { double wyz = wy[b] * wz[c]; if (wyz == 0) continue; int y = ((sy + b) % ny + ny) % ny;
          for (int a = 0; a < W; ++a) { int x = ((sx + a) % nx + nx) % nx; std::size_t i = x + std::size_t(nx) * (y + std::size_t(ny) * z);
            double w = wx[a] * wyz * (1 - phi[i]); num += w * ux[i]; den += w; } } }
      seen += num / den;
    }
    std::printf("lambda/d %.1f  us_seen %.4f\n", lod, (1 - phis) * std::fabs(seen / N - mp));
  }
}
