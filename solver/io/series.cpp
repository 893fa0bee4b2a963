#include "io/series.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

#include "io/h5archive.hpp"

namespace slurry::io {

SeriesWriter::SeriesWriter(const std::string& path, std::int64_t truncate_to, std::int64_t rows, const char* header)
    : path_(path), rows_(rows) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (truncate_to >= 0 && fs::exists(path, ec)) {
    if (static_cast<std::int64_t>(fs::file_size(path, ec)) < truncate_to)
      throw CorruptFile(fmt::format("{}: shorter ({} bytes) than the restart file records ({} bytes)", path,
                                    fs::file_size(path, ec), truncate_to));
    fs::resize_file(path, truncate_to, ec);
    if (ec) throw IoError(fmt::format("{}: cannot truncate: {}", path, ec.message()));
  }
  const bool fresh = truncate_to < 0 || truncate_to == 0;
  f_ = std::fopen(path.c_str(), fresh ? "w" : "a");
  if (!f_) throw IoError(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
  if (fresh) {
    std::string h = std::string(header) + "\n";
    if (std::fputs(h.c_str(), f_) < 0 || std::fflush(f_) != 0)
      throw IoError(fmt::format("{}: cannot write: {}", path, std::strerror(errno)));
    bytes_ = static_cast<std::int64_t>(h.size());
  } else {
    bytes_ = truncate_to;
  }
}

void SeriesWriter::check_columns(const std::string& path, const std::string& header) {
  std::ifstream in(path);
  std::string first;
  if (!in || !std::getline(in, first)) return;  // no series yet: the resume writes it
  if (first != header)
    throw IoError(fmt::format("{}: its columns are '{}', this solver writes '{}': resume the run with the solver that "
                              "started it, or start the run again", path, first, header));
}

SeriesWriter::~SeriesWriter() {
  if (f_) std::fclose(f_);
}

void SeriesWriter::append(const Sample& s) {
  const std::string row = fmt::format(
      "{:.6f},{},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},{:.9e},"
      "{:.12e},{:.6e},{:.6e},{},{:.6e},{:.6e}\n",
      s.t, s.step, s.us, s.us_seen, s.ux, s.uy, s.uz, s.upx, s.upy, s.upz, s.mean_ux, s.mean_upx, s.momentum[0],
      s.momentum[1], s.momentum[2], s.momentum_correction_x, s.liquid_mass, s.max_u_lattice, s.max_overlap_d,
      s.clipped_cells, s.mass_correction, s.self_correction);
  append_row(row);
}

void SeriesWriter::append_row(const std::string& row) {
  if (std::fwrite(row.data(), 1, row.size(), f_) != row.size() || std::fflush(f_) != 0)
    throw IoError(fmt::format("{}: cannot append a row: {}", path_, std::strerror(errno)));
  bytes_ += static_cast<std::int64_t>(row.size());
  ++rows_;
}

}  // namespace slurry::io
