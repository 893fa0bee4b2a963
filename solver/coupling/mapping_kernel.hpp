// Clipped fourth-order polynomial mapping kernel (eq. 9) and its exact cell weights (PHYSICS.md Sec. 3).
#pragma once
#include <cmath>

namespace slurry {

class MappingKernel {
 public:
  explicit MappingKernel(double lambda) : l_(lambda) {}
  double lambda() const { return l_; }
  // Number of cells a 1-D stencil can touch: cells from floor(k - lambda) to floor(k + lambda).
  int width() const { return static_cast<int>(std::floor(2.0 * l_)) + 2; }

  // mu(xi), eq. 9
  double mu(double xi) const {
    if (std::abs(xi) > l_) return 0.0;
    const double l2 = l_ * l_;
    return 15.0 / 16.0 * (xi * xi * xi * xi / (l2 * l2 * l_) - 2.0 * xi * xi / (l2 * l_) + 1.0 / l_);
  }
  // Antiderivative M(xi) clipped to [-lambda, lambda]: M(lambda) - M(-lambda) = 1.
  double antiderivative(double xi) const {
    // the clamp of fmin(fmax(xi, -lambda), lambda), NaN included, without the libm calls
    xi = xi > -l_ ? xi : -l_;
    xi = xi < l_ ? xi : l_;
    const double a = xi / l_, a2 = a * a;
    double m = a * ((0.1875 * a2 - 0.625) * a2 + 0.9375);  // (15/16) a (a^4/5 - 2 a^2/3 + 1), exact coefficients
    // M is flat at the clip (mu(+-lambda) = 0): just inside it the rounding can land 1 ulp past
    // +-1/2, which would give the cell between a weight of -1 ulp; held to [-1/2, 1/2], M never
    // decreases (the same select form as the clamp of xi above)
    m = m > -0.5 ? m : -0.5;
    return m < 0.5 ? m : 0.5;
  }
  // 1-D weights of cells [i, i+1] for a particle at kappa (grid units, cell i centred at i + 1/2).
  // Writes width() weights starting at cell `start` (not yet wrapped); unused tail entries are 0.
  // Returns the cells the kernel reaches, floor(kappa + lambda) - start + 1 (at most width()): the
  // weights past them are the zero tail.
  int weights(double kappa, int& start, double* w) const {
    start = static_cast<int>(std::floor(kappa - l_));
    const int last = static_cast<int>(std::floor(kappa + l_));
    const int W = width();
    double prev = antiderivative(start - kappa);
    for (int k = 0; k < W; ++k) {
      if (start + k > last) { w[k] = 0.0; continue; }
      const double next = antiderivative(start + k + 1 - kappa);
      w[k] = next - prev;
      prev = next;
    }
    // floor(kappa + l) - floor(kappa - l) <= floor(2 l) + 1 in exact arithmetic. The clamp guards the
    // rounding of kappa +- l at cell faces (a search over lambda a few ulps below half-integers found
    // no case that needs it), so that the x loops never read past the W weights.
    return last - start + 1 < W ? last - start + 1 : W;
  }

 private:
  double l_;
};

}  // namespace slurry
