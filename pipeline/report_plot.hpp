// What the report's sections share: gnuplot runs and HDF5 datasets read as text (h5dump), so the
// pipeline links no HDF5 and draws no pixels itself.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace slurry::pipe {

// Runs gnuplot on a script (dir/name.gp) writing dir/name.png; tries the cairo PNG terminal first,
// then libgd's png. False (and a warning naming dir/gnuplot.log) if neither works.
bool gnuplot(const std::filesystem::path& dir, const std::string& name, const std::string& body,
             const std::string& size = "800,560");
// A dataset of an HDF5 file as numbers (h5dump -y into tmp); empty if it cannot be read.
std::vector<double> h5_dataset(const std::filesystem::path& file, const std::string& name, const std::filesystem::path& tmp);

// A run directory's snapshots (snapshots/*.h5, in step order) and what its spec.yaml derived (the
// grid's cells nx, ny, nz and the rest of `derived`); nullopt without snapshots or a readable spec.
struct RunSnapshots {
  std::vector<std::filesystem::path> files;
  YAML::Node derived;
  long nx = 0, ny = 0, nz = 0;
};
std::optional<RunSnapshots> run_snapshots(const std::filesystem::path& run_dir);

}  // namespace slurry::pipe
