# A small campaign that finishes in a few minutes on 2 cores: the base case at d = Delta with
# kernel mapping (lambda = 1.5 d) and uniform mapping, 40 d/u_inf each.
name: quick
description: "Smoke test: base case, d/Delta = 1, lambda/d in {1.5, inf}, 40 d/u_inf (~15 s per run on one core)."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85}
  numerics: {d_over_dx: 1.0}
  run: {duration: 40.0, sample_every: 0.05, restart_every: 5.0, snapshot_every: 40.0, seed: 1}
sweep:
  numerics.lambda_over_d: [1.5, inf]
