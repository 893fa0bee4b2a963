# expect: exit=2 contains="numerics.u_inf_lattice"
name: rel_solver_refuses
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
sweep:
  suspension.re_inf: [1.0, 0.1]
