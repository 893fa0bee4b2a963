suspension.solids_fraction: 0.3
numerics.lambda_over_d: 2
#set run.duration=3
#set numerics.lambda_over_d=inf
