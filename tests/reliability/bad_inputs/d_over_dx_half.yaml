# expect: exit=2 contains="numerics.d_over_dx = 0.5: outside the allowed range [0.75, 24.0]"
numerics:
  d_over_dx: 0.5
