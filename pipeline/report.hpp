// `campaign report`: a Markdown report with the results, compare and cost tables and PNG plots
// made by gnuplot (time series with the detected window, slip and fluctuations against lambda/d
// per resolution, slip against phi per Re_inf).
#pragma once
#include <string>
#include <vector>

#include "benchmarks.hpp"
#include "queries.hpp"

namespace slurry::pipe {

// Writes <out>/report.md and <out>/*.png; returns the report path.
std::string write_report(const std::string& campaign, const std::vector<RunView>& v,
                         const std::vector<BenchmarkSet>& b, const std::string& out_dir);

}  // namespace slurry::pipe
