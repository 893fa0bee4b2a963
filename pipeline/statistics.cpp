#include "statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace slurry::pipe {

std::string SeriesStats::flags_text() const {
  std::string s;
  for (auto& f : flags) s += (s.empty() ? "" : ",") + f;
  return s;
}

std::size_t mser5_start(const std::vector<double>& x) {
  const std::size_t b = 5, nb = x.size() / b;
  if (nb < 4) return 0;
  std::vector<double> y(nb);
  for (std::size_t i = 0; i < nb; ++i) y[i] = std::accumulate(x.begin() + i * b, x.begin() + (i + 1) * b, 0.0) / b;
  // Suffix sums give mean and squared deviations of y[d..] in O(1) per d.
  std::vector<double> s1(nb + 1, 0), s2(nb + 1, 0);
  for (std::size_t i = nb; i-- > 0;) s1[i] = s1[i + 1] + y[i], s2[i] = s2[i + 1] + y[i] * y[i];
  double best = std::numeric_limits<double>::infinity();
  std::size_t arg = 0;
  for (std::size_t d = 0; d <= nb / 2; ++d) {
    double m = nb - d;
    double ss = s2[d] - s1[d] * s1[d] / m;
    double v = ss / (m * m);
    if (v < best) best = v, arg = d;
  }
  return arg * b;
}

double tau_int_sokal(const std::vector<double>& x, std::size_t begin, double c) {
  const std::size_t n = x.size() - std::min(begin, x.size());
  if (n < 4) return 1.0;
  const double* y = x.data() + begin;
  double mean = 0;
  for (std::size_t i = 0; i < n; ++i) mean += y[i];
  mean /= n;
  double c0 = 0;
  for (std::size_t i = 0; i < n; ++i) c0 += (y[i] - mean) * (y[i] - mean);
  c0 /= n;
  if (!(c0 > 1e-24 * (mean * mean + 1e-300))) return 1.0;  // constant to round-off: no correlation to measure
  double tau = 1.0;
  for (std::size_t k = 1; k < n / 2; ++k) {
    double ck = 0;
    for (std::size_t i = 0; i + k < n; ++i) ck += (y[i] - mean) * (y[i + k] - mean);
    ck /= n;
    tau += 2.0 * ck / c0;
    if (static_cast<double>(k) >= c * tau) break;
  }
  return std::max(tau, 1.0);
}

std::size_t chodera_start(const std::vector<double>& x, std::size_t candidates) {
  const std::size_t n = x.size();
  if (n < 20) return 0;
  std::size_t best = 0;
  double best_neff = -1;
  for (std::size_t i = 0; i < candidates; ++i) {
    std::size_t t0 = i * (n / 2) / candidates;
    double neff = (n - t0) / tau_int_sokal(x, t0);
    if (neff > best_neff) best_neff = neff, best = t0;
  }
  return best;
}

double batch_means_error(const std::vector<double>& x, std::size_t begin, std::size_t nb) {
  std::size_t n = x.size() - std::min(begin, x.size());
  if (n < 2 * nb) nb = std::max<std::size_t>(2, n / 2);
  if (n < 4) return std::numeric_limits<double>::quiet_NaN();
  std::size_t b = n / nb;
  std::vector<double> m(nb);
  for (std::size_t j = 0; j < nb; ++j)
    m[j] = std::accumulate(x.begin() + begin + j * b, x.begin() + begin + (j + 1) * b, 0.0) / b;
  double mu = std::accumulate(m.begin(), m.end(), 0.0) / nb, v = 0;
  for (double y : m) v += (y - mu) * (y - mu);
  v /= (nb - 1);
  return std::sqrt(v / nb);
}

SeriesStats window_stats(const std::vector<double>& x, std::size_t start, double min_n_eff) {
  SeriesStats s;
  s.start = std::min(start, x.size());
  s.n = x.size() - s.start;
  if (s.n == 0) {
    s.mean = s.err = s.err_batch = std::numeric_limits<double>::quiet_NaN();
    s.flags = {"not_steady", "short_window"};
    return s;
  }
  double mean = 0;
  for (std::size_t i = s.start; i < x.size(); ++i) mean += x[i];
  mean /= s.n;
  double var = 0, largest = 0;
  for (std::size_t i = s.start; i < x.size(); ++i)
    var += (x[i] - mean) * (x[i] - mean), largest = std::max(largest, std::abs(x[i]));
  var = s.n > 1 ? var / (s.n - 1) : 0;
  s.mean = mean;
  if (std::sqrt(var) <= kConstantRelSpread * largest) {
    // Constant to the resolution of series.csv: what spread there is, is round-off of the mean
    // (~1e-17), and the two error estimates would compare round-off with round-off.
    s.tau_int = 1;
    s.n_eff = static_cast<double>(s.n);
    s.err = s.err_batch = 0;
  } else {
    s.tau_int = tau_int_sokal(x, s.start);
    s.n_eff = s.n / s.tau_int;
    s.err = std::sqrt(var / s.n_eff);
    s.err_batch = batch_means_error(x, s.start);
  }
  if (s.n_eff < min_n_eff) s.flags.push_back("not_steady");
  if (s.n < 40 || s.n < 50 * s.tau_int) s.flags.push_back("short_window");  // tau itself is uncertain
  if (s.err > 0 && std::isfinite(s.err_batch) && (s.err_batch > 2 * s.err || s.err_batch < 0.5 * s.err))
    s.flags.push_back("err_mismatch");
  return s;
}

std::size_t detect_start(const std::vector<double>& x) { return std::max(mser5_start(x), chodera_start(x)); }

SeriesStats analyse(const std::vector<double>& x, double min_n_eff) {
  return window_stats(x, detect_start(x), min_n_eff);
}

}  // namespace slurry::pipe
