# expect: exit=2 contains="numerics.d_over_dx = 3: physics.coupling: unresolved takes d/Delta in [0.75, 2]"
numerics:
  d_over_dx: 3
