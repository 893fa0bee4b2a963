# expect: exit=2 contains="unknown run-spec key 'suspension.reinf' (did you mean 'suspension.re_inf'?)"
name: rel_exclude_unknown
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
sweep:
  suspension.re_inf: [1.0, 2.0]
exclude:
  - {suspension.reinf: 1.0}
