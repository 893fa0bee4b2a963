# expect: exit=2 contains="stray_comma.yaml:3:1: YAML syntax error: ',' outside a flow collection"
# yaml-cpp 0.7 never returned from LoadAll on this (found by tests/fuzz/fuzz_spec): slurry hung
,
