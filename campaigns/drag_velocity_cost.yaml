# What the undisturbed drag velocity costs and buys (issue 22): the base case (phi 0.35, d = Delta) at
# physics.drag.velocity interpolated (the paper) and undisturbed (the particle's own disturbance
# removed), lambda/d 1, 1.5, 3 and uniform mapping, 150 d/u_inf. `campaign cost` shows the
# core-seconds per d/u_inf and the slip's error against the resolved benchmark for each setting.
name: drag_velocity_cost
description: "Base case with the drag on the interpolated vs the undisturbed liquid velocity: cost and error."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85}
  numerics: {d_over_dx: 1.0}
  run: {duration: 150.0, sample_every: 0.1, restart_every: 10.0, snapshot_every: 0.0}
sweep:
  physics.drag.velocity: [interpolated, undisturbed]
  numerics.lambda_over_d: [1.0, 1.5, 3.0, inf]
