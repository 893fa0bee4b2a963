name: garside_al_dibouni
kind: correlation
model: garside_al_dibouni
description: "Garside & Al-Dibouni (1977): (us/u_inf - A)/(B - us/u_inf) = 0.06 Re_inf, A = eps^4.14, B = 0.8 eps^1.28 (eps <= 0.85) or eps^2.65 (eps > 0.85), eps = 1 - phi."
source: "J. Garside, M.R. Al-Dibouni, Ind. Eng. Chem. Process Des. Dev. 16 (1977) 206-214"
observable: us
definition: "as richardson_zaki"
validity: {suspension.solids_fraction: [0.04, 0.6], suspension.re_inf: [0.001, 30000]}
rel_error: 0.1
