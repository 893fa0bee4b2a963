name: rowe
kind: correlation
model: rowe
description: "Smooth Re-dependence of the Richardson-Zaki exponent, n = (4.7 + 0.41 Re^0.75)/(1 + 0.175 Re^0.75) (Rowe 1987; equivalent in range to Khan & Richardson 1989), us/u_inf = (1 - phi)^n."
source: "P.N. Rowe, Chem. Eng. Sci. 42 (1987) 2795-2796; A.R. Khan, J.F. Richardson, Chem. Eng. Commun. 78 (1989) 111-130"
observable: us
definition: "as richardson_zaki"
validity: {suspension.solids_fraction: [0.0, 0.55], suspension.re_inf: [0.0, 10000]}
rel_error: 0.1
