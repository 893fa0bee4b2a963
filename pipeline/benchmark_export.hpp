// `campaign benchmark export`: a tabulated benchmark set (format: reports/benchmarks/README.md) from
// a campaign's finished runs, one entry per run and observable, each with its provenance.
#pragma once
#include <string>
#include <vector>

#include "queries.hpp"

namespace slurry::pipe {

struct ExportOptions {
  std::string name;      // the set's name (and file name NAME.yaml)
  std::string campaign;  // the campaign exported
  std::string command;   // what produced the runs, e.g. "campaign submit campaigns/x.yaml"
  std::string where;     // the --where filter applied to the runs, if any
  std::string base_dir;  // run spec paths are written relative to this directory where inside it
  bool include_not_steady = false;  // also the runs in state not_steady, each entry with its flags
};

// The keys an exported entry matches on: the physical point, whatever the numerics.
const std::vector<std::string>& benchmark_match_keys();

// The set as YAML text, from the runs in state `done` (and `not_steady` with include_not_steady:
// their entries carry the statistics' flags, e.g. "not_steady,short_window"): kind resolved_simulation where the runs have
// physics.coupling = resolved, else unresolved_simulation (whose entries also match the run's swept
// keys, run.seed excepted). Throws UsageError naming the campaign when no done run has statistics,
// and when resolved and unresolved runs are mixed.
std::string export_benchmark(const std::vector<RunView>& v, const ExportOptions& o);

// Writes DIR/NAME.yaml (atomically). Refuses a name that is not [A-Za-z0-9_-]+, an existing file
// unless `force`, and a name that another file of DIR already gives its set. Returns the path.
std::string write_benchmark(const std::string& dir, const std::string& name, const std::string& yaml, bool force);

}  // namespace slurry::pipe
