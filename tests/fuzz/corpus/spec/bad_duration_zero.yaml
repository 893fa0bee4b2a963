# expect: exit=2 contains="run.duration = 0: outside the allowed range (0.0, 1.0e6]"
run:
  duration: 0
