# expect: exit=2 contains="physics.contacts = '1': expected true or false"
physics:
  contacts: 1
