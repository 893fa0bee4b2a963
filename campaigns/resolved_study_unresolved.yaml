# The unresolved method at the resolved parameter study's points (reports/benchmarks/
# slurry_resolved_study.yaml: phi 0.3, 0.4, 0.5 at Re_inf 1.85, rho_s/rho 4, resolved at d = 8 Delta):
# d = Delta, lambda = 1.5 d (the paper's setting), the drag on the interpolated velocity (the paper's)
# and on the undisturbed one (issue 22). `campaign compare resolved_study_unresolved --benchmark
# slurry_resolved_study` compares every observable point by point.
name: resolved_study_unresolved
description: "Unresolved phi 0.3/0.4/0.5 at Re_inf 1.85 (d = Delta, lambda 1.5 d), both drag velocities, against the resolved study."
base:
  suspension: {density_ratio: 4.0, re_inf: 1.85}
  numerics: {d_over_dx: 1.0, lambda_over_d: 1.5}
  run: {duration: 150.0, sample_every: 0.1, restart_every: 25.0, seed: 1}
sweep:
  suspension.solids_fraction: [0.3, 0.4, 0.5]
  physics.drag.velocity: [interpolated, undisturbed]
until_error: 5%
max_extend_factor: 2
