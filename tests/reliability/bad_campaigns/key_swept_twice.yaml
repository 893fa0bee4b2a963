# expect: exit=2 contains="key 'suspension.re_inf' is swept twice"
name: rel_swept_twice
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
sweep:
  suspension.re_inf: [1.0, 2.0]
zip:
  - {suspension.re_inf: [1.0, 2.0], suspension.density_ratio: [2.0, 3.0]}
