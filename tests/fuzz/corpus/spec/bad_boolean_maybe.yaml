# expect: exit=2 contains="physics.contacts = 'maybe': expected true or false"
physics:
  contacts: maybe
