# expect: exit=2 contains="choose numerics.u_inf_lattice in [0.001, 0.00296]"
# expected: known_bug
# bug: the suggested window [6.67e-05, 0.00296] starts below the schema minimum of numerics.u_inf_lattice (0.001); following the advice (e.g. 0.0001) earns a second refusal. The window should be clipped to [0.001, 0.1].
suspension:
  re_inf: 0.1
