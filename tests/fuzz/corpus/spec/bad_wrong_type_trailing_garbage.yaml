# expect: exit=2 contains="suspension.solids_fraction = '0.3x'"
suspension:
  solids_fraction: 0.3x
