# expect: exit=2 contains="above numerics.max_weight_overlap = 0.05 d"
# u_inf_lattice 0.02 (the former default) at Re_inf = 0.1: soft contacts would let particles sink into each other.
suspension:
  re_inf: 0.1
numerics:
  u_inf_lattice: 0.02
