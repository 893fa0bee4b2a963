scene: periodic_settling
suspension: {solids_fraction: 0.2, density_ratio: 2.5, re_inf: 0.5, d_over_nx: 0.0625}
numerics: {d_over_dx: 1.0, lambda_over_d: inf, u_inf_lattice: 0.01}
physics:
  drag: {reynolds: superficial, beta: 2.65}
  contacts: true
  lubrication: false
  rotation: true
  momentum_remedy: none
run: {duration: 1.5, seed: 7, threads: 2}
