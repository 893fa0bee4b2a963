# 12x6x6 cells; the reliability suite's fault-injection spec
suspension:
  d_over_nx: 0.083333333333333333
run:
  duration: 6
  restart_every: 0.5
  sample_every: 0.1
  threads: 1
  progress_every: 1000
