# expect: exit=2 contains="suspension.density_ratio = 0.5: outside the allowed range (1.0, 100.0]"
suspension:
  density_ratio: 0.5
