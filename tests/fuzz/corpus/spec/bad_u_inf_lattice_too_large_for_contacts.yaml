# expect: exit=2 contains="above numerics.max_weight_overlap = 0.05 d"
# Default u_inf_lattice 0.02 at Re_inf = 0.1: soft contacts would let particles sink into each other.
suspension:
  re_inf: 0.1
