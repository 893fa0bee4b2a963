# expect: exit=2 contains="numerics.u_inf_lattice"
name: rel_solver_refuses
base:
  suspension: {d_over_nx: 0.083333333333333333}
  numerics: {u_inf_lattice: 0.02}   # explicit (auto would pick one that runs): refused at Re_inf 0.1
  run: {duration: 1.0, threads: 1}
sweep:
  suspension.re_inf: [1.0, 0.1]
