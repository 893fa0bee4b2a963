# expect: exit=2 contains="name 'bad name/x' may hold only A-Z a-z 0-9 _ . -"
name: "bad name/x"
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
