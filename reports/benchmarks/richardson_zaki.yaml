name: richardson_zaki
kind: correlation
model: richardson_zaki
description: "Richardson & Zaki (1954) hindered settling, us/u_inf = (1 - phi)^n, with the original piecewise n(Re_inf) for d/D -> 0: 4.65 (Re < 0.2), 4.35 Re^-0.03 (0.2-1), 4.45 Re^-0.1 (1-500), 2.39 (> 500)."
source: "J.F. Richardson, W.N. Zaki, Trans. Inst. Chem. Eng. 32 (1954) 35-53; piecewise n as tabulated e.g. in Di Felice, Chem. Eng. Sci. 50 (1995) 1213"
observable: us
definition: "settling velocity of a homogeneous suspension relative to the zero-volume-flux frame over u_inf, equal to the superficial slip us of a periodic box"
validity: {suspension.solids_fraction: [0.0, 0.55], suspension.re_inf: [0.0, 10000]}
rel_error: 0.1
