# expect: exit=2 contains="suspension.re_inf = '.nan'"
suspension:
  re_inf: .nan
