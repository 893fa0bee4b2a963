# The paper's base case (Sec. 3.1) as a single run spec: d = Delta, lambda = 1.5 d.
# Every key is documented in schemas/run_spec.yaml (or: slurry keys).
scene: periodic_settling
suspension:
  solids_fraction: 0.35
  density_ratio: 4.0
  re_inf: 1.85
  d_over_nx: 0.041666666666666667   # d/nx = 1/24: 24 x 12 x 12 cells at d = Delta
numerics:
  d_over_dx: 1.0
  lambda_over_d: 1.5

physics:
  drag:
    beta: 2.65
    reynolds: interstitial
  contacts: true
  lubrication: true
  rotation: false
  momentum_remedy: liquid_impulse
run:
  duration: 100        # d/u_inf
  seed: 1
  sample_every: 0.1    # d/u_inf
  restart_every: 10    # d/u_inf
