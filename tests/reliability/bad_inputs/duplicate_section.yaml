# expect: exit=2 contains="duplicate"
# expected: known_bug
# args: --set run.duration=0.02 --set run.threads=1
# bug: the section suspension: appears twice; the two maps are merged silently (re_inf = 1 and solids_fraction = 0.3 both apply). YAML forbids duplicate keys; should be refused: "duplicate key suspension (first at line 5)".
suspension:
  re_inf: 1
suspension:
  solids_fraction: 0.3
