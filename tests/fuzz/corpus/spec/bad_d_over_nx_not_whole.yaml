# expect: exit=2 contains="suspension.d_over_nx = 23.2558 cells: the box length nx must be an even whole number"
# nx = d_over_dx / d_over_nx = 1 / 0.043 = 23.26 cells.
suspension:
  d_over_nx: 0.043
