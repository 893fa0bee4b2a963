# expect: exit=2 contains="choose numerics.u_inf_lattice in [0.001, 0.00296]"
suspension:
  re_inf: 0.1
numerics:
  u_inf_lattice: 0.02   # explicit: auto would pick 0.00296
