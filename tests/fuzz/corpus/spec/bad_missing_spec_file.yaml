# expect: exit=2 contains="no_such_spec.yaml: cannot open the spec file"
# spec: no_such_spec.yaml
# The runner passes the path above (which does not exist) instead of this file.
