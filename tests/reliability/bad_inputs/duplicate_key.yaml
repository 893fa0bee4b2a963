# expect: exit=2 contains="duplicate"
# expected: known_bug
# args: --set run.duration=0.02 --set run.threads=1
# bug: a key given twice in one map is accepted silently and the last value wins (here re_inf = 2). Should be refused: "duplicate key suspension.re_inf (first at line 6)".
suspension:
  re_inf: 1
  re_inf: 2
