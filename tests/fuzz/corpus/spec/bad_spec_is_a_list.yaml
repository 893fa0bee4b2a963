# expect: exit=2 contains="spec_is_a_list.yaml: a run spec must be a YAML map of keys"
- suspension.re_inf: 1
- run.duration: 1
