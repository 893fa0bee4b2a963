#include "calibrate.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "manager.hpp"
#include "util.hpp"
#include "views.hpp"

namespace slurry::pipe {

namespace {

const std::string kRes = "numerics.d_over_dx", kLam = "numerics.lambda_over_d";

struct Value {
  double mean = 0, err2 = 0;
  int n = 0;
  void add(double m, double e) { mean += m, err2 += e * e, ++n; }
  double m() const { return mean / n; }
  double e() const { return std::sqrt(err2) / n; }  // the mean of n independent values
};

struct Setting {
  std::vector<std::string> key;                                  // setting keys' values
  std::map<std::string, std::map<std::string, Value>> points;    // physical point -> observable -> seeds
  std::map<std::string, const RunView*> spec_of;                 // physical point -> one of its runs
  Value cost;
  int runs = 0;
};

bool finished(const RunView& r) { return (r.row.state == "done" || r.row.state == "not_steady") && !r.stats.empty(); }

// The observables a set has values for.
std::vector<std::string> observables_of(const BenchmarkSet& s) {
  if (!s.model.empty()) return {s.observable};
  std::vector<std::string> o;
  for (auto& e : s.entries)
    if (std::find(o.begin(), o.end(), e.observable) == o.end()) o.push_back(e.observable);
  return o;
}

const BenchmarkSet& choose_set(const std::vector<RunView>& v, const std::vector<BenchmarkSet>& b, const std::string& name) {
  if (!name.empty()) return require_benchmark(b, name);
  for (auto* s : resolved_preference(b))
    for (auto& r : v)
      if (finished(r) && !references_for(*s, r.spec).empty()) return *s;
  std::string sets;
  for (auto* s : resolved_preference(b)) sets += (sets.empty() ? "" : ", ") + s->name;
  throw UsageError(fmt::format("no resolved_simulation set ({}) matches a finished run of this campaign (match keys: "
                               "suspension.solids_fraction, re_inf, density_ratio); name one with --benchmark SET",
                               sets.empty() ? "none in the benchmark directory" : sets));
}

std::string pct(double x, int sig = 3) { return std::isfinite(x) ? fmt_num(100 * x, sig) : ""; }

}  // namespace

Weights default_weights() { return {{"us", 1}, {"ux", 1}, {"uyz", 1}, {"upx", 1}, {"upyz", 1}}; }

Weights parse_weights(const std::string& text) {
  Weights w;
  for (auto& item : split(text, ',')) {
    const std::string t = trim(item);
    if (t.empty()) continue;
    const auto eq = t.find('=');
    const std::string o = trim(t.substr(0, eq));
    if (std::find(observables().begin(), observables().end(), o) == observables().end()) {
      std::string all;
      for (auto& x : observables()) all += (all.empty() ? "" : ", ") + x;
      throw UsageError(fmt::format("--weights: unknown observable '{}' (did you mean '{}'? allowed: {})", o,
                                   closest(o, observables()), all));
    }
    double x = NAN;
    try {
      std::size_t pos = 0;
      const std::string num = eq == std::string::npos ? "" : trim(t.substr(eq + 1));
      x = std::stod(num, &pos);
      if (pos != num.size()) x = NAN;
    } catch (...) {
    }
    if (!std::isfinite(x) || x < 0)
      throw UsageError(fmt::format("--weights: '{}': give OBSERVABLE=WEIGHT with a weight >= 0 (e.g. us=1,upx=0.5)", t));
    if (std::any_of(w.begin(), w.end(), [&](auto& p) { return p.first == o; }))
      throw UsageError(fmt::format("--weights: '{}' is given twice", o));
    w.push_back({o, x});
  }
  if (std::none_of(w.begin(), w.end(), [](auto& p) { return p.second > 0; }))
    throw UsageError(fmt::format("--weights '{}': give at least one weight > 0 (e.g. us=1,ux=1)", text));
  return w;
}

Calibration calibrate(const std::vector<RunView>& v, const std::vector<BenchmarkSet>& b, const std::string& benchmark,
                      const Weights& weights) {
  if (std::none_of(v.begin(), v.end(), finished))
    throw UsageError(fmt::format("no finished run (done or not_steady, with statistics) to calibrate ({})", state_counts(v)));
  Calibration c;
  const BenchmarkSet& set = choose_set(v, b, benchmark);
  c.set = set.name;
  const auto has = observables_of(set);
  for (auto& [o, w] : weights) {
    if (!(w > 0)) continue;
    if (std::find(has.begin(), has.end(), o) != has.end()) c.weights.push_back({o, w});
    else c.left_out.push_back(o);
  }
  if (c.weights.empty())
    throw UsageError(fmt::format("benchmark set '{}' has none of the weighted observables; it has: {} (choose with "
                                 "--weights, e.g. --weights {}=1)", set.name, fmt::join(has, ", "), has.front()));
  // Setting keys: resolution and kernel width first, then the other non-physical swept keys.
  std::vector<std::string> skeys{kRes, kLam}, physical;
  for (auto& k : swept_keys(v)) {
    if (k.starts_with("suspension.")) physical.push_back(k);
    else if (k != "run.seed" && k != kRes && k != kLam) skeys.push_back(k);
  }
  std::vector<Setting> settings;
  for (auto& r : v) {
    if (!finished(r)) continue;
    std::vector<std::string> key;
    for (auto& k : skeys) key.push_back(r.value(k));
    auto it = std::find_if(settings.begin(), settings.end(), [&](auto& s) { return s.key == key; });
    if (it == settings.end()) settings.push_back({key, {}, {}, {}, 0}), it = settings.end() - 1;
    std::string point;
    for (auto& k : physical) point += r.value(k) + "|";
    it->spec_of.emplace(point, &r);
    for (auto& [o, w] : c.weights)
      if (auto* s = r.stat(o)) it->points[point][o].add(s->mean, s->err);
    if (double k = core_s_per_d_over_u_inf(r); std::isfinite(k)) it->cost.add(k, 0);
    ++it->runs;
  }
  std::sort(settings.begin(), settings.end(), [](const Setting& x, const Setting& y) {
    if (x.key[0] != y.key[0]) return num({{"k", x.key[0]}}, "k") < num({{"k", y.key[0]}}, "k");
    if (std::vector(x.key.begin() + 2, x.key.end()) != std::vector(y.key.begin() + 2, y.key.end())) return x.key < y.key;
    return num({{"k", x.key[1]}}, "k") < num({{"k", y.key[1]}}, "k");
  });
  c.table.columns = skeys;
  c.table.columns.insert(c.table.columns.end(), {"runs", "points", "core_s_per_d_over_u_inf", "norm_pct", "norm_err_pct"});
  for (auto& [o, w] : c.weights) c.table.columns.push_back("dev_" + o + "_pct");
  c.table.columns.insert(c.table.columns.end(), {"best", "benchmark", "weights", "note"});
  std::string wtext;
  for (auto& [o, w] : c.weights) wtext += fmt::format("{}{}={}", wtext.empty() ? "" : ",", o, w);
  std::vector<double> norms;
  for (auto& s : settings) {
    double sum = 0, wsum = 0, var = 0;  // sum w d^2, sum w, sum (w d sigma_d)^2
    std::map<std::string, Value> dev;
    std::map<std::string, int> missing;
    for (auto& [point, obs] : s.points) {
      for (auto& [o, w] : c.weights) {
        auto run = obs.find(o);
        auto ref = run == obs.end() ? std::nullopt : reference_for(set, s.spec_of.at(point)->spec, o);
        if (!ref || ref->value == 0) {
          ++missing[o];
          continue;
        }
        const double x = run->second.m(), d = (x - ref->value) / ref->value;
        const double sd = std::hypot(run->second.e(), x / ref->value * ref->error) / std::abs(ref->value);
        sum += w * d * d, wsum += w, var += std::pow(w * d * sd, 2);
        dev[o].add(d, 0);
      }
    }
    const double norm = wsum > 0 ? std::sqrt(sum / wsum) : NAN;
    norms.push_back(norm);
    std::vector<std::string> row = s.key;
    row.insert(row.end(), {std::to_string(s.runs), std::to_string(s.points.size()),
                           s.cost.n ? fmt_num(s.cost.m(), 4) : "", pct(norm),
                           norm > 0 ? pct(std::sqrt(var) / (wsum * norm)) : ""});
    for (auto& [o, w] : c.weights) row.push_back(dev.count(o) ? pct(dev[o].m()) : "");
    std::string note;
    for (auto& [o, n] : missing) note += fmt::format("{}{} missing at {} point(s)", note.empty() ? "" : "; ", o, n);
    row.insert(row.end(), {"", set.name, wtext, note});
    c.table.add(row);
  }
  // The argmin per group: the same setting keys but lambda/d.
  const int best = c.table.col("best");
  for (std::size_t i = 0; i < settings.size(); ++i) {
    bool is_best = std::isfinite(norms[i]);
    for (std::size_t j = 0; j < settings.size() && is_best; ++j) {
      bool same_group = settings[j].key[0] == settings[i].key[0] &&
                        std::equal(settings[j].key.begin() + 2, settings[j].key.end(), settings[i].key.begin() + 2);
      if (j != i && same_group && std::isfinite(norms[j]) && (norms[j] < norms[i] || (norms[j] == norms[i] && j < i)))
        is_best = false;
    }
    if (is_best) c.table.rows[i][best] = "yes";
  }
  return c;
}

std::string calibrate_headline(const Calibration& c) {
  std::string w;
  for (auto& [o, x] : c.weights) w += fmt::format("{}{} {}", w.empty() ? "" : ", ", o, x);
  std::string s = fmt::format(
      "norm: weighted RMS of the relative deviations, sqrt(sum w_o d_o^2 / sum w_o), d_o = (value - reference) / reference,\n"
      "      over the observables o and the physical points (seeds averaged first); dimensionless, printed in %.\n"
      "weights (dimensionless): {} against benchmark set {}{}\n", w, c.set,
      c.left_out.empty() ? "" : fmt::format(" (weighted but not in the set, left out: {})", fmt::join(c.left_out, ", ")));
  const Table& t = c.table;
  const int res = t.col(kRes), lam = t.col(kLam), norm = t.col("norm_pct"), err = t.col("norm_err_pct"),
            cost = t.col("core_s_per_d_over_u_inf"), best = t.col("best");
  int n = 0;
  for (auto& r : t.rows) {
    if (r[best] != "yes") continue;
    std::string group = "d/Delta = " + r[res];  // and the other setting keys, between lambda/d and runs
    for (int i = lam + 1; i < t.col("runs"); ++i) group += fmt::format(", {} = {}", t.columns[i], r[i]);
    s += fmt::format("best at {}: lambda/d = {} (norm {}%, {} core-s per d/u_inf)\n", group, r[lam],
                       value_pm(std::stod(r[norm]), r[err].empty() ? NAN : std::stod(r[err])),
                       r[cost].empty() ? "?" : r[cost]);
    ++n;
  }
  if (n == 0) s += "No setting has a norm yet: no finished run has the weighted observables at a point of the set.\n";
  return s;
}

Table calibrate_view(const Calibration& c) {
  const Table& t = c.table;
  Table v;
  std::vector<int> idx;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    const std::string& col = t.columns[i];
    if (col == "norm_err_pct" || col == "benchmark" || col == "weights") continue;
    std::string name = col == "core_s_per_d_over_u_inf" ? "core_s per d/u_inf" : col == "norm_pct" ? "norm_%" : col;
    if (name.starts_with("dev_")) name = name.substr(0, name.size() - 4) + "_%";
    v.columns.push_back(name.substr(name.rfind('.') + 1));
    idx.push_back(static_cast<int>(i));
  }
  const int norm = t.col("norm_pct"), err = t.col("norm_err_pct");
  for (auto& r : t.rows) {
    std::vector<std::string> row;
    for (int i : idx)
      row.push_back(i == norm && !r[i].empty() ? value_pm(std::stod(r[i]), r[err].empty() ? NAN : std::stod(r[err])) : r[i]);
    v.add(row);
  }
  return v;
}

std::string calibrate_legend() {
  return "norm_%: the norm in % ± its standard error (from the runs' and the references' errors); dev_<obs>_%: (value -\n"
         "reference) / reference in %, mean over the points; core_s per d/u_inf: CPU core-seconds per unit of simulated\n"
         "time; best: the smallest norm of its d/Delta. Every column: --format md|csv|json.\n";
}

}  // namespace slurry::pipe
