# expect: exit=2 contains="suspension.re_inf: expected a number value, got a map"
suspension:
  re_inf:
    value: 1
