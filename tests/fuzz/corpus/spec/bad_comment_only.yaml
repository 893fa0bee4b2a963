#set run.duration=0.02
#set run.threads=1
# expect: exit=0 contains="box 24x12x12 cells" info_contains="\"cells\": [24, 12, 12]"
# args: --set run.duration=0.02 --set run.threads=1
# A spec with nothing but comments is valid: every key takes its schema default (the base case).
