#include "campaign_spec.hpp"

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>

#include <fmt/format.h>

#include "embedded_schemas.hpp"
#include "util.hpp"

namespace slurry::pipe {

std::vector<std::string> CampaignSpec::swept_keys() const {
  std::vector<std::string> out;
  for (auto& a : axes)
    for (auto& k : a.keys) out.push_back(k);
  return out;
}

namespace {

std::vector<std::string> campaign_keys() {
  static std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    YAML::Node s = YAML::Load(schema::kCampaignSpecSchema);
    for (auto it : s["keys"]) k.push_back(it.first.as<std::string>());
    return k;
  }();
  return keys;
}

std::vector<std::string> value_list(const YAML::Node& v, const std::string& key, const std::string& w) {
  std::vector<std::string> out;
  const auto& s = RunSchema::get();
  if (v.IsSequence()) {
    if (v.size() == 0) throw SpecError(w + ": " + key + " has an empty list");
    for (auto x : v) out.push_back(s.check(key, x, where(x, w.substr(0, w.find(':')))));
  } else {
    out.push_back(s.check(key, v, w));
  }
  return out;
}

std::string source_of(const std::string& w) { return w.substr(0, w.find(':')); }

}  // namespace

CampaignSpec parse_campaign(const std::string& text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SpecError(fmt::format("{}:{}:{}: YAML syntax error: {}", source, e.mark.line + 1,
                                e.mark.column + 1, e.msg));
  }
  if (!root.IsMap()) throw SpecError(source + ": a campaign spec must be a map");
  CampaignSpec c;
  c.text = text;
  const auto keys = campaign_keys();
  for (auto it : root) {
    std::string k = key_name(it.first, source);
    if (std::find(keys.begin(), keys.end(), k) == keys.end())
      throw SpecError(fmt::format("{}: unknown campaign-spec key '{}' (did you mean '{}'?)",
                                  where(it.first, source), k, closest(k, keys)));
  }
  auto str = [&](const char* k) -> std::string {
    YAML::Node n = root[k];
    if (!n) return "";
    if (!n.IsScalar()) throw SpecError(where(n, source) + ": " + k + " must be a string");
    return n.Scalar();
  };
  c.name = str("name");
  if (c.name.empty()) throw SpecError(source + ": missing required key 'name'");
  if (!std::regex_match(c.name, std::regex("[A-Za-z0-9_.-]+")))
    throw SpecError(where(root["name"], source) + ": name '" + c.name + "' may hold only A-Z a-z 0-9 _ . -");
  c.description = str("description");
  c.root = str("root");
  if (c.root.empty()) c.root = "runs/" + c.name;
  c.base = parse_run_spec_node(root["base"], source);

  std::set<std::string> seen;
  auto add_key = [&](const std::string& k, const YAML::Node& at) {
    if (!seen.insert(k).second)
      throw SpecError(where(at, source) + ": key '" + k + "' is swept twice");
  };
  if (YAML::Node sw = root["sweep"]) {
    if (!sw.IsMap()) throw SpecError(where(sw, source) + ": sweep must be a map key path -> list");
    for (auto it : sw) {
      std::string k = key_name(it.first, source);
      std::string w = where(it.first, source);
      RunSchema::get().require(k, w);
      add_key(k, it.first);
      Axis a;
      a.keys = {k};
      for (auto& v : value_list(it.second, k, where(it.second, source))) a.points.push_back({v});
      c.axes.push_back(a);
    }
  }
  if (YAML::Node z = root["zip"]) {
    if (!z.IsSequence()) throw SpecError(where(z, source) + ": zip must be a list of maps");
    for (auto g : z) {
      if (!g.IsMap()) throw SpecError(where(g, source) + ": each zip entry must be a map key -> list");
      Axis a;
      std::vector<std::vector<std::string>> cols;
      for (auto it : g) {
        std::string k = key_name(it.first, source);
        RunSchema::get().require(k, where(it.first, source));
        add_key(k, it.first);
        if (!it.second.IsSequence())
          throw SpecError(where(it.second, source) + ": zip values of " + k + " must be a list");
        a.keys.push_back(k);
        cols.push_back(value_list(it.second, k, where(it.second, source)));
        if (cols.back().size() != cols.front().size())
          throw SpecError(fmt::format("{}: zip list of {} has {} values, {} has {}", where(it.second, source),
                                      k, cols.back().size(), a.keys.front(), cols.front().size()));
      }
      if (cols.empty()) continue;
      for (std::size_t i = 0; i < cols.front().size(); ++i) {
        std::vector<std::string> p;
        for (auto& col : cols) p.push_back(col[i]);
        a.points.push_back(p);
      }
      c.axes.push_back(a);
    }
  }
  if (YAML::Node ex = root["exclude"]) {
    if (!ex.IsSequence()) throw SpecError(where(ex, source) + ": exclude must be a list of maps");
    for (auto e : ex) {
      if (!e.IsMap()) throw SpecError(where(e, source) + ": each exclude entry must be a map key -> value");
      std::map<std::string, std::vector<std::string>> m;
      for (auto it : e) {
        std::string k = key_name(it.first, source);
        RunSchema::get().require(k, where(it.first, source));
        m[k] = value_list(it.second, k, where(it.second, source));
      }
      c.excludes.push_back(m);
    }
  }
  if (YAML::Node u = root["until_error"]) {
    try {
      c.until_error = parse_fraction(u.as<std::string>());
    } catch (const std::exception& e) {
      throw SpecError(where(u, source) + ": until_error: " + e.what());
    }
  }
  if (YAML::Node m = root["max_extend_factor"]) {
    try {
      c.max_extend_factor = m.as<double>();
    } catch (const std::exception&) {
      throw SpecError(where(m, source) + ": max_extend_factor must be a number");
    }
    if (!(c.max_extend_factor >= 1)) throw SpecError(where(m, source) + ": max_extend_factor must be >= 1");
  }
  (void)source_of;
  // Every resolved run must be valid; checking the base alone catches most errors early.
  resolve(c.base);
  return c;
}

CampaignSpec load_campaign(const std::string& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const std::exception&) {
    throw UsageError("cannot read campaign spec " + path);
  }
  CampaignSpec c = parse_campaign(text, path);
  c.path = std::filesystem::absolute(path).string();
  return c;
}

std::vector<RunPlan> expand(const CampaignSpec& c) {
  std::vector<RunPlan> out;
  std::vector<std::size_t> idx(c.axes.size(), 0);
  for (auto& a : c.axes)
    if (a.points.empty()) return out;
  std::size_t n = 0;
  while (true) {
    RunPlan r;
    FlatSpec given = c.base;
    for (std::size_t i = 0; i < c.axes.size(); ++i)
      for (std::size_t k = 0; k < c.axes[i].keys.size(); ++k) {
        given[c.axes[i].keys[k]] = c.axes[i].points[idx[i]][k];
        r.params[c.axes[i].keys[k]] = c.axes[i].points[idx[i]][k];
      }
    r.spec = resolve(given);
    bool excluded = false;
    for (auto& e : c.excludes) {
      bool all = true;
      for (auto& [k, vals] : e)
        if (std::find(vals.begin(), vals.end(), r.spec.at(k)) == vals.end()) all = false;
      if (all && !e.empty()) excluded = true;
    }
    if (!excluded) {
      r.idx = n++;
      out.push_back(std::move(r));
    }
    // Odometer: the last axis varies fastest.
    int i = static_cast<int>(c.axes.size()) - 1;
    for (; i >= 0; --i) {
      if (++idx[i] < c.axes[i].points.size()) break;
      idx[i] = 0;
    }
    if (i < 0) break;
  }
  return out;
}

}  // namespace slurry::pipe
