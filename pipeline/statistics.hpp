// Quasi-steady statistics of a time series: window start (MSER-5 combined with the maximum
// effective sample size of Chodera 2016), integrated autocorrelation time (Sokal's automatic
// window), standard error, and a batch-means cross-check.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace slurry::pipe {

// A window whose standard deviation is at most this fraction of its largest |value| is constant:
// series.csv holds 10 significant digits ({:.9e}, solver/io/series.cpp), so a smaller spread cannot
// be a measured fluctuation. Its err and err_batch are 0 and it carries no err_mismatch flag.
inline constexpr double kConstantRelSpread = 1e-9;

struct SeriesStats {
  double mean = 0, err = 0, err_batch = 0;
  double tau_int = 1;     // statistical inefficiency g = 1 + 2 sum rho(k), in samples
  std::size_t start = 0;  // index of the first sample of the window
  std::size_t n = 0;      // samples in the window
  double n_eff = 0;       // n / tau_int
  std::vector<std::string> flags;  // not_steady, err_mismatch, short_window
  std::string flags_text() const;
};

// MSER-5: batches of 5, truncation d (in samples) minimising var(rest)/(n-d)^2 over d <= n/2.
std::size_t mser5_start(const std::vector<double>& x);
// Sokal: tau(M) = 1 + 2 sum_{k=1..M} rho(k); the smallest M with M >= c tau(M).
double tau_int_sokal(const std::vector<double>& x, std::size_t begin = 0, double c = 5.0);
// Chodera 2016: the start t0 (of ~`candidates` evenly spaced ones in the first half) that
// maximises (N - t0)/g(t0).
std::size_t chodera_start(const std::vector<double>& x, std::size_t candidates = 40);
// Standard error from non-overlapping batch means (nb batches).
double batch_means_error(const std::vector<double>& x, std::size_t begin, std::size_t nb = 20);
// Statistics over the window starting at `start`.
SeriesStats window_stats(const std::vector<double>& x, std::size_t start, double min_n_eff = 20.0);
// Detects the window (later of MSER-5 and Chodera) and computes the statistics.
std::size_t detect_start(const std::vector<double>& x);
SeriesStats analyse(const std::vector<double>& x, double min_n_eff = 20.0);

}  // namespace slurry::pipe
