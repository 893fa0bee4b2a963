# Resolved benchmark set over the parameter study's points: phi {0.3, 0.4, 0.5} x Re_inf {0.1, 1.85,
# 10}, rho_s/rho 4, box 24 x 12 x 12 d, at d = 8 Delta (12 does not fit a session here: see
# campaigns/resolved_base_case.yaml for its cost). At Re_inf 0.1 the auto u_inf_lattice is limited
# by the viscosity (tau <= 5) and the runs take more steps per d/u_inf. 60 d/u_inf: us relaxes
# from the random packing over ~40 d/u_inf (resolved_base_case_d8.yaml).
# What ran (2026-12-23/24, `--where suspension.re_inf=1.85`, each extended to the cap 120 d/u_inf,
# 2.6-3.9 k core-s): the three Re_inf 1.85 points ended not steady (n_eff 20, 6, 5: the dense
# points relax slowly) with us = 0.1814 +- 0.0009, 0.0860 +- 0.0004, 0.0366 +- 0.0002 at phi 0.3, 0.4,
# 0.5; exported with --include-not-steady as reports/benchmarks/slurry_resolved_study.yaml. phi 0.3 at
# Re_inf 10 reached 99 d/u_inf (interrupted, us 0.210 +- 0.002, not steady); the rest did not run.
name: resolved_parameter_study
description: "Resolved set: phi x Re_inf at d = 8 Delta (issue 20)."
base:
  suspension: {density_ratio: 4.0, d_over_nx: 0.041666666666666667}
  numerics: {d_over_dx: 8.0}
  physics: {coupling: resolved, rotation: true}
  run: {duration: 60.0, sample_every: 0.05, restart_every: 2.0, seed: 1}
sweep:
  suspension.solids_fraction: [0.3, 0.4, 0.5]
  suspension.re_inf: [0.1, 1.85, 10.0]
until_error: 5%
max_extend_factor: 2
