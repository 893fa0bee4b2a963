# expect: exit=2 contains="zip list of suspension.re_inf has 3 values, suspension.solids_fraction has 2"
name: rel_zip_unequal
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
zip:
  - {suspension.solids_fraction: [0.3, 0.4], suspension.re_inf: [0.5, 1.0, 1.5]}
