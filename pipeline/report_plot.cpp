#include "report_plot.hpp"

#include <algorithm>
#include <cstdlib>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "util.hpp"

namespace fs = std::filesystem;

namespace slurry::pipe {

// Runs gnuplot on a script; tries the cairo PNG terminal first, then libgd's png.
bool gnuplot(const fs::path& dir, const std::string& name, const std::string& body, const std::string& size) {
  for (const char* term : {"pngcairo", "png"}) {
    std::string script = fmt::format("set terminal {} size {} noenhanced\nset output '{}.png'\n{}", term, size, name, body);
    fs::path gp = dir / (name + ".gp");
    std::ofstream(gp) << script;
    std::string cmd = fmt::format("cd '{}' && gnuplot '{}.gp' 2>>gnuplot.log", dir.string(), name);
    if (std::system(cmd.c_str()) == 0 && fs::exists(dir / (name + ".png")) && fs::file_size(dir / (name + ".png")) > 0)
      return true;
  }
  spdlog::warn("gnuplot failed for {} (see {}/gnuplot.log)", name, dir.string());
  return false;
}

// Reads a dataset of an HDF5 file as text with h5dump (HDF5's own tool): no HDF5 code here.
std::vector<double> h5_dataset(const fs::path& file, const std::string& name, const fs::path& tmp) {
  std::string cmd = fmt::format("h5dump -y -w 0 -o '{}' -d '{}' '{}' > /dev/null 2>&1", tmp.string(), name, file.string());
  std::vector<double> out;
  if (std::system(cmd.c_str()) != 0) return out;
  std::ifstream f(tmp);
  std::string tok;
  while (std::getline(f, tok, ',')) {
    std::string t = trim(tok);
    if (t.empty()) continue;
    try {
      out.push_back(std::stod(t));
    } catch (...) {
    }
  }
  fs::remove(tmp);
  return out;
}

std::optional<RunSnapshots> run_snapshots(const fs::path& run_dir) {
  RunSnapshots r;
  std::error_code ec;
  for (auto& e : fs::directory_iterator(run_dir / "snapshots", ec))
    if (e.path().extension() == ".h5") r.files.push_back(e.path());
  if (r.files.empty()) return std::nullopt;
  std::sort(r.files.begin(), r.files.end());  // zero-padded step numbers: lexical order is step order
  try {
    r.derived = YAML::LoadFile((run_dir / "spec.yaml").string())["derived"];
  } catch (...) {
    return std::nullopt;
  }
  auto cells = r.derived["cells"];
  if (!cells || cells.size() != 3) return std::nullopt;
  r.nx = cells[0].as<long>(), r.ny = cells[1].as<long>(), r.nz = cells[2].as<long>();
  return r;
}

}  // namespace slurry::pipe
