# Written by `campaign benchmark export resolved_base_case --name slurry_resolved_d12` on 2026-12-24T05:17:31Z; format: reports/benchmarks/README.md.
name: slurry_resolved_d12
kind: resolved_simulation
description: "Particle-resolved simulations of this project: the 1 done run(s) of campaign resolved_base_case, one entry per run and observable."
source: "slurry (this project), campaign resolved_base_case: campaign submit campaigns/resolved_base_case.yaml"
definition: "time average over the run's quasi-steady window (campaign statistics: error = standard error from the integrated autocorrelation time, n_eff = effective samples)"
entries:
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: us
    value: 0.1378970103485678
    error: 0.0001828318406014937
    n_eff: 50.92608660254141
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "superficial slip (1 - phi)|<u_x> - <u_px>|, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4, numerics.lambda_over_d: 1.5}
    observable: us_seen
    value: 0.10368028720992663
    error: 0.0001917821875764031
    n_eff: 20.62826924058942
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "slip seen at the particles: (1 - phi)|mean over particles of the liquid u_x at the particle - <u_px>| (resolved runs: the liquid coarse-grained onto cells of side ~d, the unresolved grid at d = Delta, and interpolated at each particle centre with the mapping kernel of half width lambda_over_d d), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: ux
    value: 0.2822082183635575
    error: 0.0016874981538243688
    n_eff: 15.994646398599459
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "liquid velocity fluctuation along gravity sqrt(<u_x^2> - <u_x>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uy
    value: 0.12507528266562287
    error: 0.0016699799548084574
    n_eff: 14.972668698707222
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_y^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uz
    value: 0.12136236249033946
    error: 0.0013122381784089684
    n_eff: 13.494995049241636
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_z^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uyz
    value: 0.12321882257798131
    error: 0.0012850373038435542
    n_eff: 14.126856814712577
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "liquid velocity fluctuation across gravity (uy + uz) / 2, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upx
    value: 0.20023906991845414
    error: 0.001980197654064215
    n_eff: 16.18213150111928
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "particle velocity fluctuation along gravity sqrt(<u_px^2> - <u_px>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upy
    value: 0.09615254149626265
    error: 0.0022049165462727917
    n_eff: 13.171080769196045
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_py^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upz
    value: 0.09300149795905399
    error: 0.0016415709536525388
    n_eff: 13.44661376755506
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_pz^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upyz
    value: 0.0945770197276583
    error: 0.0016447650937266188
    n_eff: 13.777147287966406
    run: "6f8a56c7c09bb9b1"
    spec: "runs/resolved_base_case/6f8a56c7c09bb9b1/spec.yaml"
    spec_hash: "ee7366c18eb5cf00"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case.yaml"
    definition: "particle velocity fluctuation across gravity (upy + upz) / 2, / u_inf (dimensionless)"
