# expect: exit=2 contains="document"
# expected: known_bug
# args: --set run.duration=0.02 --set run.threads=1
# bug: a second YAML document (after ---) is ignored silently; the run uses re_inf = 1. Should be refused: "a run spec must be a single YAML document".
suspension:
  re_inf: 1
---
suspension:
  re_inf: 2
