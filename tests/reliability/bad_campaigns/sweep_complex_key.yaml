# expect: exit=2 contains="a key must be a plain name, not a list"
name: complex_key
base:
  run: {duration: 1.0, threads: 1}
sweep:
  ? [numerics.lambda_over_d]
  : [1, 2]
