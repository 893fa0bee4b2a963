# expect: exit=2 contains="suspension.d_over_nx = 0.001: outside the allowed range [0.005, 1.0)"
suspension:
  d_over_nx: 0.001
