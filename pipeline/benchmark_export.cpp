#include "benchmark_export.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "identity.hpp"
#include "manager.hpp"
#include "util.hpp"
#include "views.hpp"

namespace fs = std::filesystem;

namespace slurry::pipe {

namespace {

// What each observable is (schemas/run_dir.md, series.csv columns); all / u_inf.
std::string definition_of(const std::string& o) {
  static const std::map<std::string, std::string> d{
      {"us", "superficial slip (1 - phi)|<u_x> - <u_px>|"},
      {"us_seen", "slip seen at the particles: (1 - phi)|mean over particles of the liquid u_x at the particle - <u_px>| "
                  "(resolved runs: the liquid coarse-grained onto cells of side ~d, the unresolved grid at d = Delta, and "
                  "interpolated at each particle centre with the mapping kernel of half width lambda_over_d d)"},
      {"ux", "liquid velocity fluctuation along gravity sqrt(<u_x^2> - <u_x>^2)"},
      {"uy", "liquid velocity fluctuation across gravity sqrt(<u_y^2>)"},
      {"uz", "liquid velocity fluctuation across gravity sqrt(<u_z^2>)"},
      {"uyz", "liquid velocity fluctuation across gravity (uy + uz) / 2"},
      {"upx", "particle velocity fluctuation along gravity sqrt(<u_px^2> - <u_px>^2)"},
      {"upy", "particle velocity fluctuation across gravity sqrt(<u_py^2>)"},
      {"upz", "particle velocity fluctuation across gravity sqrt(<u_pz^2>)"},
      {"upyz", "particle velocity fluctuation across gravity (upy + upz) / 2"}};
  auto it = d.find(o);
  return (it == d.end() ? "series.csv column " + o : it->second) + ", / u_inf (dimensionless)";
}

std::string q(const std::string& s) { return fmt::format("\"{}\"", json_escape(s)); }

bool resolved_coupling(const RunView& r) {
  auto it = r.spec.find("physics.coupling");
  return it != r.spec.end() && it->second == "resolved";
}

// The observables of a run in the manager's order, then any others by name.
std::vector<std::string> observables_of(const RunView& r) {
  std::vector<std::string> out;
  for (auto& o : observables())
    if (r.stats.count(o)) out.push_back(o);
  for (auto& [o, s] : r.stats)
    if (std::find(out.begin(), out.end(), o) == out.end()) out.push_back(o);
  return out;
}

void check_set_name(const std::string& name) {
  if (!std::regex_match(name, std::regex("[A-Za-z0-9_-]+")))
    throw UsageError(fmt::format("--name '{}': a benchmark set's name may hold only letters, digits, '_' and '-' "
                                 "(it is also the file name NAME.yaml)", name));
}

}  // namespace

const std::vector<std::string>& benchmark_match_keys() {
  static const std::vector<std::string> k{"suspension.solids_fraction", "suspension.re_inf", "suspension.density_ratio"};
  return k;
}

std::string export_benchmark(const std::vector<RunView>& v, const ExportOptions& o) {
  check_set_name(o.name);
  std::vector<const RunView*> done;
  for (auto& r : v)
    if ((r.row.state == "done" || (o.include_not_steady && r.row.state == "not_steady")) && !r.stats.empty()) done.push_back(&r);
  const std::string filter = o.where.empty() ? "" : fmt::format(" matching --where '{}'", o.where);
  if (done.empty())
    throw UsageError(fmt::format("campaign '{}' has no finished run (state done{}, with statistics){} to export ({}); "
                                 "finish runs first (`campaign status {}`){}", o.campaign,
                                 o.include_not_steady ? " or not_steady" : "", filter, state_counts(v), o.campaign,
                                 o.include_not_steady ? "" : ", or pass --include-not-steady"));
  if (std::any_of(done.begin(), done.end(), [](auto* r) { return is_tank_run(*r); }))
    throw UsageError(fmt::format("campaign '{}' holds stirred-tank runs: benchmark sets are of the periodic box's observables "
                                 "(us and the fluctuation levels) and match on suspension.*; export the box's runs only "
                                 "(--where scene=periodic_settling)", o.campaign));
  const auto n_resolved = std::count_if(done.begin(), done.end(), [](auto* r) { return resolved_coupling(*r); });
  if (n_resolved > 0 && n_resolved < static_cast<long>(done.size()))
    throw UsageError(fmt::format("campaign '{}' mixes {} resolved and {} unresolved done runs (physics.coupling); export "
                                 "each kind as its own set with --where physics.coupling=resolved (or =unresolved)",
                                 o.campaign, n_resolved, done.size() - n_resolved));
  const bool resolved = n_resolved > 0;
  std::string y = fmt::format(
      "# Written by `campaign benchmark export {} --name {}{}` on {}; format: reports/benchmarks/README.md.\n"
      "name: {}\nkind: {}\n", o.campaign, o.name,
      (o.where.empty() ? "" : " --where '" + o.where + "'") + std::string(o.include_not_steady ? " --include-not-steady" : ""),
      now_iso(), o.name,
      resolved ? "resolved_simulation" : "unresolved_simulation");
  y += "description: " + q(fmt::format("{} simulations of this project: the {} {} run(s) of campaign {}{}, one entry per "
                                       "run and observable{}.", resolved ? "Particle-resolved" : "Unresolved (point-particle)",
                                       done.size(), o.include_not_steady ? "finished (done or not_steady)" : "done", o.campaign,
                                       filter, o.include_not_steady ? " (a not-steady run's entries carry its flags)" : "")) + "\n";
  y += "source: " + q(fmt::format("slurry (this project), campaign {}: {}", o.campaign, o.command)) + "\n";
  y += "definition: " + q("time average over the run's quasi-steady window (campaign statistics: error = standard error "
                          "from the integrated autocorrelation time, n_eff = effective samples)") + "\n";
  y += "entries:\n";
  int n = 0;
  for (auto* r : done) {
    std::vector<std::string> keys = benchmark_match_keys();
    if (!resolved)  // unresolved sets: the run's numerics too, else every setting would match every run
      for (auto& [k, val] : r->params)
        if (k != "run.seed" && std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
    std::string match;
    for (auto& k : keys) match += fmt::format("{}{}: {}", match.empty() ? "" : ", ", k, r->value(k));
    for (auto& obs : observables_of(*r)) {
      const StatRow& s = r->stats.at(obs);
      if (!std::isfinite(s.mean) || !std::isfinite(s.err)) {
        spdlog::warn("run {}: {} has no finite mean and error; left out", r->row.id, obs);
        continue;
      }
      // a resolved us_seen is the liquid seen through the kernel of the run's lambda_over_d: it is a
      // reference for unresolved runs of that lambda_over_d only
      const std::string m = resolved && obs == "us_seen"
                                ? fmt::format("{}, numerics.lambda_over_d: {}", match, r->value("numerics.lambda_over_d"))
                                : match;
      y += fmt::format("  - match: {{{}}}\n    observable: {}\n    value: {}\n    error: {}\n", m, obs, s.mean, s.err);
      if (std::isfinite(s.n_eff)) y += fmt::format("    n_eff: {}\n", s.n_eff);
      if (!s.flags.empty()) y += fmt::format("    flags: {}\n", q(s.flags));
      y += fmt::format("    run: {}\n    spec: {}\n    spec_hash: {}\n    solver_version: {}\n    command: {}\n    definition: {}\n",
                       q(r->row.id), q(relative_if_inside((fs::path(r->row.dir) / "spec.yaml").string(), o.base_dir)),
                       q(fmt::format("{:016x}", fnv1a64(r->row.canonical))), q(r->row.solver_version), q(o.command),
                       q(definition_of(obs)));
      ++n;
    }
  }
  if (n == 0)
    throw UsageError(fmt::format("campaign '{}': its {} done run(s){} have no finite statistics to export", o.campaign,
                                 done.size(), filter));
  return y;
}

std::string write_benchmark(const std::string& dir, const std::string& name, const std::string& yaml, bool force) {
  check_set_name(name);
  fs::create_directories(dir);
  const fs::path path = fs::path(dir) / (name + ".yaml");
  if (fs::exists(path) && !force)
    throw UsageError(fmt::format("{} exists: pass --force to overwrite it, or choose another --name", path.string()));
  for (auto& s : load_benchmarks(dir))
    if (s.name == name && fs::path(s.file).lexically_normal() != path.lexically_normal())
      throw UsageError(fmt::format("benchmark set '{}' already exists in {}: choose another --name", name, s.file));
  parse_benchmark(yaml, path.string());  // what is written reads back
  write_file_atomic(path.string(), yaml);
  return path.string();
}

}  // namespace slurry::pipe
