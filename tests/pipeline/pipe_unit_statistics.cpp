// Statistics on synthetic series with known answers: relaxation transient + AR(1) noise.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <filesystem>
#include <fstream>

#include "manager.hpp"
#include "statistics.hpp"

using namespace slurry::pipe;

namespace {
// x_i = mu + A exp(-i/T) + e_i, e_i = a e_{i-1} + sqrt(1 - a^2) sigma z_i (stationary variance sigma^2).
std::vector<double> synth(std::size_t n, double mu, double A, double T, double a, double sigma, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> z(0, 1);
  std::vector<double> x(n);
  double e = sigma * z(g);
  for (std::size_t i = 0; i < n; ++i) {
    if (i) e = a * e + std::sqrt(1 - a * a) * sigma * z(g);
    x[i] = mu + (T > 0 ? A * std::exp(-double(i) / T) : 0.0) + e;
  }
  return x;
}
}  // namespace

TEST(Statistics, Ar1TauIntMatchesTheory) {
  for (double a : {0.5, 0.8, 0.9}) {
    auto x = synth(40000, 1.0, 0, 0, a, 0.1, 7);
    double tau = tau_int_sokal(x);
    double exact = (1 + a) / (1 - a);
    EXPECT_NEAR(tau, exact, 0.2 * exact) << "a = " << a;
  }
}

TEST(Statistics, TransientIsCutAndMeanErrorAreRight) {
  const double mu = 0.15, sigma = 0.01, a = 0.9, T = 200;
  int within = 0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    auto x = synth(20000, mu, 8 * sigma, T, a, sigma, seed);
    SeriesStats s = analyse(x);
    // The window starts after the transient (bias below ~1 sigma of one sample) and well before the end.
    EXPECT_GE(s.start, std::size_t(T)) << seed;
    EXPECT_LT(s.start, x.size() / 2) << seed;
    double exact_tau = (1 + a) / (1 - a);
    EXPECT_NEAR(s.tau_int, exact_tau, 0.2 * exact_tau) << seed;
    // Standard error: sigma / sqrt(n / tau); batch means agree within a factor 1.6.
    double exact_err = sigma / std::sqrt(s.n / exact_tau);
    EXPECT_NEAR(s.err, exact_err, 0.25 * exact_err) << seed;
    EXPECT_GT(s.err_batch, s.err / 1.6) << seed;
    EXPECT_LT(s.err_batch, s.err * 1.6) << seed;
    EXPECT_LT(std::abs(s.mean - mu), 4 * s.err) << seed;
    within += std::abs(s.mean - mu) < 2 * s.err;
    EXPECT_TRUE(s.flags.empty()) << s.flags_text();
  }
  EXPECT_GE(within, 3);  // ~95% expected within 2 sigma
}

TEST(Statistics, StationaryWhiteNoiseKeepsNearlyEverything) {
  auto x = synth(5000, 2.0, 0, 0, 0.0, 1.0, 3);
  SeriesStats s = analyse(x);
  EXPECT_LT(s.start, x.size() / 10);
  EXPECT_NEAR(s.tau_int, 1.0, 0.2);
  EXPECT_NEAR(s.n_eff, s.n, 0.25 * s.n);
}

TEST(Statistics, TooFewEffectiveSamplesIsFlaggedNotSteady) {
  // tau = 19: 1000 samples hold ~52 effective ones.
  auto x = synth(1000, 0.15, 0, 0, 0.9, 0.01, 11);
  SeriesStats ok = window_stats(x, 0, 20.0);
  EXPECT_NEAR(ok.n_eff, 1000 / 19.0, 0.3 * 1000 / 19.0);
  EXPECT_EQ(ok.flags_text().find("not_steady"), std::string::npos) << ok.flags_text();
  SeriesStats strict = window_stats(x, 0, 100.0);
  EXPECT_NE(strict.flags_text().find("not_steady"), std::string::npos);
  // A series still drifting at its end: the window cannot hold 20 independent samples.
  auto y = synth(2000, 0.15, 0, 0, 0.5, 0.01, 12);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] += 0.2 * double(i) / y.size();
  SeriesStats drift = analyse(y);
  EXPECT_LT(drift.n_eff, 20) << drift.tau_int;
  EXPECT_NE(drift.flags_text().find("not_steady"), std::string::npos) << drift.flags_text();
}

TEST(Statistics, MserFindsAStepChange) {
  std::vector<double> x(1000, 1.0);
  for (std::size_t i = 0; i < 150; ++i) x[i] = 3.0;
  auto noise = synth(1000, 0, 0, 0, 0.0, 0.01, 5);
  for (std::size_t i = 0; i < x.size(); ++i) x[i] += noise[i];
  std::size_t d = mser5_start(x);
  EXPECT_GE(d, 150u);
  EXPECT_LE(d, 160u);
}

TEST(Statistics, ConstantSeriesHasZeroErrorAndNoMismatch) {
  // A uniform-mapping run: the value is the same in every sample, up to the last bit of the
  // mean's round-off (before kConstantRelSpread, err came out ~1e-17 and err_mismatch was set).
  std::vector<double> x(4000, 0.1523);
  for (std::size_t i = 0; i < x.size(); i += 3) x[i] = std::nextafter(0.1523, 1.0);
  SeriesStats s = analyse(x);
  EXPECT_EQ(s.err, 0.0);
  EXPECT_EQ(s.err_batch, 0.0);
  EXPECT_NEAR(s.mean, 0.1523, 1e-12);  // the sum of 4000 terms rounds at ~n eps |x|
  EXPECT_EQ(s.flags_text().find("err_mismatch"), std::string::npos) << s.flags_text();
  EXPECT_EQ(s.flags_text().find("not_steady"), std::string::npos) << s.flags_text();
  // Values that differ only in series.csv's 10th digit are constant too; a spread of 1e-6 is not.
  std::vector<double> y(4000);
  for (std::size_t i = 0; i < y.size(); ++i) y[i] = 0.1523 * (1 + 3e-10 * ((i * 7919) % 3 - 1.0));
  EXPECT_EQ(window_stats(y, 0).err, 0.0);
  auto z = synth(4000, 0.1523, 0, 0, 0.0, 1e-6, 4);
  EXPECT_GT(window_stats(z, 0).err, 0.0);
}

// A tank's series (revolutions, power number, the bed's observables): the manager analyses the
// tank's own observables, finds the window on the power number (a start-up transient of 2
// revolutions, then AR(1) noise about 2.0) and gives its start in revolutions; the box's
// observables are absent.
TEST(Statistics, TankSeriesGetsTheTanksObservables) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "tank_series";
  std::filesystem::create_directories(dir);
  const std::size_t n = 600;  // 30 revolutions at 0.05
  auto np = synth(n, 2.0, 3.0, 20.0, 0.5, 0.05, 3);
  {
    std::ofstream f(dir / "series.csv");
    f << "revolutions,step,power_number,kinetic_energy,liquid_mass,max_u_over_tip,suspended_fraction,cloud_height,"
         "mean_height,floor_fraction,max_overlap_d\n";
    for (std::size_t i = 0; i < n; ++i)
      f << 0.05 * double(i + 1) << "," << 70 * (i + 1) << "," << np[i] << ",0.01,1,1.4," << 0.3 * (1 - std::exp(-0.01 * i))
        << ",0.5,0.2,0.1,0.003\n";
  }
  const auto stats = analyse_run("abc", dir.string());
  std::map<std::string, StatRow> by;
  for (const auto& s : stats) by[s.observable] = s;
  ASSERT_TRUE(by.count("power_number"));
  EXPECT_FALSE(by.count("us"));
  for (const auto& o : tank_observables()) EXPECT_TRUE(by.count(o)) << o;
  const auto& p = by["power_number"];
  EXPECT_NEAR(p.mean, 2.0, 0.02);  // 4 standard errors of ~0.005 (n_eff ~ 200)
  EXPECT_GT(p.window_start, 0.5);  // past most of the transient (e-folding 1 revolution)...
  EXPECT_LT(p.window_start, 15.0); // ...within the first half
  EXPECT_TRUE(is_key_observable("power_number"));
}
