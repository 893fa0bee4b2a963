# expect: exit=2 contains="run.threads = 1000000000: outside the allowed range [0, 1024]"
run:
  threads: 1000000000
