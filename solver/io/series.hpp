// Time series (series.csv, schemas/run_dir.md): one row per sample, appended and flushed.
#pragma once
#include <cstdint>
#include <cstdio>
#include <string>

#include "scenes/periodic_settling.hpp"

namespace slurry::io {

inline constexpr const char* kSeriesHeader =
    "t,step,us,us_seen,ux,uy,uz,upx,upy,upz,mean_ux,mean_upx,momentum_x,momentum_y,momentum_z,"
    "momentum_correction_x,liquid_mass,max_u_lattice,max_overlap_d,clipped_cells,mass_correction,self_correction";

class SeriesWriter {
 public:
  // Opens path for appending; if bytes >= 0 the file is first truncated to that length (resume).
  // header: the scene's columns (the periodic box's kSeriesHeader, or TankScene::series_header()).
  SeriesWriter(const std::string& path, std::int64_t truncate_to, std::int64_t rows = 0,
               const char* header = kSeriesHeader);
  ~SeriesWriter();
  // Throws IoError naming both headers if an existing series at path has other columns than header (a
  // run written by another solver version: appending would mix two tables). Called before a resume
  // reads its restart files.
  static void check_columns(const std::string& path, const std::string& header);
  void append(const Sample& s);   // throws IoError if the row cannot be written in full
  void append_row(const std::string& row);  // a row the scene formatted, ending in '\n'; the same
  std::int64_t bytes() const { return bytes_; }
  std::int64_t rows() const { return rows_; }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
  std::int64_t bytes_ = 0, rows_ = 0;
};

}  // namespace slurry::io
