# expect: exit=2 contains="suspension.re_inf = 0: outside the allowed range (0.0, 50.0]"
suspension:
  re_inf: 0
