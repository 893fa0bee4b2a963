#set suspension.re_inf
# expect: exit=2 contains="--set 'suspension.re_inf': expected key.path=value"
# args: --set suspension.re_inf
run:
  duration: 0.1
