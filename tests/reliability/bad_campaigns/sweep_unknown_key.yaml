# expect: exit=2 contains="unknown run-spec key 'numerics.lamda_over_d' (did you mean 'numerics.lambda_over_d'?)"
name: rel_sweep_unknown
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
sweep:
  numerics.lamda_over_d: [1.0, 1.5]
