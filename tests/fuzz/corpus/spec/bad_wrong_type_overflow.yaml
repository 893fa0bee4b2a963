# expect: exit=2 contains="suspension.re_inf = '1e400'"
suspension:
  re_inf: 1e400
