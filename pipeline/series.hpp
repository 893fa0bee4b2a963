// Reading what slurry writes into a run directory (schemas/run_dir.md): series.csv,
// progress.json, restart files. JSON is read with yaml-cpp (JSON is a YAML flow subset).
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace slurry::pipe {

struct Series {
  std::vector<std::string> columns;
  std::map<std::string, std::vector<double>> data;
  std::size_t rows() const { return data.empty() ? 0 : data.begin()->second.size(); }
  const std::vector<double>* col(const std::string& c) const;
};

// Reads series.csv; a trailing partial line (solver killed mid-write) is ignored. Adds the derived
// columns uyz = (uy + uz)/2 and upyz = (upy + upz)/2.
Series read_series(const std::string& path);

struct Progress {
  std::string state, message;
  double step = 0, total_steps = 0, t = 0, t_end = 0, mlups = 0, steps_per_s = 0, eta_s = 0, wall_s = 0,
         core_seconds = 0, cell_updates = 0, peak_rss_bytes = 0, threads = 0;
};
std::optional<Progress> read_progress(const std::string& path);

// Parses a JSON (or YAML) text; throws std::runtime_error.
YAML::Node parse_json(const std::string& text);

// restart/restart_<step>.h5 files of a run directory, newest last.
std::vector<std::string> restart_files(const std::string& run_dir);

}  // namespace slurry::pipe
