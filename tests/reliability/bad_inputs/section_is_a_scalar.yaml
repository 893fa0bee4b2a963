# expect: exit=2 contains="suspension: expected a map"
# expected: known_bug
# bug: the message is "unknown key 'suspension'; did you mean 'run.duration'?": suspension is a valid section, and run.duration is not close. Should say that suspension must be a map of keys (suspension.solids_fraction, ...).
suspension: 5
