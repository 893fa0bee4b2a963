# The resolved base case (campaigns/resolved_base_case.yaml) at d = 8 Delta: the size that fits a
# session here. 1.77 M cells, 2310 spheres of 170 markers, 171 steps per d/u_inf at the auto
# u_inf_lattice (0.047), 3.7 steps/s on 2 cores (2026-12-23). us relaxes from 0.17 to its plateau
# over the first ~40 d/u_inf (the random packing's microstructure evolving), so the 30 d/u_inf below
# end not steady and until_error extends the run, to 120 d/u_inf in the run of 2026-12-23 (61 min):
# us = 0.1268 +- 0.0003, the set reports/benchmarks/slurry_resolved_d8.yaml.
name: resolved_base_case_d8
description: "Resolved base case: phi 0.35, Re_inf 1.85, rho_s/rho 4, 24 x 12 x 12 d, d = 8 Delta."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85, d_over_nx: 0.041666666666666667}
  numerics: {d_over_dx: 8.0}
  physics: {coupling: resolved, rotation: true}
  run: {duration: 30.0, sample_every: 0.05, restart_every: 2.0, snapshot_every: 20.0, seed: 1}
until_error: 5%
max_extend_factor: 4
