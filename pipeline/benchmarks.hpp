// Benchmark data (reports/benchmarks/*.yaml): tabulated values with their parameters (resolved
// simulations, the paper, later this project's own sets) and computed models (eq. A3, hindered-
// settling correlations) with ranges of validity. Format: reports/benchmarks/README.md.
#pragma once
#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "run_schema.hpp"

namespace slurry::pipe {

struct BenchEntry {
  std::string observable, definition, source;
  double value = 0, error = 0;
  std::map<std::string, std::string> match;  // key path -> canonical value
  // Provenance of a value computed by this project (`campaign benchmark export`); optional, empty
  // (n_eff NaN) in hand-written sets: effective samples behind `value`, the run id, its spec.yaml
  // and the FNV-1a 64 of its canonical text, the solver version and the command that ran it.
  double n_eff = NAN;
  std::string run, spec, spec_hash, solver_version, command;
  std::string flags;  // the statistics' flags of an exported not-steady run (e.g. "not_steady,short_window")
};

struct BenchmarkSet {
  std::string name, kind, description, source, file;
  std::string model;  // empty for tabulated sets; a3_uniform_mapping | richardson_zaki | garside_al_dibouni
  std::string observable = "us", definition;
  double rel_error = 0;                                     // model uncertainty (fraction)
  std::map<std::string, std::string> applies;               // models: keys the run must match
  std::map<std::string, std::pair<double, double>> validity;  // key path -> [lo, hi]
  std::vector<BenchEntry> entries;
  double match_rel_tol = 1e-6;
};

struct Reference {
  std::string set, kind, observable, definition, source, note;
  double value = 0, error = 0;
  std::string run;  // the entry's run id (sets exported by this project), else empty
};

std::vector<BenchmarkSet> load_benchmarks(const std::string& dir);
BenchmarkSet parse_benchmark(const std::string& yaml_text, const std::string& file);
// References of one set for a run's resolved spec (none if it does not match).
std::vector<Reference> references_for(const BenchmarkSet& b, const FlatSpec& spec);
// The reference of one observable: the mean of the set's entries matching the run (several runs or
// seeds at that point), error sqrt(sum e^2)/n; nullopt where none matches.
std::optional<Reference> reference_for(const BenchmarkSet& b, const FlatSpec& spec, const std::string& observable);
// A set computed by this project: its source names it ("slurry", any case).
bool computed_by_this_project(const BenchmarkSet& b);
// The resolved_simulation sets in the order `cost` and `report` try them by default: this project's
// own (by name), then paper_resolved, then any other.
std::vector<const BenchmarkSet*> resolved_preference(const std::vector<BenchmarkSet>& b);
// The `observable` reference (reference_for) of the first set of resolved_preference() that has one
// for the run; nullopt where none has.
std::optional<Reference> preferred_resolved_reference(const std::vector<BenchmarkSet>& b, const FlatSpec& spec,
                                                      const std::string& observable);
// Default benchmark directory: $SLURRY_BENCHMARKS or <source>/reports/benchmarks.
std::string default_benchmark_dir();

// Eq. A3 (uniform mapping): us/u_inf solving x = (1-phi)^(beta+2) (1 + 0.15 Re_inf^0.687) /
// (1 + 0.15 Re_eff^0.687), Re = x Re_inf, Re_eff = Re/(1-phi) (interstitial) or Re (superficial).
double a3_uniform_mapping(double phi, double re_inf, double beta, bool interstitial);
// Richardson-Zaki exponent n(Re_inf) for d/D -> 0 (RZ 1954 piecewise form).
double richardson_zaki_n(double re_inf);
// Rowe (1987) smooth fit of n(Re): (4.7 + 0.41 Re^0.75)/(1 + 0.175 Re^0.75).
double rowe_n(double re_inf);
// Garside & Al-Dibouni (1977): us/u_inf = (A + 0.06 Re B)/(1 + 0.06 Re), A = eps^4.14,
// B = 0.8 eps^1.28 (eps <= 0.85) or eps^2.65 (eps > 0.85).
double garside_al_dibouni(double phi, double re_inf);

}  // namespace slurry::pipe
