# expect: exit=2 contains="did you mean 'numerics.lambda_over_d'?"
numerics.lamda_over_d: 1.5
