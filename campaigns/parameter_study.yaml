# The paper's Fig. 6 study: solids fraction phi 0.3-0.5 x Re_inf {0.1, 1, 10} at d = Delta and
# lambda = 1.5 d (15 runs). Benchmarks: Garside & Al-Dibouni and Richardson-Zaki correlations.
name: parameter_study
description: "Paper Fig. 6: phi x Re_inf at d/Delta = 1, lambda/d = 1.5."
base:
  suspension: {density_ratio: 4.0}
  numerics: {d_over_dx: 1.0, lambda_over_d: 1.5}
  run: {duration: 100.0, sample_every: 0.1, restart_every: 10.0, snapshot_every: 100.0, seed: 1}
# The lattice velocity is the default numerics.u_inf_lattice: auto, which picks per point the largest
# value that meets every stability limit and the overlap target (1e-2 d): at Re_inf = 0.1 the
# lubrication's damping binds (0.00296), at 1 and 10 the overlap target (0.007-0.012; slurry info).
sweep:
  suspension.solids_fraction: [0.3, 0.35, 0.4, 0.45, 0.5]
  suspension.re_inf: [0.1, 1.0, 10.0]
