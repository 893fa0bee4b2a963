# The resolved base case (phi 0.35, Re_inf 1.85, rho_s/rho 4) in a box of half the paper's size,
# 12 x 6 x 6 d (289 spheres), at d = 8 and 12 Delta: the resolution's effect on us and the
# fluctuations at 1/8 of the cost of campaigns/resolved_base_case.yaml, and with
# resolved_base_case_d8.yaml the box's effect at d = 8 Delta. 60 d/u_inf: in the full box at d = 8
# Delta us relaxes from 0.17 to a plateau of ~0.128 over the first ~40 d/u_inf (the microstructure
# of the random initial packing evolving), so shorter runs are not steady.
name: resolved_resolution
description: "Resolved base case, 12 x 6 x 6 d, d/Delta in {8, 12}: resolution and box size."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85, d_over_nx: 0.083333333333333333}
  physics: {coupling: resolved, rotation: true}
  run: {duration: 60.0, sample_every: 0.05, restart_every: 5.0, seed: 1}
sweep:
  numerics.d_over_dx: [8.0, 12.0]
until_error: 5%
max_extend_factor: 2
