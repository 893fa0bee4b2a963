# expect: exit=2 contains="duplicate"
# expected: known_bug
# args: --set run.duration=0.02 --set run.threads=1
# bug: suspension.re_inf is set both as a dotted key and in a nested map; accepted silently, the later one wins. Should be refused (same key path twice).
suspension.re_inf: 1
suspension:
  re_inf: 2
