# Written by `campaign benchmark export resolved_base_case_d8 --name slurry_resolved_d8` on 2026-12-24T00:10:59Z; format: reports/benchmarks/README.md.
# Edited 2026-12-24: its us_seen entry (the liquid averaged over a cube of side d around each centre, the definition of 2026-12-23) is removed; resolved runs now write us_seen through the mapping kernel of their lambda_over_d (docs/method.md 'Resolved coupling'), which this run predates.
name: slurry_resolved_d8
kind: resolved_simulation
description: "Particle-resolved simulations of this project: the 1 done run(s) of campaign resolved_base_case_d8, one entry per run and observable."
source: "slurry (this project), campaign resolved_base_case_d8: campaign submit campaigns/resolved_base_case_d8.yaml"
definition: "time average over the run's quasi-steady window (campaign statistics: error = standard error from the integrated autocorrelation time, n_eff = effective samples)"
entries:
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: us
    value: 0.12682665889662303
    error: 0.0002903782742925125
    n_eff: 25.4692048155633
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "superficial slip (1 - phi)|<u_x> - <u_px>|, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: ux
    value: 0.2636263537266415
    error: 0.00209490407617909
    n_eff: 21.00504770619124
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "liquid velocity fluctuation along gravity sqrt(<u_x^2> - <u_x>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uy
    value: 0.12086023119505929
    error: 0.0011114250303696429
    n_eff: 18.468556681883037
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_y^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uz
    value: 0.10899968172326474
    error: 0.0009083967675769516
    n_eff: 16.443002840042624
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "liquid velocity fluctuation across gravity sqrt(<u_z^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: uyz
    value: 0.11492995645916194
    error: 0.0005635149816615233
    n_eff: 21.275143518979032
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "liquid velocity fluctuation across gravity (uy + uz) / 2, / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upx
    value: 0.1811062558028143
    error: 0.0024986396762621647
    n_eff: 17.6359593901251
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "particle velocity fluctuation along gravity sqrt(<u_px^2> - <u_px>^2), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upy
    value: 0.09354313137303943
    error: 0.0012031652668411418
    n_eff: 21.859614456125087
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_py^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upz
    value: 0.07951073726779866
    error: 0.0011820197763223756
    n_eff: 16.254809823729264
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "particle velocity fluctuation across gravity sqrt(<u_pz^2>), / u_inf (dimensionless)"
  - match: {suspension.solids_fraction: 0.35, suspension.re_inf: 1.85, suspension.density_ratio: 4}
    observable: upyz
    value: 0.086526934320419
    error: 0.0008091507398218995
    n_eff: 17.537444266080715
    run: "1fc3a57be25bacdf"
    spec: "runs/resolved_base_case_d8/1fc3a57be25bacdf/spec.yaml"
    spec_hash: "a5fb1221ea8ba246"
    solver_version: "slurry 0.1.0"
    command: "campaign submit campaigns/resolved_base_case_d8.yaml"
    definition: "particle velocity fluctuation across gravity (upy + upz) / 2, / u_inf (dimensionless)"
