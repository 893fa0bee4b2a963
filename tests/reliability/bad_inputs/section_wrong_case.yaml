# expect: exit=2 contains="did you mean 'suspension"
# expected: known_bug
# bug: the message is "unknown key 'Suspension'; did you mean 'run.duration'?": the closest valid name is the section suspension (keys suspension.*).
Suspension:
  re_inf: 1
