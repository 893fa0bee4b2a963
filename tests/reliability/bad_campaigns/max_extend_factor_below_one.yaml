# expect: exit=2 contains="max_extend_factor must be >= 1"
name: rel_mef
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
max_extend_factor: -3
