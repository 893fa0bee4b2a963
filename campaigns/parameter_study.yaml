# The paper's Fig. 6 study: solids fraction phi 0.3-0.5 x Re_inf {0.1, 1, 10} at d = Delta and
# lambda = 1.5 d (15 runs). Benchmarks: Garside & Al-Dibouni and Richardson-Zaki correlations.
name: parameter_study
description: "Paper Fig. 6: phi x Re_inf at d/Delta = 1, lambda/d = 1.5."
base:
  suspension: {density_ratio: 4.0}
  numerics: {d_over_dx: 1.0, lambda_over_d: 1.5}
  run: {duration: 100.0, sample_every: 0.1, restart_every: 10.0, snapshot_every: 100.0, seed: 1}
sweep:
  suspension.solids_fraction: [0.3, 0.35, 0.4, 0.45, 0.5]
# Re_inf = 0.1 needs a smaller lattice velocity: at 0.02 the contacts and the lubrication are too stiff
# for t_c = 10 steps (slurry refuses it and quotes the window, here [0.001, 0.00296]).
zip:
  - {suspension.re_inf: [0.1, 1.0, 10.0], numerics.u_inf_lattice: [0.0025, 0.02, 0.02]}
