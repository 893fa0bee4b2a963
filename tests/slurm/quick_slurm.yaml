# campaigns/quick.yaml for the Slurm suite (tests/slurm/run_suite.sh): the same two runs and the same
# name, except that the uniform-mapping run lasts longer (4000 d/u_inf instead of 40: 200000 steps,
# about 1.8 min on one core of the development machine) so that its first job outlasts a 1-minute
# time limit and has to be resumed. At 1200 d/u_inf, once the Verlet list made contacts faster
# (2026-12-17), the run finished inside the limit when the machine was idle (~1900 steps/s).
name: quick
description: "quick.yaml through Slurm: lambda/d in {1.5, inf}; the inf run long enough to hit a 1-minute job limit."
base:
  suspension: {solids_fraction: 0.35, density_ratio: 4.0, re_inf: 1.85}
  numerics: {d_over_dx: 1.0, u_inf_lattice: 0.02}   # pinned, as in quick.yaml: the timings above are at 50 steps per d/u_inf
  run: {sample_every: 0.05, restart_every: 5.0, snapshot_every: 0.0, seed: 1, threads: 1}
zip:
  - {numerics.lambda_over_d: [1.5, inf], run.duration: [40.0, 4000.0]}
