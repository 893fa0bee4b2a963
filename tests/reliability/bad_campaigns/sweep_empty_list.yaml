# expect: exit=2 contains="suspension.re_inf has an empty list"
name: rel_sweep_empty
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
sweep:
  suspension.re_inf: []
