# Two short runs for the Slurm suite's packing and cancel checks (run.duration is set per check).
name: slurm_small
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85}
  numerics: {d_over_dx: 1.0, lambda_over_d: 1.5, u_inf_lattice: 0.02}   # pinned: the suite's timings assume 50 steps per d/u_inf
  run: {duration: 3.0, sample_every: 0.05, restart_every: 1.0, snapshot_every: 0.0, threads: 1}
sweep:
  run.seed: [1, 2]
