# expect: exit=2 contains="suspension.re_inf = 'fast' is not a number"
name: rel_base_type
base:
  suspension: {re_inf: fast}
