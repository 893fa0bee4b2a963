# expect: exit=2 contains="suspension.solids_fraction = 0: outside the allowed range (0.0, 0.55)"
suspension:
  solids_fraction: 0
