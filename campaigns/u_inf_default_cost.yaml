# What the default lattice velocity costs (issue 21): the base case (d = Delta, lambda = 1.5 d) at
# numerics.u_inf_lattice: auto (0.0067 here: the overlap target of 1e-2 d binds) against the former
# default 0.02 (peak overlap 0.03-0.04 d), two seeds each, 200 d/u_inf. `campaign cost` shows the
# core-seconds per d/u_inf and the slip's error against the resolved benchmark for both settings.
name: u_inf_default_cost
description: "Base case at u_inf_lattice auto vs 0.02: the cost and the error of the default."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85}
  numerics: {d_over_dx: 1.0, lambda_over_d: 1.5}
  run: {duration: 200.0, sample_every: 0.1, restart_every: 10.0, snapshot_every: 0.0}
sweep:
  numerics.u_inf_lattice: [auto, 0.02]
  run.seed: [1, 2]
