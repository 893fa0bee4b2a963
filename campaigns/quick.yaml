# A small campaign that finishes in a few minutes on 2 cores: the base case at d = Delta with
# kernel mapping (lambda = 1.5 d) and uniform mapping. 600 d/u_inf each: the quasi-steady window
# starts ~30 d/u_inf in and tau_int of us is 9-34 d/u_inf at lambda = 1.5 d (seeds 1 and 2,
# measured 2026-12-20), so 40 or 300 d/u_inf ended not_steady (n_eff < 20). until_error extends
# a run that is still not steady (or above 2% error) by resuming it, up to 3 x 600 d/u_inf.
# u_inf_lattice is pinned at 0.02 (50 steps per d/u_inf) for speed, whatever the solver's default:
# about 65 s for the kernel run and 25 s for uniform mapping on one core of the development VM.
name: quick
description: "Smoke test: base case, d/Delta = 1, lambda/d in {1.5, inf}, 600 d/u_inf (~1.5 min on 2 cores)."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85}
  numerics: {d_over_dx: 1.0, u_inf_lattice: 0.02}
  run: {duration: 600.0, sample_every: 0.05, restart_every: 25.0, snapshot_every: 600.0, seed: 1}
sweep:
  numerics.lambda_over_d: [1.5, inf]
until_error: 2%
max_extend_factor: 3
