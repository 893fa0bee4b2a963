#set suspension.re_inf=abc
# expect: exit=2 contains="--set: suspension.re_inf = 'abc': expected a number"
# args: --set suspension.re_inf=abc
run:
  duration: 0.1
