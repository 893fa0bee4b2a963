# expect: exit=2 contains="suspension.re_inf = 'fast': expected a number"
suspension:
  re_inf: fast
