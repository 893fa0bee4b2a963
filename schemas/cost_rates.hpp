// Rates of the dry-run cost model, one source for both sides: `campaign submit --dry-run`
// (pipeline/manager.cpp, Manager::predict) and `slurry bench --scaling` (bench/bench_particles.hpp,
// CostModel), which compares them with a fresh 1-thread fit. Core-seconds per step on 1 thread:
//   cells * kPerCell + particles * (kPerParticle + kPerStencilCell * W^3),
// W = floor(2 lambda / Delta) + 2 (no stencil term for uniform mapping). Fitted to finished runs on the
// 2-core development machine; how and when: docs/campaigns.md (cost model).
#pragma once

namespace slurry::cost_rates {
inline constexpr double kPerCell = 0.0182e-6;        // s per cell and step: lattice, coupling fields, diagnostics
inline constexpr double kPerParticle = 0.232e-6;     // s per particle and step: drag, neighbours, contacts, lubrication
inline constexpr double kPerStencilCell = 2.69e-9;   // s per particle, stencil cell and step: map, interpolate, spread
// physics.coupling: resolved: s per immersed-boundary marker and step (3 forcing iterations of 27 cells,
// sphere by sphere), from resolved base-case runs at phi 0.35 on 2 threads (2026-12-24), their
// core-seconds per step as 1-thread s less the cell and particle terms: 1.8e-7 at d = 8 Delta (12 x 6 x 6
// d, 289 spheres x 162 markers), 2.2e-7 at d = 12 (24 x 12 x 12 d, 2310 x 392). 6.4e-7 before the
// sphere-by-sphere iterations.
inline constexpr double kPerMarker = 2.0e-7;
// scene: stirred_tank (slurry info's "scene"), from the paper's tank (W = 110, 1.13 M cells, 283,689
// particles, lambda 1.5 Delta) on 1 thread, quiet machine, 2026-12-24 (docs/tank.md): the liquid alone
// 21.5 steps/s -> 41 ns per cell and step (walls, Smagorinsky collision, impeller forcing) in place of
// kPerCell; 31 ns = 41 x 23.5 / 31.1 since the AVX-512 kernels took the tank's rows and the model's
// rates (2026-12-25: `slurry run` 0.25 revolutions, 23.5 -> 31.1 steps/s, the two binaries in the same
// minutes; scaled to the fit's machine state, 28.4 ns as read that day). The particle term is kept: the
// lattice with phi_c gained as much as the liquid alone (a driver, 27.7 -> 39.9 MLUPS); with particles 0.323 s per step -> 0.975 us per particle and step, 0.41 us above the box's
// kPerParticle + kPerStencilCell W^3 (wall and impeller contacts, the bed's denser contacts and
// lubrication); its set-up (the bed's packing, 23-32 s) ~100 us per particle.
inline constexpr double kTankPerCell = 31.0e-9;
// The tank's liquid alone (tank.solids_fraction 0) computes the bare velocity only at the impeller's
// stencil cells and clears only the cells it forced: 25 ns = 41 x 23.5 / 39.0 (2026-12-25, `slurry run`
// 0.25 revolutions at 39.0 steps/s, the same scaling as above).
inline constexpr double kTankLiquidPerCell = 25.0e-9;
inline constexpr double kTankExtraPerParticle = 0.41e-6;
inline constexpr double kTankStartPerParticle = 100e-6;
// A run on T threads costs T / S(T) times the core-seconds of one on 1 thread, with the speedup
// S(T) = 1 + kSpeedupPerExtraThread (T - 1): S(2) = 1.3, a middle value of the 1.03-1.62x the 2-core
// development VM gave (why, and what it predicts: docs/campaigns.md, Cost model). Only T = 2 has
// been measured.
inline constexpr double kSpeedupPerExtraThread = 0.3;
inline constexpr double thread_cost_factor(unsigned threads) {
  return threads <= 1 ? 1.0 : double(threads) / (1.0 + kSpeedupPerExtraThread * double(threads - 1));
}
}  // namespace slurry::cost_rates
