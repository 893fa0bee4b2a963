# expect: exit=2 contains="run.seed = '1.5': expected an integer"
run:
  seed: 1.5
