# expect: exit=2 contains="a key must be a plain name, not a map"
# A YAML complex key ("? key: value" makes the key itself a map) was an uncaught yaml-cpp
# conversion error found by fuzz_spec.
suspension:
  ? re_inf: 50
numerics:
  d_over_dx: 1
