name: uniform_mapping_a3
kind: analytic
model: a3_uniform_mapping
description: "Analytic limit of uniform mapping (lambda -> inf): every particle sees the box-average liquid, so the force balance of eq. A2 divided by eq. A1 gives eq. A3, solved for us/u_inf with the run's own beta and Reynolds-number definition."
source: "paper Appendix A, eq. A3 (computed); PHYSICS.md Sec. 4: 0.1528 (interstitial Re) and 0.1558 (superficial Re) at phi 0.35, Re_inf 1.85, beta 2.65"
observable: us
definition: "us/u_inf = Re/Re_inf with Re/Re_inf = (1-phi)^(beta+2) (1 + 0.15 Re_inf^0.687)/(1 + 0.15 Re_eff^0.687), Re_eff = Re/(1-phi) (physics.drag.reynolds = interstitial) or Re (superficial). Exact for the unresolved model with uniform mapping; us = us_seen there."
applies: {numerics.lambda_over_d: inf}
rel_error: 0.0
