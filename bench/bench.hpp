// `slurry bench`: measured speed of the lattice against a same-run memory roofline, of the particle
// coupling and contacts, and of the full base-case step (issue: performance). Not a test.
#pragma once
#include <string>
#include <vector>

namespace slurry::bench {

struct Options {
  std::vector<int> threads = {1, 2};
  std::vector<int> sizes = {64, 128, 192};
  int repetitions = 5;
  bool scaling = false;  // also the scaling table (time per step against cells, particles, lambda/d)
  bool quick = false;  // small sizes and few steps, for a smoke test
  bool lattice_only = false;  // the probe, the yardsticks, the lattice sizes and kernels: nothing else
  std::string stream19;  // path of lbmperf's stream19, built: its update-19 (+ SW prefetch) runs right after the probe
  std::string lbm_ref;  // path of ../shared/tools/lbmperf's lbm_ref, built: its aa and aa_ext kernels run beside ours
};

// Runs every benchmark and returns the JSON document (a list, one object per thread count).
std::string run(const Options& o);

}  // namespace slurry::bench
