# expect: exit=2 contains="choose numerics.u_inf_lattice in [0.001, 0.00296]"
suspension:
  re_inf: 0.1
