# expect: exit=2 contains="missing required key 'name'"
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
