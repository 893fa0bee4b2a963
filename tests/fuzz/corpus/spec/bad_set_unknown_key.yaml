#set suspension.solid_fraction=0.3
# expect: exit=2 contains="--set: unknown key 'suspension.solid_fraction'; did you mean 'suspension.solids_fraction'?"
# args: --set suspension.solid_fraction=0.3
run:
  duration: 0.1
