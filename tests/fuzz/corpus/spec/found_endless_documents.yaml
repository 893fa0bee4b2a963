# expect: exit=2 coctiosuspension:
, exit=2 coctiosuspension:
  solidsﬂfracpi  solidsﬂfractio1n: 0.3x
