# expect: exit=2 contains="suspension.solids_fraction = 0.64: outside the allowed range (0.0, 0.55)"
# Random close packing.
suspension:
  solids_fraction: 0.64
