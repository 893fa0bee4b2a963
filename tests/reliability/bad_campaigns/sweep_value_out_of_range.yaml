# expect: exit=2 contains="suspension.solids_fraction = '0.6' is outside (0, 0.55)"
name: rel_sweep_range
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
sweep:
  suspension.solids_fraction: [0.3, 0.6]
