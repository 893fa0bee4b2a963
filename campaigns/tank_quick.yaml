# The CI-sized agitated tank (issue 23, docs/tank.md): W = 64 cells, d = Delta (d/D = 1/25.6), the
# paper's Shields number 48, rho_s/rho 2.5 and solids fraction 0.138 (57,216 particles, a bed 16.1
# cells high packed at 0.5), Re scaled from the paper's 1440 to 844 so that the Archimedes number
# Re^2 (d/D)^2 / theta = 22.6 is the paper's (the particles' own Re_inf 1.09). 228,150 cells, 804
# steps per revolution at tip speed 0.1. Cost (2026-12-24, both cores shared with another campaign):
# 84 s per revolution on 2 threads. The manager records the power number and the bed's observables
# (suspended fraction, cloud and mean height, floor fraction) over revolutions; snapshots at 1 and 4
# revolutions draw the Fig. 8 slices (`campaign report tank_quick`).
name: tank_quick
description: "Stirred tank, W = 64 cells, d = Delta, paper's theta, Ar, phi; 4 revolutions (~6 min on 2 cores)."
base:
  scene: stirred_tank
  tank: {side_cells: 64, reynolds: 844, tip_speed_lattice: 0.1, smagorinsky: 0.1, solids_fraction: 0.138,
         d_over_D: 0.0390625, shields: 48, density_ratio: 2.5, bed_fraction: 0.5, snapshot_revolutions: [1, 4]}
  run: {duration: 4.0, sample_every: 0.05, restart_every: 0.5, seed: 1}
