# expect: exit=2 contains="yaml_syntax_error.yaml:8:1: YAML syntax error"
name: rel_syntax
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
sweep:
  suspension.re_inf: [1.0,
