# Written by `campaign benchmark export resolved_parameter_study --name slurry_resolved_study --include-not-steady` on 2026-12-24T10:13:54Z; format: reports/benchmarks/README.md.
name: slurry_resolved_study
kind: resolved_simulation
description: "Particle-resolved simulations of this project: the 3 finished (done or not_steady) run(s) of campaign resolved_parameter_study, one entry per run and observable (a not-steady run's entries carry its flags)."
source: "slurry (this project), campaign resolved_parameter_study: campaign submit campaigns/resolved_parameter_study.yaml"
definition: "time average over the run's quasi-steady window (campaign statistics: error = standard error from the integrated autocorrelation time, n_eff = effective samples)"
entries:
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: us
    value: 0.18135143349079602
    error: 0.0009434906039831761
    n_eff: 19.827365723730104
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "superficial slip (1 - phi)|<u_x> - <u_px>|, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4, numerics.lambda_over_d: 1.5}
    observable: us_seen
    value: 0.13008953272795043
    error: 0.00023290105888728232
    n_eff: 29.59119704823339
    flags: "short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "slip seen at the particles: (1 - phi)|mean over particles of the liquid u_x at the particle - <u_px>| (resolved runs: the liquid coarse-grained onto cells of side ~d, the unresolved grid at d = Delta, and interpolated at each particle centre with the mapping kernel of half width lambda_over_d d), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: ux
    value: 0.3541645992119136
    error: 0.006773776739641337
    n_eff: 13.646667282116573
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation along gravity sqrt(<u_x^2> - <u_x>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uy
    value: 0.14597842424031618
    error: 0.003038027200467346
    n_eff: 11.068547891876444
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_y^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uz
    value: 0.1531176431992657
    error: 0.0030731059238822
    n_eff: 9.147593246770645
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_z^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uyz
    value: 0.1495480337197913
    error: 0.0026754750247202793
    n_eff: 9.386892246582988
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity (uy + uz) / 2, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upx
    value: 0.2631565613514398
    error: 0.006664708433110026
    n_eff: 13.225617859179948
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation along gravity sqrt(<u_px^2> - <u_px>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upy
    value: 0.11588530487235464
    error: 0.0033582212628356423
    n_eff: 11.084352985839402
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_py^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upz
    value: 0.124113304118577
    error: 0.0037198863864024447
    n_eff: 7.838830364260847
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_pz^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.3, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upyz
    value: 0.11999930449546604
    error: 0.0031041967622162043
    n_eff: 8.591565653343686
    flags: "not_steady,short_window"
    run: "11ce8ed099ca0919"
    spec: "runs/resolved_parameter_study/11ce8ed099ca0919/spec.yaml"
    spec_hash: "be388fd6aaa76168"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity (upy + upz) / 2, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: us
    value: 0.08601228975042828
    error: 0.00043375347101129176
    n_eff: 6.167978445924648
    flags: "not_steady,short_window"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "superficial slip (1 - phi)|<u_x> - <u_px>|, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4, numerics.lambda_over_d: 1.5}
    observable: us_seen
    value: 0.06729041446520105
    error: 0.00010269227793974189
    n_eff: 20.434074645732572
    flags: "short_window"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "slip seen at the particles: (1 - phi)|mean over particles of the liquid u_x at the particle - <u_px>| (resolved runs: the liquid coarse-grained onto cells of side ~d, the unresolved grid at d = Delta, and interpolated at each particle centre with the mapping kernel of half width lambda_over_d d), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: ux
    value: 0.19085897292062914
    error: 0.007058712694916907
    n_eff: 3.8928892441106973
    flags: "not_steady,short_window,err_mismatch"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation along gravity sqrt(<u_x^2> - <u_x>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uy
    value: 0.08833666332147724
    error: 0.0010298512638260407
    n_eff: 17.540605910390006
    flags: "not_steady,short_window"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_y^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uz
    value: 0.08630036965330427
    error: 0.0009740962673030768
    n_eff: 11.521766500425523
    flags: "not_steady,short_window"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_z^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uyz
    value: 0.08731851648739068
    error: 0.000826726143784137
    n_eff: 14.71959057791906
    flags: "not_steady,short_window"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity (uy + uz) / 2, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upx
    value: 0.11984639168986008
    error: 0.009125621457254445
    n_eff: 3.8783974274152406
    flags: "not_steady,short_window,err_mismatch"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation along gravity sqrt(<u_px^2> - <u_px>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upy
    value: 0.06339050043664325
    error: 0.0013800690996644959
    n_eff: 16.639365045035866
    flags: "not_steady,short_window"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_py^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upz
    value: 0.060054168143907356
    error: 0.0011470513953112178
    n_eff: 10.924518256448884
    flags: "not_steady,short_window"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_pz^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.4, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upyz
    value: 0.06172233429027518
    error: 0.0010735713394196048
    n_eff: 13.10278670670755
    flags: "not_steady,short_window"
    run: "631b2c9b6b11db3e"
    spec: "runs/resolved_parameter_study/631b2c9b6b11db3e/spec.yaml"
    spec_hash: "be2791d6aa98f19b"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity (upy + upz) / 2, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: us
    value: 0.0366422541909528
    error: 0.00017350173291060775
    n_eff: 4.711584577058412
    flags: "not_steady,short_window,err_mismatch"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "superficial slip (1 - phi)|<u_x> - <u_px>|, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4, numerics.lambda_over_d: 1.5}
    observable: us_seen
    value: 0.031612835823234195
    error: 4.8772629113737355e-05
    n_eff: 18.384270648384167
    flags: "not_steady,short_window"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "slip seen at the particles: (1 - phi)|mean over particles of the liquid u_x at the particle - <u_px>| (resolved runs: the liquid coarse-grained onto cells of side ~d, the unresolved grid at d = Delta, and interpolated at each particle centre with the mapping kernel of half width lambda_over_d d), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: ux
    value: 0.08755615488085658
    error: 0.0010814080954403987
    n_eff: 4.158882690204155
    flags: "not_steady,short_window,err_mismatch"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation along gravity sqrt(<u_x^2> - <u_x>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uy
    value: 0.04632738470534099
    error: 0.00045202342174794843
    n_eff: 5.9921557519913415
    flags: "not_steady,short_window"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_y^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uz
    value: 0.04600136262219404
    error: 0.00044167828769584776
    n_eff: 4.063871903870095
    flags: "not_steady,short_window,err_mismatch"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_z^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uyz
    value: 0.04616437366376743
    error: 0.0004569532017997588
    n_eff: 3.8082207904518763
    flags: "not_steady,short_window,err_mismatch"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "liquid velocity fluctuation across gravity (uy + uz) / 2, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upx
    value: 0.04114913733016608
    error: 0.0010324506834229325
    n_eff: 4.57175698079139
    flags: "not_steady,short_window,err_mismatch"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation along gravity sqrt(<u_px^2> - <u_px>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upy
    value: 0.025650284065856652
    error: 0.0008199058233688648
    n_eff: 4.250236246992704
    flags: "not_steady,short_window,err_mismatch"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_py^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upz
    value: 0.025642925928688835
    error: 0.0006160612593104622
    n_eff: 3.8550158299477104
    flags: "not_steady,short_window,err_mismatch"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_pz^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.5, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upyz
    value: 0.02564660499727266
    error: 0.0007192576994719766
    n_eff: 3.665525001229596
    flags: "not_steady,short_window,err_mismatch"
    run: "dcaf850d5171cf17"
    spec: "runs/resolved_parameter_study/dcaf850d5171cf17/spec.yaml"
    spec_hash: "be242fd6aa96153e"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_parameter_study.yaml"
    definition: "particle velocity fluctuation across gravity (upy + upz) / 2, / u_inf (dimensionless)"
