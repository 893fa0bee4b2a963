# expect: exit=2 contains="until_error: not a relative error: 'lots'"
name: rel_until
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
until_error: lots
