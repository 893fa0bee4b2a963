# The paper's tank (Sec. 3.3, Figs. 7-8; PHYSICS.md Sec. 10) at d = Delta: W = 110 cells (D = 44,
# d/D = 0.0229), Re 1440, Shields number 48, rho_s/rho 2.5, solids fraction 0.138 (about 290,000
# particles), tip speed 0.1 (1382 steps per revolution), Smagorinsky C = 0.1. 1.13 M cells. Fig. 8's
# snapshots at 1, 4, 16 and 40 revolutions. Cost: see docs/tank.md ("Cost"); 40 revolutions take
# longer than a 3-hour session on 2 cores, so the manager resumes it from its restart files
# (`campaign submit` again) for as many sessions as it needs.
name: tank_paper
description: "The paper's stirred tank at d = Delta: W = 110 cells, ~290,000 particles, 40 revolutions."
base:
  scene: stirred_tank
  tank: {side_cells: 110, reynolds: 1440, tip_speed_lattice: 0.1, smagorinsky: 0.1, solids_fraction: 0.138,
         d_over_D: 0.0229, shields: 48, density_ratio: 2.5, bed_fraction: 0.5, snapshot_revolutions: [1, 4, 16, 40]}
  run: {duration: 40.0, sample_every: 0.05, restart_every: 0.25, seed: 1}
