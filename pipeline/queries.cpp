#include "queries.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "manager.hpp"  // tank_observables
#include "series.hpp"
#include "util.hpp"

namespace slurry::pipe {

const StatRow* RunView::stat(const std::string& o) const {
  auto it = stats.find(o);
  return it == stats.end() ? nullptr : &it->second;
}

std::string RunView::value(const std::string& key) const {
  auto it = spec.find(key);
  if (it != spec.end()) return it->second;
  static const FlatSpec defaults = resolve({});
  return defaults.at(key);
}

std::vector<RunView> load_views(Db& db, const std::string& campaign) {
  std::vector<RunView> out;
  for (auto& r : db.runs(campaign)) {
    RunView v;
    v.row = r;
    v.spec = parse_run_spec_node(YAML::Load(r.spec), "run " + r.id);
    YAML::Node p = parse_json(r.params);
    for (auto it : p) v.params[it.first.as<std::string>()] = it.second.as<std::string>();
    for (auto& s : db.statistics(r.id)) v.stats[s.observable] = s;
    v.cost = db.cost(r.id);
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<std::string> swept_keys(const std::vector<RunView>& v) {
  std::vector<std::string> keys;
  for (auto& r : v)
    for (auto& [k, x] : r.params)
      if (std::find(keys.begin(), keys.end(), k) == keys.end()) keys.push_back(k);
  return keys;
}

namespace {
std::string n4(double x) { return fmt_num(x, 4); }
std::string n6(double x) { return fmt_num(x, 6); }
const std::vector<std::string> kMainObs{"us", "us_seen", "upx", "upyz", "ux", "uyz", "uy", "uz", "upy", "upz"};
}  // namespace

Table status_table(const std::vector<RunView>& v) {
  Table t;
  t.columns = {"run", "status", "job", "job_state"};
  auto keys = swept_keys(v);
  t.columns.insert(t.columns.end(), keys.begin(), keys.end());
  for (auto c : {"step", "total_steps", "progress", "steps_per_s", "eta_s", "attempts", "reason"}) t.columns.push_back(c);
  for (auto& r : v) {
    // job: the engine's id of the current/last attempt (Slurm <array>_<task>; empty for local runs)
    std::string js = r.row.job_state.starts_with("collecting") ? "ENDED" : r.row.job_state;
    std::vector<std::string> row{r.row.id, r.row.state, r.row.job_id, r.row.job_id.empty() ? "" : js};
    for (auto& k : keys) row.push_back(r.spec.count(k) ? r.spec.at(k) : "");
    auto p = read_progress((std::filesystem::path(r.row.dir) / "progress.json").string());
    if (p) {
      row.push_back(fmt::format("{:.0f}", p->step));
      row.push_back(fmt::format("{:.0f}", p->total_steps));
      row.push_back(p->total_steps > 0 ? fmt::format("{:.0f}%", 100 * p->step / p->total_steps) : "");
      row.push_back(r.row.state == "running" ? n4(p->steps_per_s) : "");
      row.push_back(r.row.state == "running" ? fmt::format("{:.0f}", p->eta_s) : "");
    } else {
      row.insert(row.end(), {"", "", "", "", ""});
    }
    row.push_back(r.cost ? std::to_string(r.cost->attempts) : "0");
    row.push_back(r.row.reason);
    t.add(row);
  }
  return t;
}

bool is_tank_run(const RunView& r) { return r.spec.count("scene") && r.spec.at("scene") == "stirred_tank"; }

Table results_table(const std::vector<RunView>& v) {
  // a campaign of the tank only has the tank's observables, the power number leading (its window,
  // tau_int and n_eff are the columns the box gives us)
  const bool tank = !v.empty() && std::all_of(v.begin(), v.end(), is_tank_run);
  const std::vector<std::string>& obs = tank ? tank_observables() : kMainObs;
  const std::string key = obs.front();
  Table t;
  t.columns = {"run", "status"};
  auto keys = swept_keys(v);
  t.columns.insert(t.columns.end(), keys.begin(), keys.end());
  for (auto& o : obs) t.columns.insert(t.columns.end(), {o, o + "_err"});
  t.columns.insert(t.columns.end(), {key + "_err_batch", "tau_int_" + key, "window_start", "n_eff", "n_samples"});
  for (auto& o : obs)
    if (o != key) t.columns.push_back(o + "_n_eff");
  t.columns.insert(t.columns.end(), {"core_seconds", "wall_s", "simulated", "attempts", "flags"});
  for (auto& r : v) {
    std::vector<std::string> row{r.row.id, r.row.state};
    for (auto& k : keys) row.push_back(r.spec.count(k) ? r.spec.at(k) : "");
    for (auto& o : obs) {
      auto* s = r.stat(o);
      row.push_back(s ? n6(s->mean) : "");
      row.push_back(s ? n4(s->err) : "");
    }
    auto* us = r.stat(key);
    row.push_back(us ? n4(us->err_batch) : "");
    row.push_back(us ? n4(us->tau_int) : "");
    row.push_back(us ? n4(us->window_start) : "");
    row.push_back(us ? n4(us->n_eff) : "");
    row.push_back(us ? std::to_string(us->n_samples) : "");
    for (auto& o : obs)
      if (o != key) row.push_back(r.stat(o) ? n4(r.stat(o)->n_eff) : "");
    row.push_back(r.cost ? n4(r.cost->core_seconds) : "");
    row.push_back(r.cost ? n4(r.cost->wall_s) : "");
    row.push_back(r.cost ? n4(r.cost->simulated) : "");
    row.push_back(r.cost ? std::to_string(r.cost->attempts) : "0");
    std::set<std::string> flags;
    for (auto& [o, s] : r.stats)
      for (auto& f : split(s.flags, ','))
        if (!f.empty()) flags.insert(o == key ? f : o + ":" + f);
    std::string fl;
    for (auto& f : flags) fl += (fl.empty() ? "" : " ") + f;
    row.push_back(fl);
    t.add(row);
  }
  return t;
}

Table filter_rows(const Table& t, const std::string& where) {
  if (trim(where).empty()) return t;
  std::regex cond(R"(^\s*([A-Za-z0-9_.]+)\s*(==|=|!=|<=|>=|<|>)\s*(\S+)\s*$)");
  std::regex andsep(R"(\s+(and|AND|&&)\s+)");
  std::vector<std::tuple<int, std::string, std::string>> conds;
  for (std::sregex_token_iterator it(where.begin(), where.end(), andsep, -1), e; it != e; ++it) {
    std::string c = *it;
    std::smatch m;
    if (!std::regex_match(c, m, cond)) throw UsageError("--where: cannot parse '" + c + "' (use e.g. numerics.d_over_dx=1 and us>0.1)");
    int ci = t.col(m[1]);
    if (ci < 0) {
      std::vector<std::string> cols = t.columns;
      throw UsageError(fmt::format("--where: unknown column '{}' (did you mean '{}'?)", std::string(m[1]),
                                   closest(m[1], cols)));
    }
    conds.push_back({ci, m[2], m[3]});
  }
  auto numeric = [](const std::string& s, double& x) {
    if (s == "inf") return x = INFINITY, true;
    try {
      std::size_t pos;
      x = std::stod(s, &pos);
      return pos == s.size();
    } catch (...) {
      return false;
    }
  };
  Table out;
  out.columns = t.columns;
  for (auto& r : t.rows) {
    bool keep = true;
    for (auto& [ci, op, val] : conds) {
      const std::string& cell = r[ci];
      double a, b;
      int cmp;
      const bool ordering = op != "=" && op != "==" && op != "!=";
      if (numeric(cell, a) && numeric(val, b)) cmp = a < b ? -1 : (a > b ? 1 : 0);
      else if (ordering && cell.empty()) {  // a missing value is neither smaller nor larger
        keep = false;
        continue;
      } else cmp = cell.compare(val) < 0 ? -1 : (cell == val ? 0 : 1);
      bool ok = (op == "=" || op == "==") ? cmp == 0 : op == "!=" ? cmp != 0 : op == "<" ? cmp < 0
              : op == "<=" ? cmp <= 0 : op == ">" ? cmp > 0 : cmp >= 0;
      if (!ok) keep = false;
    }
    if (keep) out.add(r);
  }
  return out;
}

std::vector<RunView> filter_views(const std::vector<RunView>& v, const std::string& where) {
  if (trim(where).empty()) return v;
  const Table t = filter_rows(results_table(v), where);
  std::set<std::string> keep;
  for (auto& r : t.rows) keep.insert(r[0]);  // column "run"
  std::vector<RunView> out;
  for (auto& r : v)
    if (keep.count(r.row.id)) out.push_back(r);
  return out;
}

const BenchmarkSet& require_benchmark(const std::vector<BenchmarkSet>& b, const std::string& name) {
  std::vector<std::string> names;
  for (auto& s : b) {
    if (s.name == name) return s;
    names.push_back(s.name);
  }
  throw UsageError(fmt::format("--benchmark: unknown benchmark set '{}' (did you mean '{}'? the sets are the files of "
                               "the benchmark directory, --benchmarks DIR)", name, closest(name, names)));
}

double core_s_per_d_over_u_inf(const RunView& r) {
  if (!r.cost || !(r.cost->simulated > 0) || (r.row.state != "done" && r.row.state != "not_steady")) return NAN;
  return r.cost->core_seconds / r.cost->simulated;
}

Table compare_table(const std::vector<RunView>& v, const std::vector<BenchmarkSet>& b, const std::string& only) {
  Table t;
  t.columns = {"run", "status"};
  auto keys = swept_keys(v);
  t.columns.insert(t.columns.end(), keys.begin(), keys.end());
  t.columns.insert(t.columns.end(), {"benchmark", "kind", "observable", "value", "err", "reference", "ref_err",
                                     "deviation_pct", "z", "note", "source", "ref_run"});
  if (!only.empty()) require_benchmark(b, only);
  for (auto& r : v)
    for (auto& set : b) {
      if (!only.empty() && set.name != only) continue;
      for (auto& ref : references_for(set, r.spec)) {
        auto* s = r.stat(ref.observable);
        std::vector<std::string> row{r.row.id, r.row.state};
        for (auto& k : keys) row.push_back(r.spec.count(k) ? r.spec.at(k) : "");
        row.insert(row.end(), {set.name, set.kind, ref.observable});
        if (s) {
          // No relative deviation from a reference of 0 (e.g. a fluctuation that vanishes).
          double dev = ref.value != 0 ? 100 * (s->mean - ref.value) / ref.value : NAN;
          double sig = std::sqrt(s->err * s->err + ref.error * ref.error);
          // No z-score when both errors vanish (a deterministic run against an exact reference).
          bool has_sig = sig > 1e-9 * std::abs(ref.value);
          row.insert(row.end(), {n4(s->mean), n4(s->err), n4(ref.value), n4(ref.error),
                                 std::isnan(dev) ? "" : fmt::format("{:+.3g}", dev),
                                 has_sig ? fmt::format("{:+.2f}", (s->mean - ref.value) / sig) : ""});
        } else {
          row.insert(row.end(), {"", "", n4(ref.value), n4(ref.error), "", ""});
        }
        row.insert(row.end(), {ref.note, ref.source, ref.run});
        t.add(row);
      }
    }
  return t;
}

Table cost_table(const std::vector<RunView>& v, const std::vector<BenchmarkSet>& b, const std::string& benchmark) {
  auto keys = swept_keys(v);
  std::vector<std::string> setting_keys;
  for (auto& k : keys)
    if (k != "run.seed") setting_keys.push_back(k);
  struct Setting {
    std::vector<std::string> key;
    FlatSpec spec;
    double cost = 0, us = 0, err2 = 0;
    double d_over_dx = NAN, u_inf = NAN;  // resolution; lattice velocity: the spec's, or for 'auto' the run's
    int n = 0;
    std::string bench;
    double ref = NAN, ref_err = NAN, dev = NAN, dev_finest = NAN;
    bool finest = false, pareto = false;
  };
  std::vector<Setting> settings;
  for (auto& r : v) {
    auto* s = r.stat("us");
    if (!s || std::isnan(core_s_per_d_over_u_inf(r))) continue;
    std::vector<std::string> key;
    for (auto& k : setting_keys) key.push_back(r.spec.at(k));
    auto it = std::find_if(settings.begin(), settings.end(), [&](const Setting& x) { return x.key == key; });
    if (it == settings.end()) {
      Setting ns;
      ns.key = key;
      ns.spec = r.spec;
      const FlatSpec full = resolve(r.spec);  // the schema's defaults for the keys the run left out
      ns.d_over_dx = num(full, "numerics.d_over_dx");
      ns.u_inf = num(full, "numerics.u_inf_lattice");
      if (std::isnan(ns.u_inf) && r.cost->cell_updates > 0) {  // auto: d / (steps per d/u_inf)
        const double d = ns.d_over_dx, nx = d / num(full, "suspension.d_over_nx");
        ns.u_inf = d * r.cost->simulated * (nx * nx * nx / 4.0) / r.cost->cell_updates;
      }
      settings.push_back(ns);
      it = settings.end() - 1;
    }
    it->cost += core_s_per_d_over_u_inf(r);
    it->us += s->mean;
    it->err2 += s->err * s->err;
    it->n++;
  }
  // The benchmark named, else the resolved sets (this project's first, then the paper's); then the models.
  std::vector<std::string> order;
  if (!benchmark.empty()) order.push_back(require_benchmark(b, benchmark).name);
  else
    for (auto* set : resolved_preference(b)) order.push_back(set->name);
  order.insert(order.end(), {"uniform_mapping_a3", "garside_al_dibouni"});
  for (auto& st : settings) {
    st.cost /= st.n;
    st.us /= st.n;
    st.err2 /= st.n * st.n;
    for (auto& name : order) {
      if (!std::isnan(st.ref)) break;
      for (auto& set : b)
        if (set.name == name)
          if (auto ref = reference_for(set, st.spec, "us"); ref && std::isnan(st.ref))
            st.bench = name, st.ref = ref->value, st.ref_err = ref->error;
    }
    if (!std::isnan(st.ref)) st.dev = 100 * (st.us - st.ref) / st.ref;
  }
  // Finest setting per group (all swept keys but resolution and Mach number): largest d/Delta,
  // then smallest u_inf_lattice.
  auto group_of = [&](const Setting& s) {
    std::string g;
    for (std::size_t i = 0; i < setting_keys.size(); ++i)
      if (setting_keys[i] != "numerics.d_over_dx" && setting_keys[i] != "numerics.u_inf_lattice") g += s.key[i] + "|";
    return g;
  };
  for (auto& s : settings) {
    const Setting* best = nullptr;
    for (auto& o : settings) {
      if (group_of(o) != group_of(s)) continue;
      if (!best || o.d_over_dx > best->d_over_dx || (o.d_over_dx == best->d_over_dx && o.u_inf < best->u_inf))
        best = &o;
    }
    s.finest = best == &s;
    if (best) s.dev_finest = 100 * (s.us - best->us) / best->us;
  }
  // Pareto front in (cost, |error|): error against the benchmark, else against the finest setting.
  auto err_of = [](const Setting& s) { return std::abs(std::isnan(s.dev) ? s.dev_finest : s.dev); };
  for (auto& s : settings) {
    if (std::isnan(err_of(s))) continue;
    s.pareto = true;
    for (auto& o : settings)
      if (&o != &s && !std::isnan(err_of(o)) && o.cost <= s.cost && err_of(o) <= err_of(s) &&
          (o.cost < s.cost || err_of(o) < err_of(s)))
        s.pareto = false;
  }
  Table t;
  t.columns = setting_keys;
  t.columns.insert(t.columns.end(), {"runs", "core_s_per_d_over_u_inf", "us", "us_err", "benchmark", "reference",
                                     "err_vs_benchmark_pct", "err_vs_finest_pct", "finest", "pareto", "u_inf_lattice_used"});
  for (auto& s : settings) {
    std::vector<std::string> row = s.key;
    row.insert(row.end(), {std::to_string(s.n), n4(s.cost), n4(s.us), n4(std::sqrt(s.err2)), s.bench, n4(s.ref),
                           std::isnan(s.dev) ? "" : fmt::format("{:+.1f}", s.dev),
                           std::isnan(s.dev_finest) ? "" : fmt::format("{:+.1f}", s.dev_finest), s.finest ? "yes" : "",
                           s.pareto ? "yes" : "", std::isnan(s.u_inf) ? "" : fmt::format("{:.4g}", s.u_inf)});
    t.add(row);
  }
  return t;
}

}  // namespace slurry::pipe
