// Schema-driven run-spec validation: unknown keys (with the closest valid name), types, ranges.
#include "io/spec.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>

#include "run_spec_schema.hpp"

namespace slurry {
namespace {

struct KeySchema {
  std::string path, type, unit;
  YAML::Node node;
};

const std::map<std::string, KeySchema>& schema_table() {
  static const std::map<std::string, KeySchema> s = [] {
    std::map<std::string, KeySchema> m;
    YAML::Node root = YAML::Load(schema::kRunSpecSchema);
    for (const auto& kv : root["keys"]) {
      KeySchema k;
      k.path = kv.first.as<std::string>();
      k.node = kv.second;
      k.type = kv.second["type"].as<std::string>();
      k.unit = kv.second["unit"] ? kv.second["unit"].as<std::string>() : "-";
      m[k.path] = k;
    }
    return m;
  }();
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_key(const std::string& key) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& [k, _] : schema_table()) {
    // compare against the full path and against its last component
    std::size_t d = edit_distance(key, k);
    auto dot = k.rfind('.');
    auto kd = key.rfind('.');
    if (dot != std::string::npos)
      d = std::min(d, edit_distance(key.substr(kd == std::string::npos ? 0 : kd + 1), k.substr(dot + 1)) + 1);
    if (d < best_d) best_d = d, best = k;
    // sections (suspension, numerics, physics.drag, ...) are candidates too
    for (auto pos = k.find('.'); pos != std::string::npos; pos = k.find('.', pos + 1)) {
      const std::string sec = k.substr(0, pos);
      const std::size_t ds = edit_distance(key, sec);
      if (ds < best_d) best_d = ds, best = sec;
    }
  }
  return best;
}

bool is_section(const std::string& path) {
  for (const auto& [k, _] : schema_table())
    if (k.rfind(path + ".", 0) == 0) return true;
  return false;
}

std::string where(const YAML::Node& n, const std::string& src) {
  if (!n.Mark().is_null()) return fmt::format("{}:{}:{}: ", src, n.Mark().line + 1, n.Mark().column + 1);
  return src.empty() ? "" : src + ": ";
}

// A map key as text; a key that is itself a map or a list (YAML "? a: b") is refused.
std::string key_name(const YAML::Node& key, const std::string& src) {
  if (!key.IsScalar())
    throw SpecError(fmt::format("{}a key must be a plain name, not a {}", where(key, src),
                                key.IsMap() ? "map" : key.IsSequence() ? "list" : "null"));
  return key.Scalar();
}

std::string range_text(const YAML::Node& s) {
  std::string lo = s["min"] ? "[" + s["min"].as<std::string>()
                 : s["min_exclusive"] ? "(" + s["min_exclusive"].as<std::string>() : "(-inf";
  std::string hi = s["max"] ? s["max"].as<std::string>() + "]"
                 : s["max_exclusive"] ? s["max_exclusive"].as<std::string>() + ")" : "inf)";
  return lo + ", " + hi;
}

// number_triple (suspension.box_shape): a list of three numbers, each in the key's range, given as a
// YAML list or as the text "[a, b, c]" (a --set override); the canonical value is a flow list.
// number_list (tank.snapshot_revolutions): the same with any number of entries, increasing.
YAML::Node check_triple(const KeySchema& k, const YAML::Node& v, const std::string& loc) {
  YAML::Node list = v;
  if (v.IsScalar()) {
    try { list = YAML::Load(v.Scalar()); } catch (const YAML::Exception&) { list = YAML::Node(); }
  }
  auto bad = [&](const std::string& why) {
    YAML::Emitter e;
    e << YAML::Flow << v;
    return SpecError(fmt::format("{}{} = {}: {}", loc, k.path, e.c_str(), why));
  };
  const bool triple = k.type == "number_triple";  // else number_list: any length, increasing
  if (!list.IsSequence() || (triple && list.size() != 3))
    throw bad(triple ? "expected a list of three numbers [lx, ly, lz]" : "expected a list of numbers [a, b, ...]");
  YAML::Node out(YAML::NodeType::Sequence);
  out.SetStyle(YAML::EmitterStyle::Flow);
  const YAML::Node& s = k.node;
  for (const auto& e : list) {
    double x = 0;
    std::size_t pos = 0;
    const std::string text = e.IsScalar() ? e.Scalar() : "";
    try { x = std::stod(text, &pos); } catch (...) { pos = 0; }
    if (text.empty() || pos != text.size() || !std::isfinite(x)) throw bad(triple ? "expected three finite numbers" : "expected finite numbers");
    if ((s["min_exclusive"] && x <= s["min_exclusive"].as<double>()) || (s["min"] && x < s["min"].as<double>()) ||
        (s["max"] && x > s["max"].as<double>()))
      throw bad(fmt::format("each entry must lie in {}", range_text(s)));
    if (!triple && out.size() > 0 && x <= std::stod(out[out.size() - 1].Scalar()))
      throw bad("the entries must increase");
    out.push_back(YAML::Node(fmt::format("{}", x)));
  }
  return out;
}

// Validates one scalar against its schema entry; returns the canonical YAML value.
YAML::Node check_value(const KeySchema& k, const YAML::Node& v, const std::string& loc) {
  const YAML::Node& s = k.node;
  if (k.type == "number_triple" || k.type == "number_list") return check_triple(k, v, loc);
  if (!v.IsScalar())
    throw SpecError(fmt::format("{}{}: expected a {} value, got a {}", loc, k.path, k.type,
                                v.IsMap() ? "map" : v.IsSequence() ? "list" : "null"));
  const std::string text = v.Scalar();
  auto bad_type = [&](const char* what) {
    return SpecError(fmt::format("{}{} = '{}': expected {}", loc, k.path, text, what));
  };
  if (k.type == "boolean") {
    bool b;
    if (!YAML::convert<bool>::decode(v, b)) throw bad_type("true or false");
    return YAML::Node(b);
  }
  if (k.type == "enum" || k.type == "string") {
    if (k.type == "enum") {
      std::vector<std::string> vals = s["values"].as<std::vector<std::string>>();
      if (std::find(vals.begin(), vals.end(), text) == vals.end()) {
        std::string all;
        for (auto& x : vals) all += (all.empty() ? "" : ", ") + x;
        throw SpecError(fmt::format("{}{} = '{}': allowed values are {}", loc, k.path, text, all));
      }
    }
    return YAML::Node(text);
  }
  double x;
  if (k.type == "number_or_inf" && (text == "inf" || text == ".inf" || text == "infinity"))
    return YAML::Node("inf");
  if (k.type == "number_or_auto" && text == "auto") return YAML::Node("auto");
  if (k.type == "integer") {
    long long i;
    std::size_t pos = 0;
    try { i = std::stoll(text, &pos); } catch (...) { throw bad_type("an integer"); }
    if (pos != text.size()) throw bad_type("an integer");
    x = static_cast<double>(i);
  } else {
    std::size_t pos = 0;
    try { x = std::stod(text, &pos); } catch (...) {
      throw bad_type(k.type == "number_or_inf" ? "a number or inf" : k.type == "number_or_auto" ? "a number or auto" : "a number");
    }
    if (pos != text.size() || !std::isfinite(x))
      throw bad_type(k.type == "number_or_inf" ? "a number or inf" : "a finite number");
  }
  bool ok = true;
  if (s["min"] && x < s["min"].as<double>()) ok = false;
  if (s["min_exclusive"] && x <= s["min_exclusive"].as<double>()) ok = false;
  if (s["max"] && x > s["max"].as<double>()) ok = false;
  if (s["max_exclusive"] && x >= s["max_exclusive"].as<double>()) ok = false;
  if (!ok)
    throw SpecError(fmt::format("{}{} = {}: outside the allowed range {}{}", loc, k.path, text, range_text(s),
                                k.unit == "-" ? "" : " " + k.unit));
  if (k.type == "integer") return YAML::Node(static_cast<long long>(x));
  return YAML::Node(fmt::format("{}", x));  // shortest round-trip text: 0.35 stays 0.35 in spec.yaml
}

void flatten(const YAML::Node& n, const std::string& prefix, std::map<std::string, YAML::Node>& out,
             std::map<std::string, std::string>& seen, const std::string& src) {
  for (const auto& kv : n) {
    const std::string key = key_name(kv.first, src);
    const std::string path = prefix.empty() ? key : prefix + "." + key;
    if (path == "derived" || path == "solver_version") continue;  // written by the solver itself
    const std::string here = where(kv.first, src);
    // a key given twice (in one map, in two copies of a section, or dotted and nested) is refused
    if (auto it = seen.find(path); it != seen.end())
      throw SpecError(fmt::format("{}duplicate key '{}' (already given{})", here, path,
                                  it->second == "section" ? "" : " at " + it->second));
    if (schema_table().count(path)) {
      out[path] = kv.second;
      seen[path] = here.empty() ? "an earlier line" : here.substr(0, here.size() - 2);
      continue;
    }
    if (is_section(path)) {
      if (!kv.second.IsMap())
        throw SpecError(fmt::format("{}'{}' is a section: it must be a map of keys, not a {}", here, path,
                                    kv.second.IsSequence() ? "list" : "single value"));
      seen.emplace(path, "section");
      flatten(kv.second, path, out, seen, src);
      continue;
    }
    throw SpecError(fmt::format("{}unknown key '{}'; did you mean '{}'?", here, path, closest_key(path)));
  }
}

// Counts the YAML documents in text, stopping at kMaxDocuments (see parse_run_spec).
constexpr std::size_t kMaxDocuments = 64;
struct DocumentCounter : YAML::EventHandler {
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};
std::size_t count_documents(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  std::size_t n = 0;
  while (n < kMaxDocuments && parser.HandleNextDocument(counter)) ++n;
  return n;
}
// The message for yaml-cpp's endless empty documents: point at the first line starting with ','.
std::string endless_documents_message(const std::string& text, const std::string& src) {
  std::size_t line = 1;
  for (std::size_t pos = 0; pos < text.size(); ++line) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    const std::size_t first = text.find_first_not_of(" \t", pos);
    if (first < end && text[first] == ',')
      return fmt::format("{}:{}:{}: YAML syntax error: ',' outside a flow collection ([...] or {{...}})", src, line,
                         first - pos + 1);
    pos = end + 1;
  }
  return fmt::format("{}: YAML syntax error: the parser finds no end of the text (more than {} documents)", src,
                     kMaxDocuments);
}

void set_path(YAML::Node root, const std::string& path, const YAML::Node& v) {
  auto dot = path.find('.');
  if (dot == std::string::npos) {
    root[path] = v;
    return;
  }
  YAML::Node child = root[path.substr(0, dot)];
  set_path(child, path.substr(dot + 1), v);
}

}  // namespace

bool schema_range(const std::string& path, double& lo, double& hi) {
  auto it = schema_table().find(path);
  if (it == schema_table().end()) return false;
  const YAML::Node& s = it->second.node;
  lo = s["min"] ? s["min"].as<double>() : s["min_exclusive"] ? s["min_exclusive"].as<double>() : -INFINITY;
  hi = s["max"] ? s["max"].as<double>() : s["max_exclusive"] ? s["max_exclusive"].as<double>() : INFINITY;
  return true;
}

bool schema_changes_physics(const std::string& path) {
  auto it = schema_table().find(path);
  return it == schema_table().end() || !it->second.node["physics"] || it->second.node["physics"].as<bool>();
}

std::vector<std::string> schema_keys() {
  std::vector<std::string> ks;
  for (const auto& [k, _] : schema_table()) ks.push_back(k);
  return ks;
}

std::string schema_markdown() {
  std::string out = "| key | type | default | allowed | unit | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& [k, ks] : schema_table()) {
    const YAML::Node& s = ks.node;
    std::string allowed;
    if (ks.type == "enum") {
      for (const auto& v : s["values"]) allowed += (allowed.empty() ? "" : ", ") + v.as<std::string>();
    } else if (ks.type == "boolean") {
      allowed = "true, false";
    } else {
      allowed = range_text(s) + (ks.type == "number_or_inf" ? " or inf" : ks.type == "number_or_auto" ? " or auto"
                                 : ks.type == "number_triple" || ks.type == "number_list" ? " each" : "");
    }
    YAML::Emitter def;  // a list default (number_triple) in flow style
    def << YAML::Flow << s["default"];
    out += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k, ks.type, def.c_str(), allowed,
                       ks.unit, s["doc"] ? s["doc"].as<std::string>() : "");
  }
  return out;
}

RunSpec parse_run_spec(const std::string& yaml_text, const std::vector<std::string>& overrides,
                       const std::string& src) {
  YAML::Node user;
  try {
    // Count the documents first, with a cap: yaml-cpp 0.7's YAML::LoadAll never returns on a ','
    // outside a flow collection (a spec holding just "," hung `slurry run` while memory grew),
    // because every HandleNextDocument() call yields one more empty document (found by fuzzing).
    const std::size_t docs = count_documents(yaml_text);
    if (docs >= kMaxDocuments) throw SpecError(endless_documents_message(yaml_text, src));
    if (docs > 1)
      throw SpecError(fmt::format("{}: holds {} YAML documents; a run spec must be a single document", src, docs));
    if (docs == 1) user = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw SpecError(fmt::format("{}:{}:{}: YAML syntax error: {}", src, e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  std::map<std::string, YAML::Node> given;
  std::map<std::string, std::string> seen;
  if (user.IsMap()) flatten(user, "", given, seen, src);
  else if (!user.IsNull()) throw SpecError(fmt::format("{}: a run spec must be a YAML map of keys", src));
  std::map<std::string, std::string> locs;
  for (auto& [k, v] : given) locs[k] = where(v, src);
  for (const auto& o : overrides) {
    auto eq = o.find('=');
    if (eq == std::string::npos)
      throw SpecError(fmt::format("--set '{}': expected key.path=value", o));
    const std::string key = o.substr(0, eq);
    if (!schema_table().count(key))
      throw SpecError(fmt::format("--set: unknown key '{}'; did you mean '{}'?", key, closest_key(key)));
    given[key] = YAML::Node(o.substr(eq + 1));
    locs[key] = "--set: ";
  }
  RunSpec r;
  YAML::Node resolved(YAML::NodeType::Map);
  std::map<std::string, YAML::Node> val;
  for (const auto& [path, k] : schema_table()) {
    YAML::Node v = given.count(path) ? check_value(k, given[path], locs[path]) : YAML::Clone(k.node["default"]);
    val[path] = v;
    set_path(resolved, path, v);
  }
  auto num = [&](const char* p) { return val[p].as<std::string>() == "inf" ? INFINITY : val[p].as<double>(); };
  r.scene = val["scene"].as<std::string>();
  r.solids_fraction = num("suspension.solids_fraction");
  r.density_ratio = num("suspension.density_ratio");
  r.re_inf = num("suspension.re_inf");
  r.d_over_nx = num("suspension.d_over_nx");
  for (int a = 0; a < 3; ++a) r.box_shape[a] = val["suspension.box_shape"][a].as<double>();
  r.resolved_coupling = val["physics.coupling"].as<std::string>() == "resolved";
  r.d_over_dx = num("numerics.d_over_dx");
  r.lambda_over_d = num("numerics.lambda_over_d");
  r.u_inf_auto = val["numerics.u_inf_lattice"].as<std::string>() == "auto";
  if (!r.u_inf_auto) r.u_inf_lattice = num("numerics.u_inf_lattice");
  r.overlap_target = num("numerics.overlap_target");
  r.trt_magic = num("numerics.trt_magic");
  r.min_tau_margin = num("numerics.min_tau_margin");
  r.speed_guard = num("numerics.speed_guard");
  r.max_weight_overlap = num("numerics.max_weight_overlap");
  r.max_lubrication_damping = num("numerics.max_lubrication_damping");
  r.drag_beta = num("physics.drag.beta");
  r.drag_superficial_re = val["physics.drag.reynolds"].as<std::string>() == "superficial";
  r.drag_undisturbed = val["physics.drag.velocity"].as<std::string>() == "undisturbed";
  r.contacts = val["physics.contacts"].as<bool>();
  r.lubrication = val["physics.lubrication"].as<bool>();
  r.rotation = val["physics.rotation"].as<bool>();
  r.momentum_remedy = val["physics.momentum_remedy"].as<std::string>() == "liquid_impulse";
  r.mass_remedy = val["physics.mass_remedy"].as<std::string>() == "uniform_density";
  r.contact_time_steps = num("physics.contact_time_steps");
  r.max_solids_fraction_cell = num("physics.max_solids_fraction_cell");
  r.tank_side = val["tank.side_cells"].as<int>();
  r.tank_reynolds = num("tank.reynolds");
  r.tank_tip_speed = num("tank.tip_speed_lattice");
  r.tank_smagorinsky = num("tank.smagorinsky");
  r.tank_solids_fraction = num("tank.solids_fraction");
  r.tank_shields = num("tank.shields");
  r.tank_d_over_D = num("tank.d_over_D");
  r.tank_density_ratio = num("tank.density_ratio");
  r.tank_bed_fraction = num("tank.bed_fraction");
  for (const auto& e : val["tank.snapshot_revolutions"]) r.tank_snapshot_revolutions.push_back(e.as<double>());
  r.duration = num("run.duration");
  r.seed = val["run.seed"].as<unsigned long long>();
  r.sample_every = num("run.sample_every");
  r.restart_every = num("run.restart_every");
  r.snapshot_every = num("run.snapshot_every");
  r.threads = val["run.threads"].as<int>();
  r.progress_every = num("run.progress_every");
  r.resolved = resolved;
  return r;
}

RunSpec load_run_spec(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw SpecError(fmt::format("{}: cannot read the spec file: not a regular file", path));
  std::ifstream in(path);
  if (!in) throw SpecError(fmt::format("{}: cannot open the spec file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_run_spec(ss.str(), overrides, path);
}

}  // namespace slurry
