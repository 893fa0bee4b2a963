# expect: exit=2 contains="spec_is_a_scalar.yaml: a run spec must be a YAML map of keys"
hello
