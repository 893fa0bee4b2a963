#include "views.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "util.hpp"

namespace slurry::pipe {

namespace {

double to_num(const std::string& s) {
  if (s.empty()) return NAN;
  if (s == "inf") return INFINITY;
  try {
    return std::stod(s);
  } catch (...) {
    return NAN;
  }
}

std::string cell(const Table& t, const std::vector<std::string>& row, const std::string& col) {
  int i = t.col(col);
  return i >= 0 && static_cast<std::size_t>(i) < row.size() ? row[i] : "";
}

// The smallest velocity / u_inf a fluctuation level resolves: the solver computes u' as
// sqrt(<u^2> - <u>^2), whose round-off is ~sqrt(eps) |<u>| ~ 1.5e-8 for |<u>| ~ 1 (a uniform-mapping
// run reports u'px ~ 1.6e-8 where it is 0). 100 times that floor.
constexpr double kResolvedVelocity = 1e-6;

std::string short_key(const std::string& k) { return k.substr(k.rfind('.') + 1); }

// Cuts a note to `n` characters, marking the cut.
std::string clip(const std::string& s, std::size_t n) { return s.size() <= n ? s : s.substr(0, n - 3) + "..."; }

}  // namespace

std::string value_pm(double value, double err) {
  if (!std::isfinite(value)) return std::isnan(value) ? "" : fmt::format("{}", value);
  if (!std::isfinite(err) || err < 0) return fmt_num(value, 4);
  if (err == 0) return fmt_num(value, 4) + " ± 0";
  int e = static_cast<int>(std::floor(std::log10(err)));
  // One significant digit, two where the first is 1 (0.0012 keeps 0.0012, not 0.001).
  if (err / std::pow(10.0, e) < 1.95) --e;
  double q = std::round(err / std::pow(10.0, e)) * std::pow(10.0, e);
  const int decimals = std::max(0, -e);
  if (decimals > 6) {  // a small number: one power of ten for both, "(1.62087 ± 0.00005)e-8"
    int x = value != 0 ? static_cast<int>(std::floor(std::log10(std::abs(value)))) : e;
    x = std::max(x, e);
    double scale = std::pow(10.0, x);
    return fmt::format("({:.{}f} ± {:.{}f})e{}", value / scale, x - e, q / scale, x - e, x);
  }
  if (e > 0) {
    double scale = std::pow(10.0, e);
    return fmt::format("{:.0f} ± {:.0f}", std::round(value / scale) * scale, q);
  }
  return fmt::format("{:.{}f} ± {:.{}f}", value, decimals, q, decimals);
}

std::string run_note(const RunView& r, std::size_t max_chars) {
  const std::string& st = r.row.state;
  if (st != "done" && st != "not_steady") return clip(r.row.reason, max_chars);
  if (st == "not_steady") {
    auto* us = r.stat("us") ? r.stat("us") : r.stat("power_number");  // the box's key observable, or the tank's
    return clip(us ? fmt::format("n_eff {:.1f} < 20: run longer", us->n_eff) : r.row.reason, max_chars);
  }
  // The most telling flag over the observables, with how many observables carry it. Left out:
  // observables below kResolvedVelocity, whose error estimates compare round-off with round-off.
  for (const char* flag : {"not_steady", "err_mismatch", "short_window"}) {
    std::vector<std::string> obs;
    for (auto& [o, s] : r.stats)
      for (auto& f : split(s.flags, ','))
        if (f == flag && !(std::abs(s.mean) < kResolvedVelocity && s.err < kResolvedVelocity)) obs.push_back(o);
    if (obs.empty()) continue;
    std::string what = std::string(flag) == "not_steady" ? "not steady" : std::string(flag) == "err_mismatch" ? "errors disagree" : "short window";
    std::string list = obs.size() <= 2 ? obs[0] + (obs.size() == 2 ? "," + obs[1] : "") : fmt::format("{} obs.", obs.size());
    return clip(fmt::format("{} ({})", what, list), max_chars);
  }
  return "";
}

Table results_view(const Table& full, const std::vector<RunView>& v) {
  std::map<std::string, const RunView*> by_id;
  for (auto& r : v) by_id[r.row.id] = &r;
  // the tank's table (results_table of a tank campaign) leads with the power number
  const bool tank = full.col("power_number") >= 0;
  const std::string first = tank ? "power_number" : "us";
  const std::vector<std::string> shown = tank ? std::vector<std::string>{"power_number", "suspended_fraction", "cloud_height"}
                                              : std::vector<std::string>{"us", "upx", "upyz"};
  std::vector<std::string> keys;
  for (std::size_t i = 2; i < full.columns.size() && full.columns[i] != first; ++i) keys.push_back(full.columns[i]);
  Table t;
  t.columns = {"run", "status"};
  for (auto& k : keys) t.columns.push_back(short_key(k));
  for (auto& o : shown) t.columns.push_back(tank && o == "power_number" ? "Np" : o);
  t.columns.insert(t.columns.end(), {"n_eff", "core_s", "note"});
  for (auto& row : full.rows) {
    std::string id = cell(full, row, "run");
    std::vector<std::string> out{id.substr(0, 8), cell(full, row, "status")};
    for (auto& k : keys) out.push_back(cell(full, row, k));
    for (auto& o : shown)
      out.push_back(value_pm(to_num(cell(full, row, o)), to_num(cell(full, row, std::string(o) + "_err"))));
    double ne = to_num(cell(full, row, "n_eff")), cs = to_num(cell(full, row, "core_seconds"));
    out.push_back(std::isfinite(ne) ? fmt::format("{:.0f}", ne) : "");
    out.push_back(std::isfinite(cs) ? fmt_num(cs, 3) : "");
    auto it = by_id.find(id);
    out.push_back(it == by_id.end() ? "" : run_note(*it->second));
    t.add(out);
  }
  return t;
}

std::string results_legend(bool tank) {
  if (tank)
    return "Np: power number 2 pi T / (rho n^2 D^5); suspended_fraction: particles more than d/2 above the initial bed;\n"
           "  cloud_height: 95% of the solids below it, / H; all dimensionless, ± one standard error over the window of Np\n"
           "  (the bed's observables drift while it erodes: their flags say not steady). n_eff: effective samples of Np.\n"
           "core_s: CPU core-seconds. Every column: --all, --columns a,b,c, --format csv|json; the report draws them\n"
           "  against revolutions (campaign report).\n";
  return "us: superficial slip velocity; upx, upyz: particle velocity fluctuations along and across gravity;\n"
         "  all / u_inf (dimensionless), ± one standard error. n_eff: effective samples of us in its quasi-steady window.\n"
         "core_s: CPU core-seconds. note: why a run did not finish, or a flag (short window: under 50 autocorrelation\n"
         "  times, so the error is itself uncertain; errors disagree: batch means and autocorrelation differ by over 2x).\n"
         "Every column: --all, --columns a,b,c, --format csv|json.\n";
}

Table select_columns(const Table& full, const std::string& columns) {
  Table t;
  std::vector<int> idx;
  for (auto& c : split(columns, ',')) {
    std::string name = trim(c);
    if (name.empty()) continue;
    int i = full.col(name);
    if (i < 0)
      throw UsageError(fmt::format("--columns: unknown column '{}' (did you mean '{}'? --all lists every column)", name,
                                   closest(name, full.columns)));
    t.columns.push_back(name);
    idx.push_back(i);
  }
  if (idx.empty()) throw UsageError("--columns: name at least one column, e.g. --columns run,status,us,us_err");
  for (auto& r : full.rows) {
    std::vector<std::string> row;
    for (int i : idx) row.push_back(static_cast<std::size_t>(i) < r.size() ? r[i] : "");
    t.add(row);
  }
  return t;
}

std::string state_counts(const std::vector<RunView>& v) {
  static const std::vector<std::string> order{"done", "not_steady", "running", "pending", "interrupted", "cancelled",
                                              "diverged", "failed"};
  std::map<std::string, int> n;
  for (auto& r : v) n[r.row.state]++;
  std::string s;
  for (auto& st : order)
    if (n.count(st)) s += fmt::format("{}{} {}", s.empty() ? "" : ", ", n[st], st);
  for (auto& [st, k] : n)
    if (std::find(order.begin(), order.end(), st) == order.end()) s += fmt::format("{}{} {}", s.empty() ? "" : ", ", k, st);
  return fmt::format("{} run{}: {}", v.size(), v.size() == 1 ? "" : "s", s.empty() ? "none" : s);
}

std::string compare_headline(const Table& c) {
  struct Agg {
    int rows = 0, with_z = 0, within = 0;
    double worst = 0;
    std::string worst_run;
  };
  std::map<std::string, Agg> by;  // "benchmark observable"
  std::vector<std::string> order;
  for (auto& r : c.rows) {
    std::string key = cell(c, r, "benchmark") + " " + cell(c, r, "observable");
    if (!by.count(key)) order.push_back(key);
    Agg& a = by[key];
    ++a.rows;
    double z = to_num(cell(c, r, "z")), dev = to_num(cell(c, r, "deviation_pct"));
    if (std::isfinite(z)) ++a.with_z, a.within += std::abs(z) <= 2;
    if (std::isfinite(dev) && std::abs(dev) >= std::abs(a.worst)) a.worst = dev, a.worst_run = cell(c, r, "run").substr(0, 8);
  }
  if (order.empty()) return "No benchmark value matches the parameters of these runs.\n";
  std::string s;
  for (auto& k : order) {
    auto& a = by[k];
    if (a.with_z > 0) s += fmt::format("{}: {} of {} run(s) within 2 standard errors", k, a.within, a.with_z);
    if (a.with_z < a.rows)
      s += fmt::format("{}{} run(s) exact, as is the reference (no error to weigh)", a.with_z > 0 ? ", " : k + ": ", a.rows - a.with_z);
    if (!a.worst_run.empty()) s += fmt::format("; largest deviation {:+.3g}% (run {})", a.worst, a.worst_run);
    s += "\n";
  }
  return s;
}

Table compare_view(const Table& c, const std::vector<std::string>& keys) {
  Table t;
  t.columns = {"run"};
  for (auto& k : keys) t.columns.push_back(short_key(k));
  t.columns.insert(t.columns.end(), {"benchmark", "obs", "value", "reference", "dev_%", "z", "note"});
  for (auto& r : c.rows) {
    std::vector<std::string> row{cell(c, r, "run").substr(0, 8)};
    for (auto& k : keys) row.push_back(cell(c, r, k));
    row.insert(row.end(), {cell(c, r, "benchmark"), cell(c, r, "observable"),
                           value_pm(to_num(cell(c, r, "value")), to_num(cell(c, r, "err"))),
                           value_pm(to_num(cell(c, r, "reference")), to_num(cell(c, r, "ref_err"))),
                           cell(c, r, "deviation_pct"), cell(c, r, "z"), clip(cell(c, r, "note"), 30)});
    t.add(row);
  }
  return t;
}

std::string cost_headline(const Table& c) {
  std::vector<std::string> keys;
  for (auto& col : c.columns) {
    if (col == "runs") break;
    keys.push_back(col);
  }
  auto setting = [&](const std::vector<std::string>& r) {
    std::string s;
    for (auto& k : keys) s += fmt::format("{}{}={}", s.empty() ? "" : " ", short_key(k), cell(c, r, k));
    return s.empty() ? std::string("the one setting") : s;
  };
  auto err = [&](const std::vector<std::string>& r) {
    double e = to_num(cell(c, r, "err_vs_benchmark_pct"));
    return std::isfinite(e) ? e : to_num(cell(c, r, "err_vs_finest_pct"));
  };
  const std::vector<std::string>* cheap = nullptr;
  const std::vector<std::string>* best = nullptr;
  for (auto& r : c.rows) {
    if (cell(c, r, "pareto") != "yes") continue;
    double k = to_num(cell(c, r, "core_s_per_d_over_u_inf"));
    if (!cheap || k < to_num(cell(c, *cheap, "core_s_per_d_over_u_inf"))) cheap = &r;
    if (!best || std::abs(err(r)) < std::abs(err(*best))) best = &r;
  }
  if (!cheap) return "No finished setting has an error to weigh against its cost yet.\n";
  auto line = [&](const char* what, const std::vector<std::string>& r) {
    std::string bench = cell(c, r, "benchmark");
    bool vs_bench = std::isfinite(to_num(cell(c, r, "err_vs_benchmark_pct")));
    return fmt::format("{}: {}: {} core-s per d/u_inf, us/u_inf {}, error {:+.1f}% against {}\n", what, setting(r),
                       cell(c, r, "core_s_per_d_over_u_inf"), value_pm(to_num(cell(c, r, "us")), to_num(cell(c, r, "us_err"))),
                       err(r), vs_bench ? bench : std::string("the finest setting"));
  };
  std::string s = line("cheapest on the Pareto front", *cheap);
  if (best != cheap) s += line("most accurate", *best);
  return s;
}

Table cost_view(const Table& c) {
  std::vector<std::string> keys;  // the setting keys: the columns before "runs"
  for (auto& col : c.columns) {
    if (col == "runs") break;
    keys.push_back(col);
  }
  Table t;
  for (auto& k : keys) t.columns.push_back(short_key(k));
  t.columns.insert(t.columns.end(), {"runs", "core_s per d/u_inf", "us", "benchmark", "err_%", "vs_finest_%", "pareto"});
  for (auto& r : c.rows) {
    std::vector<std::string> row;
    for (auto& k : keys) row.push_back(cell(c, r, k));
    row.insert(row.end(), {cell(c, r, "runs"), cell(c, r, "core_s_per_d_over_u_inf"),
                           value_pm(to_num(cell(c, r, "us")), to_num(cell(c, r, "us_err"))), cell(c, r, "benchmark"),
                           cell(c, r, "err_vs_benchmark_pct"), cell(c, r, "err_vs_finest_pct"),
                           cell(c, r, "pareto") == "yes" ? "yes" : (cell(c, r, "finest") == "yes" ? "finest" : "")});
    t.add(row);
  }
  return t;
}

}  // namespace slurry::pipe

namespace slurry::pipe {

std::string status_hint(const std::string& campaign, const std::vector<RunView>& v) {
  std::map<std::string, int> n;
  for (auto& r : v) n[r.row.state]++;
  std::string s;
  auto add = [&](const std::string& what) { s += (s.empty() ? "next: " : "\n      ") + what; };
  if (n["running"]) add(fmt::format("`campaign status {} --watch` follows the {} running run(s)", campaign, n["running"]));
  if (n["pending"] + n["interrupted"] + n["cancelled"])
    add(fmt::format("`campaign resume {}` runs the {} unfinished run(s) (interrupted ones from their restart file)", campaign,
                    n["pending"] + n["interrupted"] + n["cancelled"]));
  if (n["failed"] + n["diverged"])
    add(fmt::format("`campaign show RUN` says why {} run(s) failed or diverged; `campaign retry {} --failed` runs failed ones again",
                    n["failed"] + n["diverged"], campaign));
  if (n["not_steady"])
    add(fmt::format("`campaign resume {} --until-error 2%` extends the {} run(s) not steady by their end", campaign, n["not_steady"]));
  if (n["done"] + n["not_steady"])
    add(fmt::format("`campaign results {0}`, `campaign compare {0}`,\n      `campaign cost {0}`, `campaign report {0}`", campaign));
  return s;
}

}  // namespace slurry::pipe

namespace slurry::pipe {

Table drop_empty_columns(const Table& t, const std::vector<std::string>& candidates) {
  std::vector<std::string> keep;
  for (std::size_t i = 0; i < t.columns.size(); ++i) {
    bool empty = std::find(candidates.begin(), candidates.end(), t.columns[i]) != candidates.end();
    for (auto& r : t.rows) empty = empty && (i >= r.size() || r[i].empty());
    if (!empty) keep.push_back(t.columns[i]);
  }
  std::string list;
  for (auto& k : keep) list += (list.empty() ? "" : ",") + k;
  return keep.size() == t.columns.size() ? t : select_columns(t, list);
}

}  // namespace slurry::pipe

namespace slurry::pipe {

Table terminal_names(Table t) {
  int run = t.col("run");
  for (auto& r : t.rows)
    if (run >= 0 && static_cast<std::size_t>(run) < r.size()) r[run] = r[run].substr(0, 8);
  for (auto& c : t.columns)
    if (c.find('.') != std::string::npos) c = short_key(c);
  return t;
}

}  // namespace slurry::pipe
