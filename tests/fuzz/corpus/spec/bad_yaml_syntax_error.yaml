# expect: exit=2 contains="yaml_syntax_error.yaml:5:9: YAML syntax error"
# An unclosed flow sequence: the message must give file:line:column.
suspension:
  solids_fraction: [0.3
  re_inf: 1.0
run: {duration: 1}
