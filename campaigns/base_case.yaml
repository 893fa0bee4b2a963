# The paper's Fig. 5 study: resolution d/Delta {2, 1, 0.75} x kernel width lambda/d {1, 1.5, 2, 3,
# inf (uniform mapping)} at the base case phi = 0.35, Re_inf = 1.85, rho_s/rho = 4 (15 runs).
# Benchmarks: paper_resolved (us ~ 0.135), eq. A3 for lambda = inf, hindered-settling correlations.
name: base_case
description: "Paper Fig. 5: d/Delta x lambda/d at the base case."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85}
  physics:
    drag: {beta: 2.65, reynolds: interstitial}
  # 200 d/u_inf: the quasi-steady window starts 25-70 d/u_inf in and tau_int is 5-8 d/u_inf, so
  # 100 d/u_inf left most runs not steady (n_eff < 20). At u_inf_lattice 0.02 it took 6 min 28 s on
  # 2 cores (2026-12-17, 752 core-s); with the default auto (0.0067 at d = Delta: 3x the steps) and the
  # coupled lubrication the dry run predicts 2180 core-s, ~30 min with --jobs 2.
  run: {duration: 200.0, sample_every: 0.1, restart_every: 10.0, snapshot_every: 200.0, seed: 1}
sweep:
  numerics.d_over_dx: [2.0, 1.0, 0.75]
  numerics.lambda_over_d: [1.0, 1.5, 2.0, 3.0, inf]
