# expect: exit=2 contains="above numerics.max_lubrication_damping = 3"
suspension:
  re_inf: 1
  density_ratio: 2
