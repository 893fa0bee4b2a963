name: paper_resolved
kind: resolved_simulation
description: "Particle-resolved lattice-Boltzmann simulation of the base case, d = 12 Delta (paper Sec. 3.1, Fig. 3; data first published in the paper's ref. [9])."
source: "Derksen, paper (this project's ../shared/paper), Sec. 3.1 and PHYSICS.md Sec. 9: 'Resolved base case (d = 12 Delta): us ~ 0.135 u_inf'"
observable: us
definition: "superficial slip us = (1 - phi)|<u_x> - <u_px>| / u_inf, time average over the quasi-steady state. A particle-resolved simulation measures this (not us_seen)."
entries:
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: us
    value: 0.135
    error: 0.005
    source: "paper Sec. 3.1 ('us ~ 0.135 u_inf'); error = read-off precision of the stated value (assumption, not given in the paper)"
