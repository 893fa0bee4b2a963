# expect: exit=2 contains="suspension.re_inf: expected a number value, got a null"
suspension:
  re_inf:
