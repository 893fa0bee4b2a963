#set run.duration=0.02
#set run.threads=1
# expect: exit=2 contains="duplicate"
# args: --set run.duration=0.02 --set run.threads=1
suspension:
  re_inf: 1
  re_inf: 2
