# expect: exit=2 contains="above numerics.max_lubrication_damping = 3"
# u_inf_lattice 0.02 (the former default) at Re_inf = 1, rho_s/rho = 2: the saturated lubrication damps too hard.
suspension:
  re_inf: 1
  density_ratio: 2
numerics:
  u_inf_lattice: 0.02
