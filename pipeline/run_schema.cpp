#include "run_schema.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "run_spec_schema.hpp"
#include "util.hpp"

namespace slurry::pipe {

namespace {

std::string canonical_number(double x) {
  if (std::isinf(x)) return "inf";
  if (x == 0) return "0";
  return fmt::format("{}", x);  // shortest round-trip representation
}

bool parse_double(const std::string& s, double& out) {
  try {
    std::size_t pos = 0;
    out = std::stod(s, &pos);
    return pos == s.size() && std::isfinite(out);
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

std::string where(const YAML::Node& n, const std::string& source) {
  if (!n.IsDefined() || n.Mark().line < 0) return source;
  return fmt::format("{}:{}:{}", source, n.Mark().line + 1, n.Mark().column + 1);
}

std::string key_name(const YAML::Node& key, const std::string& source) {
  if (!key.IsScalar())
    throw SpecError(fmt::format("{}: a key must be a plain name, not a {}", where(key, source),
                                key.IsMap() ? "map" : key.IsSequence() ? "list" : "null"));
  return key.Scalar();
}

const RunSchema& RunSchema::get() {
  static const RunSchema s(schema::kRunSpecSchema);
  return s;
}

RunSchema::RunSchema(const std::string& yaml_text) {
  YAML::Node root = YAML::Load(yaml_text);
  version_ = root["version"].as<int>(0);
  for (auto it : root["keys"]) {
    KeyDef k;
    k.path = it.first.as<std::string>();
    const YAML::Node& s = it.second;
    k.type = s["type"].as<std::string>();
    k.unit = s["unit"].as<std::string>("");
    k.doc = s["doc"].as<std::string>("");
    if (s["values"])
      for (auto v : s["values"]) k.values.push_back(v.as<std::string>());
    if (s["min"]) k.min = s["min"].as<double>();
    if (s["max"]) k.max = s["max"].as<double>();
    if (s["min_exclusive"]) k.min = s["min_exclusive"].as<double>(), k.min_exclusive = true;
    if (s["max_exclusive"]) k.max = s["max_exclusive"].as<double>(), k.max_exclusive = true;
    k.physics = s["physics"].as<bool>(true);
    k.scene = s["scene"].as<std::string>("");
    keys_[k.path] = k;
  }
  // Defaults pass the same check as user values.
  for (auto& [p, k] : keys_) {
    YAML::Node s = root["keys"][p];
    k.def = check(p, s["default"], "schemas/run_spec.yaml default of " + p);
  }
}

const KeyDef* RunSchema::find(const std::string& path) const {
  auto it = keys_.find(path);
  return it == keys_.end() ? nullptr : &it->second;
}

std::vector<std::string> RunSchema::key_paths() const {
  std::vector<std::string> out;
  for (auto& [p, k] : keys_) out.push_back(p);
  return out;
}

const KeyDef& RunSchema::require(const std::string& path, const std::string& where_) const {
  if (auto* k = find(path)) return *k;
  throw SpecError(fmt::format("{}: unknown run-spec key '{}' (did you mean '{}'?)", where_, path,
                              closest(path, key_paths())));
}

std::string RunSchema::check(const std::string& path, const YAML::Node& v, const std::string& w) const {
  if (v.IsDefined() && v.IsSequence() && find(path) && (find(path)->type == "number_triple" || find(path)->type == "number_list")) {
    YAML::Emitter e;
    e << YAML::Flow << v;
    return check_text(path, e.c_str(), w);
  }
  if (!v.IsDefined() || !v.IsScalar())
    throw SpecError(fmt::format("{}: {} must be a single value", w, path));
  return check_text(path, v.Scalar(), w);
}

std::string RunSchema::check_text(const std::string& path, const std::string& text,
                                  const std::string& w) const {
  const KeyDef& k = require(path, w);
  auto bad = [&](const std::string& why) {
    return SpecError(fmt::format("{}: {} = '{}' {}", w, path, text, why));
  };
  if (k.type == "boolean") {
    if (text == "true" || text == "True" || text == "yes" || text == "on") return "true";
    if (text == "false" || text == "False" || text == "no" || text == "off") return "false";
    throw bad("is not a boolean (true/false)");
  }
  if (k.type == "enum") {
    for (auto& e : k.values)
      if (e == text) return text;
    throw bad(fmt::format("is not one of [{}]", fmt::join(k.values, ", ")));
  }
  if (k.type == "string") return text;
  if (k.type == "number_triple" || k.type == "number_list") {
    // suspension.box_shape: "[a, b, c]"; tank.snapshot_revolutions: "[a, b, ...]" increasing; each entry in the key's range
    const bool triple = k.type == "number_triple";
    const char* what = triple ? "is not a list of three numbers [lx, ly, lz]" : "is not a list of numbers [a, b, ...]";
    YAML::Node list;
    try { list = YAML::Load(text); } catch (const YAML::Exception&) {}
    if (!list.IsSequence() || (triple && list.size() != 3)) throw bad(what);
    std::vector<std::string> parts;
    double last = -INFINITY;
    for (const auto& e : list) {
      double x = 0;
      if (!e.IsScalar() || !parse_double(e.Scalar(), x)) throw bad(what);
      if (!triple && !(x > last)) throw bad("has entries that do not increase");
      last = x;
      if ((k.min && (x < *k.min || (k.min_exclusive && x == *k.min))) || (k.max && x > *k.max))
        throw bad(fmt::format("has an entry outside {}{}, {}]", k.min && !k.min_exclusive ? "[" : "(", k.min ? canonical_number(*k.min) : "-inf",
                              k.max ? canonical_number(*k.max) : "inf"));
      parts.push_back(canonical_number(x));
    }
    return "[" + fmt::format("{}", fmt::join(parts, ", ")) + "]";
  }
  double x = 0;
  if (k.type == "number_or_inf" && (text == "inf" || text == ".inf" || text == "Inf" || text == "infinity"))
    return "inf";
  if (k.type == "number_or_auto" && text == "auto") return "auto";
  if (!parse_double(text, x))
    throw bad(k.type == "number_or_inf"    ? "is not a number or 'inf'"
              : k.type == "number_or_auto" ? "is not a number or 'auto'"
                                           : "is not a " + k.type);
  if (k.type == "integer" && x != std::floor(x)) throw bad("is not an integer");
  std::string range = fmt::format("{}{}, {}{}", k.min_exclusive ? "(" : "[",
                                  k.min ? canonical_number(*k.min) : "-inf",
                                  k.max ? canonical_number(*k.max) : "inf", k.max_exclusive ? ")" : "]");
  if (k.min && (x < *k.min || (k.min_exclusive && x == *k.min))) throw bad("is outside " + range);
  if (k.max && (x > *k.max || (k.max_exclusive && x == *k.max))) throw bad("is outside " + range);
  if (k.type == "integer") return fmt::format("{}", static_cast<long long>(x));
  return canonical_number(x);
}

void flatten(const YAML::Node& n, const std::string& prefix, std::map<std::string, YAML::Node>& out) {
  if (n.IsMap()) {
    for (auto it : n) {
      std::string k = key_name(it.first, "run spec");
      if (prefix.empty() && (k == "derived" || k == "solver_version")) continue;
      flatten(it.second, prefix.empty() ? k : prefix + "." + k, out);
    }
  } else {
    out[prefix] = n;
  }
}

FlatSpec parse_run_spec_node(const YAML::Node& n, const std::string& source) {
  FlatSpec out;
  if (!n || n.IsNull()) return out;
  if (!n.IsMap()) throw SpecError(where(n, source) + ": a run spec must be a map");
  std::map<std::string, YAML::Node> flat;
  flatten(n, "", flat);
  const auto& s = RunSchema::get();
  for (auto& [p, v] : flat) out[p] = s.check(p, v, where(v, source));
  return out;
}

FlatSpec resolve(const FlatSpec& given) {
  FlatSpec out;
  const auto& s = RunSchema::get();
  for (auto& [p, k] : s.keys()) {
    auto it = given.find(p);
    out[p] = it == given.end() ? k.def : it->second;
  }
  for (auto& [p, v] : given) s.require(p, "resolved spec");
  return out;
}

std::string to_yaml(const FlatSpec& spec) {
  YAML::Node root(YAML::NodeType::Map);
  for (auto& [p, v] : spec) {
    auto parts = split(p, '.');
    YAML::Node cur = root;
    for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
      if (!cur[parts[i]]) cur[parts[i]] = YAML::Node(YAML::NodeType::Map);
      cur.reset(cur[parts[i]]);
    }
    cur[parts.back()] = v.size() > 1 && v.front() == '[' ? YAML::Load(v) : YAML::Node(v);  // number_triple: a list
  }
  YAML::Emitter e;
  e << root;
  return std::string(e.c_str()) + "\n";
}

double num(const FlatSpec& spec, const std::string& key) {
  auto it = spec.find(key);
  if (it == spec.end()) return std::numeric_limits<double>::quiet_NaN();
  if (it->second == "inf") return std::numeric_limits<double>::infinity();
  double x;
  return parse_double(it->second, x) ? x : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace slurry::pipe
