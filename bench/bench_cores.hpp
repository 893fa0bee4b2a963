// "core_scaling" of `slurry bench`: how T threads compare with one thread on each of the T cores.
// On a shared VM the cores do not run at the same speed (here one ran up to 35% slower than the
// other for minutes at a time), so "2 threads / 1 thread" depends on which core the 1-thread run
// got. Each repetition times one thread pinned to each core in turn, then T threads, back to back;
// the ratios are per repetition (same moment): speedup over the mean core and efficiency over the
// sum of the cores' rates (0.9 on equal cores is a speedup of 1.8).
#pragma once
#include <string>
#include <vector>

namespace slurry::bench {

// JSON member "core_scaling" for `threads` threads (> 1): the one-way time of a cache line between
// the first two CPUs (ns), two arithmetic probes (see bench_cores.cpp), particles (coupling +
// contacts at d = Delta, lambda = 1.5 d, in the base-case box and, unless quick, in one twice as
// large per side) and, for each of `lattice_sizes` (cells per side), the lattice step single phase
// and coupled (phi_c, previous phi_c, force field). These are the figures for
// "T threads against 1 thread": same-moment ratios, unlike the ratio of the per-thread-count
// medians, which are measured minutes apart while the machine's bandwidth drifts.
std::string core_scaling_json(int threads, int reps, bool quick, const std::vector<int>& lattice_sizes);

// JSON member "work_split": the base-case scene with `threads` threads in interleaved blocks of
// steps, shares adapting (WorkSplit) against equal shares held fixed, in one process: seconds per
// step of each block and the ratio adapting / equal per pair of blocks (min/median/max).
std::string work_split_json(int threads, int reps, bool quick);

}  // namespace slurry::bench
