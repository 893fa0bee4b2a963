# expect: exit=2 contains="did you mean 'suspension"
Suspension:
  re_inf: 1
