#include "benchmarks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "util.hpp"

namespace slurry::pipe {

double a3_uniform_mapping(double phi, double re_inf, double beta, bool interstitial) {
  const double rhs0 = std::pow(1 - phi, beta + 2) * (1 + 0.15 * std::pow(re_inf, 0.687));
  auto f = [&](double x) {
    double re = x * re_inf, re_eff = interstitial ? re / (1 - phi) : re;
    return x - rhs0 / (1 + 0.15 * std::pow(re_eff, 0.687));
  };
  // f is increasing in x; f(0) < 0, f(1) >= 0 for phi > 0.
  double lo = 0, hi = 1;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    double m = 0.5 * (lo + hi);
    (f(m) > 0 ? hi : lo) = m;
  }
  return 0.5 * (lo + hi);
}

double richardson_zaki_n(double re) {
  if (re < 0.2) return 4.65;
  if (re < 1) return 4.35 * std::pow(re, -0.03);
  if (re < 200) return 4.45 * std::pow(re, -0.1);
  if (re < 500) return 4.45 * std::pow(re, -0.1);
  return 2.39;
}

double rowe_n(double re) {
  double r = std::pow(re, 0.75);
  return (4.7 + 0.41 * r) / (1 + 0.175 * r);
}

double garside_al_dibouni(double phi, double re) {
  double eps = 1 - phi;
  double A = std::pow(eps, 4.14);
  double B = eps <= 0.85 ? 0.8 * std::pow(eps, 1.28) : std::pow(eps, 2.65);
  return (A + 0.06 * re * B) / (1 + 0.06 * re);
}

namespace {

std::map<std::string, std::string> read_match(const YAML::Node& n, const std::string& file) {
  std::map<std::string, std::string> m;
  if (!n) return m;
  if (!n.IsMap()) throw SpecError(where(n, file) + ": match/applies must be a map key path -> value");
  for (auto it : n) {
    std::string k = key_name(it.first, file);
    m[k] = RunSchema::get().check(k, it.second, where(it.second, file));
  }
  return m;
}

bool same(const std::string& a, const std::string& b, double tol) {
  if (a == b) return true;
  FlatSpec x{{"k", a}}, y{{"k", b}};
  double u = num(x, "k"), v = num(y, "k");
  if (std::isnan(u) || std::isnan(v)) return false;
  if (std::isinf(u) || std::isinf(v)) return u == v;
  return std::abs(u - v) <= tol * std::max(std::abs(u), std::abs(v));
}

// Unknown keys of a map (the set or one entry) -> SpecError naming the closest allowed key.
void check_keys(const YAML::Node& n, const std::vector<std::string>& allowed, const char* what, const std::string& file) {
  if (!n.IsMap()) throw SpecError(fmt::format("{}: a {} must be a map of keys ({} ...)", where(n, file), what, allowed[0]));
  for (auto it : n) {
    std::string k = key_name(it.first, file);
    if (std::find(allowed.begin(), allowed.end(), k) == allowed.end())
      throw SpecError(fmt::format("{}: unknown {} key '{}' (did you mean '{}'?)", where(it.first, file), what, k,
                                  closest(k, allowed)));
  }
}

bool matches(const std::map<std::string, std::string>& m, const FlatSpec& spec, double tol) {
  for (auto& [k, v] : m) {
    auto it = spec.find(k);
    if (it == spec.end() || !same(it->second, v, tol)) return false;
  }
  return true;
}

}  // namespace

BenchmarkSet parse_benchmark(const std::string& text, const std::string& file) {
  YAML::Node r = YAML::Load(text);
  BenchmarkSet b;
  b.file = file;
  static const std::vector<std::string> allowed{"name", "kind", "description", "source", "model", "observable",
                                                "definition", "rel_error", "applies", "validity", "entries",
                                                "match_rel_tol"};
  static const std::vector<std::string> entry_keys{"match", "observable", "value", "error", "definition", "source",
                                                   "n_eff", "run", "spec", "spec_hash", "solver_version", "command", "flags"};
  check_keys(r, allowed, "benchmark", file);
  b.name = r["name"].as<std::string>();
  b.kind = r["kind"].as<std::string>("");
  b.description = r["description"].as<std::string>("");
  b.source = r["source"].as<std::string>("");
  b.model = r["model"].as<std::string>("");
  b.observable = r["observable"].as<std::string>("us");
  b.definition = r["definition"].as<std::string>("");
  b.rel_error = r["rel_error"].as<double>(0.0);
  b.match_rel_tol = r["match_rel_tol"].as<double>(1e-6);
  b.applies = read_match(r["applies"], file);
  if (auto v = r["validity"])
    for (auto it : v) {
      std::string k = key_name(it.first, file);
      RunSchema::get().require(k, where(it.first, file));
      b.validity[k] = {it.second[0].as<double>(), it.second[1].as<double>()};
    }
  if (auto e = r["entries"])
    for (auto x : e) {
      check_keys(x, entry_keys, "entry", file);
      if (!x["value"]) throw SpecError(where(x, file) + ": entry without 'value' (the reference value, a number)");
      BenchEntry be;
      be.observable = x["observable"].as<std::string>(b.observable);
      be.value = x["value"].as<double>();
      be.error = x["error"].as<double>(0.0);
      be.definition = x["definition"].as<std::string>(b.definition);
      be.source = x["source"].as<std::string>(b.source);
      be.match = read_match(x["match"], file);
      be.n_eff = x["n_eff"].as<double>(NAN);
      be.run = x["run"].as<std::string>("");
      be.spec = x["spec"].as<std::string>("");
      be.spec_hash = x["spec_hash"].as<std::string>("");
      be.solver_version = x["solver_version"].as<std::string>("");
      be.command = x["command"].as<std::string>("");
      be.flags = x["flags"].as<std::string>("");
      b.entries.push_back(be);
    }
  if (!b.model.empty() && b.model != "a3_uniform_mapping" && b.model != "richardson_zaki" &&
      b.model != "rowe" && b.model != "garside_al_dibouni")
    throw SpecError(file + ": unknown model '" + b.model + "'");
  return b;
}

std::vector<BenchmarkSet> load_benchmarks(const std::string& dir) {
  std::vector<BenchmarkSet> out;
  std::vector<std::string> files;
  std::error_code ec;
  for (auto& e : std::filesystem::directory_iterator(dir, ec))
    if (e.path().extension() == ".yaml") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  for (auto& f : files) out.push_back(parse_benchmark(read_file(f), f));
  return out;
}

std::string default_benchmark_dir() {
  if (const char* e = std::getenv("SLURRY_BENCHMARKS")) return e;
  return std::string(SLURRY_SOURCE_DIR) + "/reports/benchmarks";
}

std::optional<Reference> reference_for(const BenchmarkSet& b, const FlatSpec& spec, const std::string& observable) {
  std::optional<Reference> out;
  double sum = 0, err2 = 0;
  int n = 0;
  for (auto& ref : references_for(b, spec)) {
    if (ref.observable != observable) continue;
    if (!out) out = ref;
    else if (out->run != ref.run) out->run.clear();  // several runs: no single one to name
    sum += ref.value, err2 += ref.error * ref.error, ++n;
  }
  if (out) out->value = sum / n, out->error = std::sqrt(err2) / n;
  return out;
}

bool computed_by_this_project(const BenchmarkSet& b) {
  std::string s = b.source;
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s.find("slurry") != std::string::npos;
}

std::vector<const BenchmarkSet*> resolved_preference(const std::vector<BenchmarkSet>& b) {
  auto rank = [](const BenchmarkSet& s) { return computed_by_this_project(s) ? 0 : s.name == "paper_resolved" ? 1 : 2; };
  std::vector<const BenchmarkSet*> out;
  for (auto& s : b)
    if (s.kind == "resolved_simulation") out.push_back(&s);
  std::stable_sort(out.begin(), out.end(), [&](auto* x, auto* y) {
    return rank(*x) != rank(*y) ? rank(*x) < rank(*y) : x->name < y->name;
  });
  return out;
}

std::optional<Reference> preferred_resolved_reference(const std::vector<BenchmarkSet>& b, const FlatSpec& spec,
                                                      const std::string& observable) {
  for (auto* s : resolved_preference(b))
    if (auto r = reference_for(*s, spec, observable)) return r;
  return std::nullopt;
}

std::vector<Reference> references_for(const BenchmarkSet& b, const FlatSpec& spec) {
  std::vector<Reference> out;
  std::string note;
  for (auto& [k, r] : b.validity) {
    double x = num(spec, k);
    if (!(x >= r.first && x <= r.second))
      note += fmt::format("{}{}={} outside [{}, {}]", note.empty() ? "" : "; ", k, fmt_num(x), r.first, r.second);
  }
  if (b.model.empty()) {
    for (auto& e : b.entries)
      if (matches(e.match, spec, b.match_rel_tol))
        out.push_back({b.name, b.kind, e.observable, e.definition, e.source, note, e.value, e.error, e.run});
    return out;
  }
  if (!matches(b.applies, spec, b.match_rel_tol)) return out;
  double phi = num(spec, "suspension.solids_fraction"), re = num(spec, "suspension.re_inf");
  double v = 0;
  std::string def = b.definition;
  if (b.model == "a3_uniform_mapping") {
    bool inter = spec.at("physics.drag.reynolds") == "interstitial";
    v = a3_uniform_mapping(phi, re, num(spec, "physics.drag.beta"), inter);
    def += fmt::format(" [Re definition: {}, beta = {}]", spec.at("physics.drag.reynolds"), spec.at("physics.drag.beta"));
  } else if (b.model == "richardson_zaki") {
    v = std::pow(1 - phi, richardson_zaki_n(re));
  } else if (b.model == "rowe") {
    v = std::pow(1 - phi, rowe_n(re));
  } else if (b.model == "garside_al_dibouni") {
    v = garside_al_dibouni(phi, re);
  }
  out.push_back({b.name, b.kind, b.observable, def, b.source, note, v, b.rel_error * v, ""});
  return out;
}

}  // namespace slurry::pipe
