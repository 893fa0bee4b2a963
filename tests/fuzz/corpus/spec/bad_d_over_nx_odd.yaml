# expect: exit=2 contains="suspension.d_over_nx = 25 cells: the box length nx must be an even whole number"
# nx = 1 / 0.04 = 25 cells: whole but odd (ny = nz = nx/2).
suspension:
  d_over_nx: 0.04
