# Run-spec schema: the single source of truth for every key a run spec may hold.
# Read by the solver (embedded at build time, see solver/io/spec.cpp) and by the
# campaign manager (pipeline/). Each entry: type (number|integer|boolean|string|
# number_or_inf|enum), default, the allowed range (min/max, inclusive unless
# *_exclusive), the unit, whether it changes physics (physics: false keys stay
# out of a run's identity hash), optionally the one scene it belongs to (scene:
# a key of another scene than the run's stays out of its identity hash too, so a
# new scene's keys leave the other scenes' run ids as they were) and a one-line
# description.
version: 1
keys:
  scene:
    type: enum
    values: [periodic_settling, stirred_tank]
    default: periodic_settling
    unit: "-"
    doc: "Scene to build. periodic_settling: fully periodic box nx = 2 ny = 2 nz, gravity along -x (paper Sec. 2.1). stirred_tank: the agitated tank of Sec. 3.3 (walls, pitched-blade impeller, Smagorinsky, and with tank.solids_fraction > 0 particles eroding a bed; keys tank.*; run.duration, run.sample_every and run.restart_every in revolutions; docs/tank.md); the suspension.* keys do not apply to it, the particles use numerics.lambda_over_d and the physics.* keys of contacts, lubrication and drag; campaigns record its power number and bed observables."
  tank.side_cells:
    type: integer
    default: 64
    min: 16
    max: 512
    unit: "Delta"
    scene: stirred_tank
    doc: "Tank side W in cells (liquid height 0.83 W, impeller diameter D = 0.4 W, its centre W/3 above the bottom). The paper's tank at d = Delta is 110."
  tank.reynolds:
    type: number
    default: 1440.0
    min_exclusive: 0.0
    max: 1.0e6
    unit: "-"
    scene: stirred_tank
    doc: "Impeller Reynolds number n D^2 / nu (paper: 1440). Without the Smagorinsky model pi Re / D may not exceed 50 (measured stability limit, docs/tank.md)."
  tank.tip_speed_lattice:
    type: number
    default: 0.1
    min_exclusive: 0.0
    max: 0.15
    unit: "Delta/Delta_t"
    scene: stirred_tank
    doc: "Impeller tip speed pi n D in lattice units: the speed/accuracy knob (steps per revolution pi D / v_tip). The liquid reaches ~1.55 v_tip at the blade tips, hence the limit 0.15."
  tank.smagorinsky:
    type: number
    default: 0.1
    min: 0.0
    max: 1.0
    unit: "-"
    scene: stirred_tank
    doc: "Smagorinsky constant C (nu_t = (C Delta)^2 |S|, Hou et al. 1996); 0: no sub-grid model (stable only at pi Re / D <= 50)."
  tank.solids_fraction:
    type: number
    default: 0.0
    min: 0.0
    max: 0.25
    unit: "-"
    scene: stirred_tank
    doc: "Overall solids fraction N pi d^3 / (6 W^2 H) (paper: 0.138); 0: the liquid alone. The particles start as a bed on the floor (tank.bed_fraction) and use numerics.lambda_over_d, physics.contact_time_steps, physics.max_solids_fraction_cell, physics.contacts, physics.lubrication and physics.drag.* as the periodic box does."
  tank.shields:
    type: number
    default: 48.0
    min_exclusive: 0.0
    max: 1.0e4
    unit: "-"
    scene: stirred_tank
    doc: "Shields number rho n^2 D^2 / (g d (rho_s - rho)) (paper: 48); fixes gravity g in lattice units."
  tank.d_over_D:
    type: number
    default: 0.0229
    min_exclusive: 0.0
    max: 0.1
    unit: "-"
    scene: stirred_tank
    doc: "Particle diameter over the impeller diameter (paper: 0.0229, d = Delta at W = 110). d = d_over_D x 0.4 W must lie in [0.75, 2] cells; a smaller tank keeps the Archimedes number Re^2 (d/D)^2 / theta by scaling tank.reynolds with 1/d_over_D."
  tank.density_ratio:
    type: number
    default: 2.5
    min_exclusive: 1.0
    max: 20.0
    unit: "-"
    scene: stirred_tank
    doc: "Particle to liquid density ratio rho_s / rho (paper: 2.5)."
  tank.snapshot_revolutions:
    type: number_list
    default: []
    min_exclusive: 0.0
    max: 1.0e5
    unit: "revolutions"
    physics: false
    scene: stirred_tank
    doc: "Revolutions after which the tank writes a snapshot (snapshots/snap_<step>.h5 and the XDMF index fields.xdmf: liquid velocity / v_tip, solids fraction, particles in units of d with velocities / v_tip), increasing; [1, 4, 16, 40] gives the paper's Fig. 8; each must lie within run.duration. [] (default): none. Not part of a run's identity. run.snapshot_every does not apply to the tank."
  tank.bed_fraction:
    type: number
    default: 0.5
    min: 0.3
    max: 0.55
    unit: "-"
    scene: stirred_tank
    doc: "Solids fraction of the initial bed, a seeded random packing against the floor (run.seed); the packing's box (W - d)^2 x (h - d) holds the centres d/2 off the walls, so the bed's top is h = N V_p / (bed_fraction (W - d)^2) + d, and h + d/2 must stay below the blades. A particle whose centre is more than d/2 above h (clear of the initial bed) counts as suspended."
  suspension.solids_fraction:
    type: number
    default: 0.35
    min_exclusive: 0.0
    max_exclusive: 0.55
    unit: "-"
    doc: "Overall solids volume fraction phi. Upper limit: the packing builder reaches 0.5 reliably; random close packing is ~0.64."
  suspension.density_ratio:
    type: number
    default: 4.0
    min_exclusive: 1.0
    max: 100.0
    unit: "-"
    doc: "rho_s / rho; must exceed 1 for a settling scene."
  suspension.re_inf:
    type: number
    default: 1.85
    min_exclusive: 0.0
    max: 50.0
    unit: "-"
    doc: "Single-particle settling Reynolds number u_inf d / nu (eq. A1 defines u_inf)."
  suspension.d_over_nx:
    type: number
    default: 0.0416666666666666667
    min: 0.005
    max_exclusive: 1.0
    unit: "-"
    doc: "Particle diameter over box length nx. nx = d_over_dx / d_over_nx must be a whole number of cells (even in the default box, ny = nz = nx/2; suspension.box_shape sets the other sides). Above ~0.25 the box holds a few spheres only: a periodic array (e.g. 0.62 in a cube: one sphere at phi = 0.125)."
  suspension.box_shape:
    type: number_triple
    default: [2, 1, 1]
    min_exclusive: 0.0
    max: 64.0
    unit: "-"
    doc: "The box's proportions [lx, ly, lz] (x along gravity). suspension.d_over_nx fixes the size (nx = d_over_dx / d_over_nx cells), ny = nx ly/lx and nz = nx lz/lx must be whole even numbers of cells; the particle count follows from phi. [2, 1, 1] is the paper's box, [1, 1, 1] a cube (one sphere in a cube is a simple-cubic array)."
  physics.coupling:
    type: enum
    values: [unresolved, resolved]
    default: unresolved
    unit: "-"
    doc: "unresolved: the paper's method, spheres of 0.75-2 cells coupled through the mapping kernel. resolved: spheres of 8-24 cells resolved on the same lattice by a direct-forcing immersed boundary (docs/method.md 'Resolved coupling'); physics.drag.*, physics.mass_remedy and physics.max_solids_fraction_cell do not apply there (slurry info lists them under ignored_keys), numerics.lambda_over_d only sets the filter of us_seen, lubrication acts below the grid scale only."
  numerics.d_over_dx:
    type: number
    default: 1.0
    min: 0.75
    max: 24.0
    unit: "-"
    doc: "Particle diameter over grid spacing d/Delta. physics.coupling: unresolved takes 0.75-2 (the method's range, paper Sec. 2.3), resolved takes 8-24 (any real value); other values are refused with the range of the mode."
  numerics.lambda_over_d:
    type: number_or_inf
    default: 1.5
    min: 1.0
    max: 3.0
    unit: "-"
    doc: "Mapping-kernel half width over diameter (eq. 9); 'inf' selects uniform mapping (Appendix A). With physics.coupling: resolved the spheres are not mapped; the key sets the kernel with which us_seen interpolates the liquid coarse-grained onto cells of side ~d (the unresolved grid at d = Delta), so that us_seen compares with the unresolved runs' at the same lambda_over_d."
  numerics.u_inf_lattice:
    type: number_or_auto
    default: auto
    min: 0.001
    max: 0.1
    unit: "Delta/Delta_t"
    doc: "u_inf in lattice units: the speed/accuracy (Mach-number) knob. Smaller is more accurate (overlap, compressibility) and costs more steps per d/u_inf. auto: the largest value, capped at 0.05, that meets every stability limit below and numerics.overlap_target (slurry info prints the value and the limit that chose it, u_inf_lattice_limit). An explicit value outside the stable window is refused with the window."
  numerics.overlap_target:
    type: number
    default: 0.01
    min: 0.001
    max: 0.2
    unit: "d"
    doc: "The largest contact overlap that numerics.u_inf_lattice: auto aims for (the paper's figure is below 1e-2 d). Estimated as 2.0 x the overlap under one particle's net weight plus 0.39 u_inf t_c / (pi d) (a collision at 0.39 u_inf), fitted to the base case's peak overlap over 150 d/u_inf at u_inf_lattice 0.02 and 0.0086 (solver/scenes/lattice_units.cpp); slurry info prints the estimate (expected_peak_overlap_d), the time series the measured max_overlap_d. A larger target trades overlap for fewer steps."
  numerics.trt_magic:
    type: number
    default: 0.1875
    min: 0.01
    max: 1.0
    unit: "-"
    doc: "TRT magic parameter Lambda = (tau+ - 1/2)(tau- - 1/2); 3/16 places walls exactly, 1/4 is the most stable."
  numerics.min_tau_margin:
    type: number
    default: 0.002
    min: 0.0
    max: 0.5
    unit: "-"
    doc: "Smallest tau - 1/2 accepted (stability floor, measured in tests/test_stability.cpp). Runs below it are refused."
  numerics.max_weight_overlap:
    type: number
    default: 0.05
    min: 0.0001
    max: 0.5
    unit: "d"
    doc: "Largest accepted contact overlap under one particle's net weight, (1 - phi)(rho_s - rho)/rho_s g t_c^2 / (pi^2 d) (PHYSICS.md Sec. 6). It grows as u_inf_lattice^2 / Re_inf; runs above it are refused (soft contacts let particles interpenetrate and the run diverges)."
  numerics.max_lubrication_damping:
    type: number
    default: 3.0
    min: 0.01
    max: 100.0
    unit: "-"
    doc: "Largest accepted saturated lubrication damping per time step, 2 c_sat Delta_t / m = 405 nu Delta_t rho / (rho_s d^2). Measured (tests/validation_stability.cpp): 2.5 runs clean at Re_inf = 0.1; 5 lets loaded contacts sink to 0.1-0.8 d and the run diverges. It grows as u_inf_lattice / Re_inf; runs above it are refused."
  numerics.speed_guard:
    type: number
    default: 0.25
    min: 0.01
    max: 0.5
    unit: "Delta/Delta_t"
    doc: "A run whose maximum liquid or particle speed exceeds this (lattice units) stops as diverged (exit 3)."
  physics.drag.beta:
    type: number
    default: 2.65
    min: 0.0
    max: 10.0
    unit: "-"
    doc: "Hindrance exponent beta of eq. 8 (Richardson-Zaki N - 2)."
  physics.drag.reynolds:
    type: enum
    values: [interstitial, superficial]
    default: interstitial
    unit: "-"
    doc: "Reynolds number in eq. 8: interstitial = |u - u_p| d/nu (matches the paper's 0.153), superficial = (1 - phi)|u - u_p| d/nu (the paper's text). See PHYSICS.md Sec. 4."
  physics.drag.velocity:
    type: enum
    values: [interpolated, undisturbed]
    default: interpolated
    unit: "-"
    doc: "Liquid velocity and solids fraction eq. 8 sees (PHYSICS.md Sec. 13, docs/method.md 'Undisturbed velocity'): interpolated = the kernel's interpolation at the particle (the paper; the default, so existing results stay), which the particle's own spread force has dragged along and which holds its own mapped volume (a lone sphere settles at 1.08-1.28 u_inf at Re_inf 1.85, up to 1.59 at 0.1); undisturbed = the particle's own part removed: its self-induced velocity (the lattice's measured response alpha F/(mu d), Oseen-reduced, screened by the neighbours), solved implicitly with the drag, and its own mapped volume (a lone sphere within 2% of u_inf times the box factor at Re_inf 1.85 and 3% at 0.1 and 10, for d/Delta 0.75-2 and lambda/d 1-3). Logged as self_correction. No effect with uniform mapping."
  physics.contacts:
    type: boolean
    default: true
    unit: "-"
    doc: "Soft-sphere contacts, k = pi^2 m / t_c^2 (Sec. 2.5)."
  physics.contact_time_steps:
    type: number
    default: 10.0
    min: 4.0
    max: 1000.0
    unit: "Delta_t"
    doc: "Collision time t_c in time steps (paper: 10)."
  physics.lubrication:
    type: boolean
    default: true
    unit: "-"
    doc: "Radial lubrication for s < d/10, saturated below s = d/100 (Sec. 2.5), integrated implicitly for all pairs together. With physics.coupling: resolved, only the part the lattice does not resolve: the same law minus its value at the gap of one grid spacing, for s < Delta."
  physics.rotation:
    type: boolean
    default: false
    unit: "-"
    doc: "Particle rotation driven by the torque pi rho nu d^3 (omega/2 - omega_p) (Sec. 2.5). Has no effect on the dynamics; allocates a vorticity field when on."
  physics.momentum_remedy:
    type: enum
    values: [liquid_impulse, none]
    default: liquid_impulse
    unit: "-"
    doc: "Remedy for the momentum drift of local mapping (PHYSICS.md Sec. 5): liquid_impulse adds to the liquid body force whatever keeps the box's total momentum at zero; none leaves the drift. The time series' momentum_correction_x is the impulse applied in the row's steps."
  physics.mass_remedy:
    type: enum
    values: [uniform_density, none]
    default: uniform_density
    unit: "-"
    doc: "Remedy for the liquid-mass drift of local mapping (the discrete mass source of eqs. 3-4 does not match the lattice's link-wise flux: sum phi_c rho drifts by +0.5-2.5% over 150 d/u_inf at the base case): uniform_density adds to every cell, at rest, the relative density that brings the liquid mass back to its initial value, every step (logged as mass_correction); none leaves the drift. No effect with uniform mapping (no mass source). The stirred tank with particles applies it too (its drift is ~1e-4 per revolution; the liquid alone has no mass source)."
  physics.max_solids_fraction_cell:
    type: number
    default: 0.9
    min: 0.5
    max: 0.99
    unit: "-"
    doc: "Mapped solids fraction per cell is clipped at this value (counted in the time series as clipped_cells)."
  run.duration:
    type: number
    default: 50.0
    min_exclusive: 0.0
    max: 1.0e6
    unit: "d/u_inf"
    doc: "Simulated time (scene stirred_tank: revolutions)."
  run.seed:
    type: integer
    default: 1
    min: 0
    max: 4294967295
    unit: "-"
    doc: "Seed of the initial packing."
  run.sample_every:
    type: number
    default: 0.1
    min_exclusive: 0.0
    max: 1000.0
    unit: "d/u_inf"
    doc: "Interval between time-series rows."
  run.restart_every:
    type: number
    default: 10.0
    min_exclusive: 0.0
    max: 1.0e6
    unit: "d/u_inf"
    physics: false
    doc: "Interval between restart files (the last 3 are kept)."
  run.snapshot_every:
    type: number
    default: 0.0
    min: 0.0
    max: 1.0e6
    unit: "d/u_inf"
    physics: false
    doc: "Interval between HDF5 field snapshots with an XDMF index (0 = none)."
  run.threads:
    type: integer
    default: 0
    min: 0
    max: 1024
    unit: "-"
    physics: false
    doc: "OpenMP threads (0 = OMP_NUM_THREADS or all cores; in a campaign, the CPUs over --jobs). Every sum that feeds back into the dynamics has a fixed order, so the results are the same bytes for any count (tested for 1 and 2). The campaign dry run predicts a run's core-seconds for its count (docs/campaigns.md, Cost model)."
  run.progress_every:
    type: number
    default: 2.0
    min: 0.0
    max: 3600.0
    unit: "s"
    physics: false
    doc: "Wall-clock interval of progress lines on stderr and of progress.json updates."
