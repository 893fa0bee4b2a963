# expect: exit=2 contains="must be a map of keys"
suspension: 5
