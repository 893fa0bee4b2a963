#set suspension.solids_fraction=0.7
# expect: exit=2 contains="--set: suspension.solids_fraction = 0.7: outside the allowed range (0.0, 0.55)"
# args: --set suspension.solids_fraction=0.7
run:
  duration: 0.1
