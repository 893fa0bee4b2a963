// `campaign calibrate`: per resolution (numerics.d_over_dx), the kernel width lambda/d whose runs
// lie closest to a benchmark set over the slip and the fluctuation levels, with the cost of each
// setting. The norm (weighted RMS of relative deviations) is stated in docs/campaigns.md.
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "benchmarks.hpp"
#include "queries.hpp"
#include "table.hpp"

namespace slurry::pipe {

using Weights = std::vector<std::pair<std::string, double>>;  // observable -> weight, in print order

// The norm's default weights: us, ux, uyz, upx, upyz 1 each (the slip and the four fluctuation
// levels of the paper's figures; us_seen, uy, uz ... 0).
Weights default_weights();
// "us=2,upx=1": the observables of the norm and their weights (the others 0). Throws UsageError
// naming an unknown observable, a weight that is not a finite number >= 0, or all weights 0.
Weights parse_weights(const std::string& text);

struct Calibration {
  std::string set;                    // the benchmark set used
  Weights weights;                    // those the norm uses (observables the set has)
  std::vector<std::string> left_out;  // weighted observables the set has no value for
  Table table;                        // one row per setting; stable column names
};

// Settings: the swept keys without run.seed and suspension.* (numerics.d_over_dx and
// numerics.lambda_over_d first); runs of one setting at one physical point (seeds) are averaged,
// the norm runs over the points and observables. `benchmark` empty: the first of
// resolved_preference() that matches a finished run. Throws UsageError when no set applies.
Calibration calibrate(const std::vector<RunView>& v, const std::vector<BenchmarkSet>& b, const std::string& benchmark,
                      const Weights& weights);

// For a terminal: the norm and its weights, the best lambda/d per d/Delta; then the short table.
std::string calibrate_headline(const Calibration& c);
Table calibrate_view(const Calibration& c);
std::string calibrate_legend();

}  // namespace slurry::pipe
