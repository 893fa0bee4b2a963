# expect: exit=2 contains="suspension.density_ratio = 1.0: outside the allowed range (1.0, 100.0]"
suspension:
  density_ratio: 1.0
