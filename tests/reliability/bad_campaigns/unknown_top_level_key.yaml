# expect: exit=2 contains="unknown campaign-spec key 'bogus'"
name: rel_unknown_top
bogus: 1
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
