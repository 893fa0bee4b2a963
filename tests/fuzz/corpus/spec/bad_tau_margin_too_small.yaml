# expect: exit=2 contains="below the stability floor numerics.min_tau_margin = 0.002: choose numerics.u_inf_lattice in [0.0444, 0.1] (now 0.001)"
# nu = u_inf d / Re_inf = 0.001 * 0.75 / 50: tau - 1/2 = 4.5e-5.
suspension:
  re_inf: 50
numerics:
  d_over_dx: 0.75
  u_inf_lattice: 0.001
