# expect: exit=2 contains="numerics.u_inf_lattice"
# expected: known_bug
# bug: re_inf 0.1 is inside the schema range but the solver refuses the run (u_inf_lattice 0.02 overloads the contacts; slurry info exits 2). campaign submit --dry-run exits 0, lists the run as 'new' with predicted cost '?' and an empty note, and creates runs/<name>/campaign.db. It should exit 2 naming the run, the swept value and slurry's message, and record nothing.
name: rel_solver_refuses
base:
  suspension: {d_over_nx: 0.083333333333333333}
  run: {duration: 1.0, threads: 1}
sweep:
  suspension.re_inf: [1.0, 0.1]
