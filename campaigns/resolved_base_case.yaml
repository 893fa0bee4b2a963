# The paper's resolved base case (Sec. 3.1, its ref. [9]): phi 0.35, rho_s/rho 4, Re_inf 1.85, box
# 24 x 12 x 12 d, spheres resolved by d = 12 Delta (physics.coupling: resolved, docs/method.md
# "Resolved coupling"). The paper reports us ~ 0.135 u_inf. 5.97 M cells, 2310 spheres of 392
# markers, 240 steps per d/u_inf at the auto u_inf_lattice 0.05 (Mach 0.087), 1.46 GB.
# Cost on 2 cores (2026-12-24, sphere-by-sphere forcing): 4.1 steps/s, the immersed boundary ~70% of
# the step. us relaxes from the random packing over ~40 d/u_inf, so the 60 d/u_inf below end not
# steady and until_error extends the run to 120 d/u_inf (28800 steps, ~2 h here alone). The run of
# 2026-12-24 (extended to 120): us = 0.1379 +- 0.0002, window from 45 d/u_inf, steady; set
# reports/benchmarks/slurry_resolved_d12.yaml.
name: resolved_base_case
description: "Resolved base case: phi 0.35, Re_inf 1.85, rho_s/rho 4, 24 x 12 x 12 d, d = 12 Delta."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85, d_over_nx: 0.041666666666666667}
  numerics: {d_over_dx: 12.0}
  physics: {coupling: resolved, rotation: true}
  run: {duration: 60.0, sample_every: 0.05, restart_every: 2.0, snapshot_every: 20.0, seed: 1}
until_error: 5%
max_extend_factor: 2
