# expect: exit=2 contains="numerics.lambda_over_d = 'banana': expected a number or inf"
numerics:
  lambda_over_d: banana
