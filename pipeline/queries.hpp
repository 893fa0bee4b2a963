// Tables built from the database: status, results, compare (against benchmarks), cost.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "benchmarks.hpp"
#include "database.hpp"
#include "run_schema.hpp"
#include "table.hpp"

namespace slurry::pipe {

struct RunView {
  RunRow row;
  FlatSpec spec;
  std::map<std::string, std::string> params;
  std::map<std::string, StatRow> stats;
  std::optional<CostRow> cost;
  const StatRow* stat(const std::string& o) const;
  // The run's value of a key; the schema's default where its spec (an older schema's) lacks it.
  std::string value(const std::string& key) const;
};

// A run of the stirred tank (scene: stirred_tank): its observables are the tank's (manager.hpp).
bool is_tank_run(const RunView& r);

std::vector<RunView> load_views(Db& db, const std::string& campaign);
std::vector<std::string> swept_keys(const std::vector<RunView>& v);

Table status_table(const std::vector<RunView>& v);
Table results_table(const std::vector<RunView>& v);
// "col OP value [and col OP value ...]" with OP in = == != < <= > >=. Throws UsageError.
Table filter_rows(const Table& t, const std::string& where);
// The runs whose rows of results_table pass filter_rows(where) (all for an empty filter).
std::vector<RunView> filter_views(const std::vector<RunView>& v, const std::string& where);
// The set of that name; UsageError naming it and the closest name otherwise.
const BenchmarkSet& require_benchmark(const std::vector<BenchmarkSet>& b, const std::string& name);
// A finished (done or not_steady) run's CPU core-seconds per d/u_inf simulated; NaN otherwise.
double core_s_per_d_over_u_inf(const RunView& r);
Table compare_table(const std::vector<RunView>& v, const std::vector<BenchmarkSet>& b, const std::string& only);
Table cost_table(const std::vector<RunView>& v, const std::vector<BenchmarkSet>& b, const std::string& benchmark);

}  // namespace slurry::pipe
