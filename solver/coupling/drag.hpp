// Drag of eq. 8: F_D = 3 pi rho nu d (u - u_p)(1 + 0.15 Re^0.687)(1 - phi)^(-beta).
#pragma once
#include <cmath>

namespace slurry {

struct DragLaw {
  double nu, d, beta;
  bool superficial_re;  // Re = (1 - phi)|u - u_p| d/nu (text of Sec. 2.4) instead of |u - u_p| d/nu
  double rho = 1.0;
  // Coefficient K with F_D = K (u - u_p), for slip magnitude |u - u_p| and local solids fraction phi.
  double coefficient(double slip, double phi) const { return coefficient(slip, phi, hindrance(phi)); }
  // The same with the hindrance (1 - phi)^(-beta) given (the undisturbed drag's fixed point reuses it).
  double hindrance(double phi) const { return std::pow(1.0 - phi, -beta); }
  double coefficient(double slip, double phi, double hind) const {
    const double re = (superficial_re ? (1.0 - phi) : 1.0) * slip * d / nu;
    return 3.0 * M_PI * rho * nu * d * (1.0 + 0.15 * std::pow(re, 0.687)) * hind;
  }
};

}  // namespace slurry
