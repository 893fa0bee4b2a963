#include "series.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

#include "util.hpp"

namespace slurry::pipe {

const std::vector<double>* Series::col(const std::string& c) const {
  auto it = data.find(c);
  return it == data.end() ? nullptr : &it->second;
}

Series read_series(const std::string& path) {
  Series s;
  std::ifstream f(path);
  if (!f) return s;
  std::string line;
  if (!std::getline(f, line)) return s;
  for (auto& c : split(trim(line), ',')) s.columns.push_back(trim(c));
  std::vector<std::vector<double>> cols(s.columns.size());
  while (std::getline(f, line)) {
    auto cells = split(trim(line), ',');
    if (cells.size() != s.columns.size()) continue;  // partial or malformed row
    std::vector<double> v(cells.size());
    bool ok = true;
    for (std::size_t i = 0; i < cells.size() && ok; ++i) {
      try {
        std::string c = trim(cells[i]);
        std::size_t pos = 0;
        v[i] = std::stod(c, &pos);
        ok = pos == c.size();
      } catch (...) {
        ok = false;
      }
    }
    if (!ok) continue;
    for (std::size_t i = 0; i < v.size(); ++i) cols[i].push_back(v[i]);
  }
  for (std::size_t i = 0; i < s.columns.size(); ++i) s.data[s.columns[i]] = std::move(cols[i]);
  auto mean2 = [&](const char* a, const char* b, const char* out) {
    auto* x = s.col(a);
    auto* y = s.col(b);
    if (!x || !y) return;
    std::vector<double> m(x->size());
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = 0.5 * ((*x)[i] + (*y)[i]);
    s.data[out] = m;
    s.columns.push_back(out);
  };
  mean2("uy", "uz", "uyz");
  mean2("upy", "upz", "upyz");
  return s;
}

YAML::Node parse_json(const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(std::string("bad JSON: ") + e.what());
  }
}

std::optional<Progress> read_progress(const std::string& path) {
  try {
    YAML::Node n = parse_json(read_file(path));
    if (!n.IsMap()) return std::nullopt;
    Progress p;
    auto d = [&](const char* k) { return n[k] && n[k].IsScalar() ? n[k].as<double>(0.0) : 0.0; };
    p.state = n["state"] ? n["state"].as<std::string>("") : "";
    p.message = n["message"] && n["message"].IsScalar() ? n["message"].as<std::string>("") : "";
    p.step = d("step");
    p.total_steps = d("total_steps");
    p.t = d("t");
    p.t_end = d("t_end");
    p.mlups = d("mlups");
    p.steps_per_s = d("steps_per_s");
    p.eta_s = d("eta_s");
    p.wall_s = d("wall_s");
    p.core_seconds = d("core_seconds");
    p.cell_updates = d("cell_updates");
    p.peak_rss_bytes = d("peak_rss_bytes");
    p.threads = d("threads");
    return p;
  } catch (...) {
    return std::nullopt;
  }
}

std::vector<std::string> restart_files(const std::string& run_dir) {
  namespace fs = std::filesystem;
  std::vector<std::pair<long long, std::string>> found;
  std::regex re(R"(restart_(\d+)\.h5)");
  std::error_code ec;
  for (auto& e : fs::directory_iterator(fs::path(run_dir) / "restart", ec)) {
    std::smatch m;
    std::string name = e.path().filename().string();
    if (e.is_regular_file() && std::regex_match(name, m, re) && e.file_size() > 0)
      found.push_back({std::stoll(m[1]), e.path().string()});
  }
  std::sort(found.begin(), found.end());
  std::vector<std::string> out;
  for (auto& [s, p] : found) out.push_back(p);
  return out;
}

}  // namespace slurry::pipe
