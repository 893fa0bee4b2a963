// Visualisation snapshots: one HDF5 file per output step plus an XDMF 3 index that ParaView opens.
//
//   dir/snap_<step, 8 digits>.h5
//     /ux /uy /uz /solids_fraction       float64 [nz][ny][nx]   (cell index x + nx*(y + ny*z))
//     /particles/x y z ux uy uz          float64 [n_particles]
//     root attributes: format="slurry-snapshot", format_version, step, time, dx, nx, ny, nz,
//                      n_particles, particle_diameter, origin (3 x 0.0, x y z)
//   dir/fields.xdmf
//     Temporal collection over every snap_*.h5 present in dir (sorted by step). Each time step is a
//     spatial collection of a "fluid" 3DCoRectMesh grid (cell-centred attributes "velocity" = JOIN
//     of ux/uy/uz and "solids_fraction"; the mesh spans [0, n*dx] per axis) and, when there are
//     particles, a "particles" Polyvertex grid with node attribute "velocity".
//
// Both files are written to "<name>.tmp" and renamed into place, so a reader never sees a half file.
// Snapshots are not fsynced (they are output, not restart state).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace slurry::io {

struct SnapshotFields {
  int nx = 0, ny = 0, nz = 0;  // cells per axis, all > 0
  double dx = 0.0;             // cell size (> 0), same units as particle positions
  const double* ux = nullptr;  // nx*ny*nz values each, cell index = x + nx*(y + ny*z)
  const double* uy = nullptr;
  const double* uz = nullptr;
  const double* solids_fraction = nullptr;
  std::size_t n_particles = 0;
  const double* px = nullptr;  // n_particles values each (may be null when n_particles == 0)
  const double* py = nullptr;
  const double* pz = nullptr;
  const double* pux = nullptr;
  const double* puy = nullptr;
  const double* puz = nullptr;
  double diameter = 0.0;  // stored as root attribute particle_diameter
};

inline constexpr const char* kSnapshotFormat = "slurry-snapshot";
inline constexpr int kSnapshotFormatVersion = 1;
inline constexpr const char* kXdmfIndexName = "fields.xdmf";

// "snap_00000042.h5" (at least 8 digits; steps >= 10^8 get more digits).
std::string snapshot_file_name(std::int64_t step);

// Writes dir/snap_<step>.h5 (replacing one of the same step) and rewrites dir/fields.xdmf.
// Creates dir if missing. Throws std::invalid_argument on bad input (step < 0, non-positive sizes,
// null arrays, non-finite time) and slurry::io::IoError (io/h5archive.hpp) on I/O failure.
void write_snapshot(const std::string& dir, std::int64_t step, double time, const SnapshotFields& f);

// Rebuilds dir/fields.xdmf from the snap_*.h5 files present (files that cannot be read as
// snapshots are skipped). Called by write_snapshot; useful after deleting snapshots by hand.
// Returns the number of snapshots indexed.
std::size_t write_xdmf_index(const std::string& dir);

}  // namespace slurry::io
