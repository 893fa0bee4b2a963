# expect: exit=2 contains="unknown key 'suspension.solid_fraction'; did you mean 'suspension.solids_fraction'?"
suspension:
  solid_fraction: 0.3
