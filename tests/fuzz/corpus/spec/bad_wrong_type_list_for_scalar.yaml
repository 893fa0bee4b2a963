# expect: exit=2 contains="suspension.re_inf: expected a number value, got a list"
suspension:
  re_inf: [1, 2]
