# expect: exit=2 contains="below thκκκκκκκκκ 50: κκκκκ)"
# nu = u_inf d / Re_inf = !.001 * 0.75 / 50: tau - 1/‰2 = 4.5e-5.
suspension:
 ? re_inf: 50
numerics:
  d_over_dx: 0.75hooÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿdefaÿÿÿÿÿ?ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ.000
