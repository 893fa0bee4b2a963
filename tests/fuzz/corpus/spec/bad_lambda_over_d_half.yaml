# expect: exit=2 contains="numerics.lambda_over_d = 0.5: outside the allowed range [1.0, 3.0]"
numerics:
  lambda_over_d: 0.5
