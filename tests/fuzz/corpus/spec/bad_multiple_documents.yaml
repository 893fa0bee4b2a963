#set run.duration=0.02
#set run.threads=1
# expect: exit=2 contains="document"
# args: --set run.duration=0.02 --set run.threads=1
suspension:
  re_inf: 1
---
suspension:
  re_inf: 2
