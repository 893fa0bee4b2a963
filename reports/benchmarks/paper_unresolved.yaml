name: paper_unresolved
kind: unresolved_simulation
description: "The paper's own unresolved (point-particle, kernel-mapped) results, for regression of this implementation against the published method (not a physical reference)."
source: "paper Sec. 3.1, Fig. 4 and Appendix A; PHYSICS.md Sec. 9"
observable: us
definition: "superficial slip us/u_inf as reported for the paper's unresolved simulations (PHYSICS.md Sec. 9); for uniform mapping us = us_seen."
entries:
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4, numerics.lambda_over_d: 1.5}
    value: 0.15
    error: 0.01
    source: "paper Fig. 4: 'us ~ 0.15 u_inf for d = 2, 1, 0.75 Delta' (read off, +-0.01 assumed)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4, numerics.lambda_over_d: inf}
    value: 0.153
    error: 0.002
    source: "paper Appendix A: '0.153 which also was the result of a (unresolved) simulation with lambda -> inf'"
