#include "io/snapshot.hpp"

#include "io/h5archive.hpp"

#include <hdf5.h>

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace slurry::io {

namespace {

namespace fs = std::filesystem;

void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

herr_t collect_error(unsigned, const H5E_error2_t* e, void* client) {
  if (e && e->desc) static_cast<std::vector<std::string>*>(client)->emplace_back(e->desc);
  return 0;
}

std::string hdf5_reason() {
  std::vector<std::string> descs;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &descs);
  H5Eclear2(H5E_DEFAULT);
  const std::string key = "error message = '";
  for (const auto& d : descs) {
    auto p = d.find(key);
    if (p != std::string::npos) {
      auto q = d.find('\'', p + key.size());
      if (q != std::string::npos) return d.substr(p + key.size(), q - p - key.size());
    }
  }
  return descs.empty() ? std::string("unknown HDF5 error") : descs.back();
}

struct Hid {
  hid_t id = -1;
  herr_t (*closer)(hid_t) = nullptr;
  Hid(hid_t i, herr_t (*c)(hid_t)) : id(i), closer(c) {}
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  ~Hid() {
    if (id >= 0) closer(id);
  }
  bool ok() const { return id >= 0; }
  operator hid_t() const { return id; }
};

// Shortest text that reads back to exactly v.
std::string fmt_double(double v) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

struct SnapInfo {
  std::int64_t step = 0;
  double time = 0, dx = 0;
  std::int64_t nx = 0, ny = 0, nz = 0;
  std::uint64_t n_particles = 0;
  std::string file;
};

// Writer for one snapshot file (tmp name); all failures -> IoError naming the file.
class SnapFile {
 public:
  // Built in memory (core driver); image() hands the finished file to plain POSIX writes, so a full
  // disk never puts HDF5 into an error state (see h5archive.hpp).
  explicit SnapFile(std::string path) : path_(std::move(path)) {
    Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fapl_core(fapl, 4u << 20, /*backing_store=*/0);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    file_ = H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    if (file_ < 0) fail("cannot create HDF5 file");
  }
  ~SnapFile() {
    if (file_ >= 0) H5Fclose(file_);
  }
  SnapFile(const SnapFile&) = delete;
  SnapFile& operator=(const SnapFile&) = delete;

  [[noreturn]] void fail(const std::string& what) { throw IoError(path_ + ": " + what + ": " + hdf5_reason()); }

  void group(const char* name) {
    Hid g(H5Gcreate2(file_, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!g.ok()) fail(std::string("creating group ") + name);
  }
  void dataset(const char* name, int rank, const hsize_t* dims, const double* data) {
    Hid space(H5Screate_simple(rank, dims, nullptr), H5Sclose);
    Hid dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_obj_track_times(dcpl, 0);
    Hid ds(H5Dcreate2(file_, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) fail(std::string("creating dataset ") + name);
    hsize_t n = 1;
    for (int i = 0; i < rank; ++i) n *= dims[i];
    if (n > 0 && H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail(std::string("writing dataset ") + name);
  }
  void attr(const char* name, hid_t ftype, hid_t mtype, const void* v, hsize_t n = 1) {
    Hid space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
    Hid a(H5Acreate2(file_, name, ftype, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.ok() || H5Awrite(a, mtype, v) < 0) fail(std::string("writing attribute ") + name);
  }
  void attr_str(const char* name, const std::string& s) {
    Hid t(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(t, s.size());
    attr(name, t, t, s.data());
  }
  std::vector<unsigned char> image() {
    if (H5Fflush(file_, H5F_SCOPE_LOCAL) < 0) fail("flushing HDF5 metadata");
    const ssize_t size = H5Fget_file_image(file_, nullptr, 0);
    if (size <= 0) fail("getting HDF5 file image");
    std::vector<unsigned char> img(static_cast<std::size_t>(size));
    if (H5Fget_file_image(file_, img.data(), img.size()) != size) fail("getting HDF5 file image");
    H5Fclose(file_);
    file_ = -1;
    return img;
  }

 private:
  std::string path_;
  hid_t file_ = -1;
};

bool read_attr(hid_t file, const char* name, hid_t mtype, void* v) {
  if (H5Aexists(file, name) <= 0) return false;
  Hid a(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
  if (!a.ok()) return false;
  Hid s(H5Aget_space(a), H5Sclose);
  if (!s.ok() || H5Sget_simple_extent_npoints(s) != 1) return false;
  return H5Aread(a, mtype, v) >= 0;
}

// Parses "snap_<digits>.h5"; returns false for anything else (tmp files, other names).
bool parse_snap_name(const std::string& n, std::int64_t& step) {
  const std::string pre = "snap_", suf = ".h5";
  if (n.size() <= pre.size() + suf.size() || n.compare(0, pre.size(), pre) != 0 ||
      n.compare(n.size() - suf.size(), suf.size(), suf) != 0)
    return false;
  const std::string digits = n.substr(pre.size(), n.size() - pre.size() - suf.size());
  if (digits.size() > 18) return false;
  for (char c : digits)
    if (c < '0' || c > '9') return false;
  step = std::stoll(digits);
  return true;
}

bool read_snap_info(const fs::path& p, SnapInfo& info) {
  if (H5Fis_hdf5(p.c_str()) <= 0) return false;
  Hid file(H5Fopen(p.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) return false;
  std::int64_t ver = 0;
  if (!read_attr(file, "format_version", H5T_NATIVE_INT64, &ver) || ver != kSnapshotFormatVersion) return false;
  std::int64_t step = 0;
  if (!read_attr(file, "step", H5T_NATIVE_INT64, &step) || !read_attr(file, "time", H5T_NATIVE_DOUBLE, &info.time) ||
      !read_attr(file, "dx", H5T_NATIVE_DOUBLE, &info.dx) || !read_attr(file, "nx", H5T_NATIVE_INT64, &info.nx) ||
      !read_attr(file, "ny", H5T_NATIVE_INT64, &info.ny) || !read_attr(file, "nz", H5T_NATIVE_INT64, &info.nz) ||
      !read_attr(file, "n_particles", H5T_NATIVE_UINT64, &info.n_particles))
    return false;
  if (info.nx <= 0 || info.ny <= 0 || info.nz <= 0) return false;
  info.file = p.filename().string();
  return true;
}

void append_grid(std::string& x, const SnapInfo& s) {
  const std::string cells = std::to_string(s.nz) + " " + std::to_string(s.ny) + " " + std::to_string(s.nx);
  const std::string nodes =
      std::to_string(s.nz + 1) + " " + std::to_string(s.ny + 1) + " " + std::to_string(s.nx + 1);
  const std::string dx = fmt_double(s.dx);
  auto heavy = [&](const std::string& dims, const std::string& ds, const char* indent) {
    return std::string(indent) + "<DataItem Dimensions=\"" + dims +
           "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" + s.file + ":" + ds + "</DataItem>\n";
  };
  const char* i7 = "              ";
  x += "      <Grid Name=\"step_" + std::to_string(s.step) + "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n";
  x += "        <Time Value=\"" + fmt_double(s.time) + "\"/>\n";
  x += "        <Grid Name=\"fluid\" GridType=\"Uniform\">\n";
  x += "          <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" + nodes + "\"/>\n";
  x += "          <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n";  // values ordered z y x
  x += "            <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">0 0 0</DataItem>\n";
  x += "            <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" + dx + " " + dx +
       " " + dx + "</DataItem>\n";
  x += "          </Geometry>\n";
  x += "          <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Cell\">\n";
  x += "            <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1, $2)\" Dimensions=\"" + cells + " 3\">\n";
  x += heavy(cells, "/ux", i7) + heavy(cells, "/uy", i7) + heavy(cells, "/uz", i7);
  x += "            </DataItem>\n";
  x += "          </Attribute>\n";
  x += "          <Attribute Name=\"solids_fraction\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
  x += heavy(cells, "/solids_fraction", "            ");
  x += "          </Attribute>\n";
  x += "        </Grid>\n";
  if (s.n_particles > 0) {
    const std::string n = std::to_string(s.n_particles);
    x += "        <Grid Name=\"particles\" GridType=\"Uniform\">\n";
    x += "          <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + n + "\" NodesPerElement=\"1\"/>\n";
    x += "          <Geometry GeometryType=\"X_Y_Z\">\n";
    x += heavy(n, "/particles/x", "            ") + heavy(n, "/particles/y", "            ") +
         heavy(n, "/particles/z", "            ");
    x += "          </Geometry>\n";
    x += "          <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">\n";
    x += "            <DataItem ItemType=\"Function\" Function=\"JOIN($0, $1, $2)\" Dimensions=\"" + n + " 3\">\n";
    x += heavy(n, "/particles/ux", i7) + heavy(n, "/particles/uy", i7) + heavy(n, "/particles/uz", i7);
    x += "            </DataItem>\n";
    x += "          </Attribute>\n";
    x += "        </Grid>\n";
  }
  x += "      </Grid>\n";
}

}  // namespace

std::string snapshot_file_name(std::int64_t step) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "snap_%08lld.h5", static_cast<long long>(step));
  return buf;
}

std::size_t write_xdmf_index(const std::string& dir) {
  quiet_hdf5();
  std::vector<SnapInfo> snaps;
  std::error_code ec;
  fs::directory_iterator it(dir, ec);
  if (ec) throw IoError(dir + ": cannot list directory: " + ec.message());
  for (const auto& e : it) {
    std::int64_t step = 0;
    if (!parse_snap_name(e.path().filename().string(), step)) continue;
    SnapInfo info;
    if (!read_snap_info(e.path(), info)) {
      H5Eclear2(H5E_DEFAULT);
      continue;
    }
    info.step = step;
    snaps.push_back(std::move(info));
  }
  std::sort(snaps.begin(), snaps.end(), [](const SnapInfo& a, const SnapInfo& b) { return a.step < b.step; });

  std::string x;
  x += "<?xml version=\"1.0\" ?>\n";
  x += "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  x += "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n";
  x += "  <Domain>\n";
  x += "    <Grid Name=\"slurry\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& s : snaps) append_grid(x, s);
  x += "    </Grid>\n";
  x += "  </Domain>\n";
  x += "</Xdmf>\n";
  write_file_atomically((fs::path(dir) / kXdmfIndexName).string(), x.data(), x.size(), /*durable=*/false);
  return snaps.size();
}

void write_snapshot(const std::string& dir, std::int64_t step, double time, const SnapshotFields& f) {
  quiet_hdf5();
  if (step < 0) throw std::invalid_argument("write_snapshot: negative step " + std::to_string(step));
  if (!std::isfinite(time)) throw std::invalid_argument("write_snapshot: non-finite time");
  if (f.nx <= 0 || f.ny <= 0 || f.nz <= 0) throw std::invalid_argument("write_snapshot: grid dimensions must be > 0");
  if (!(f.dx > 0.0) || !std::isfinite(f.dx)) throw std::invalid_argument("write_snapshot: dx must be finite and > 0");
  if (!f.ux || !f.uy || !f.uz || !f.solids_fraction)
    throw std::invalid_argument("write_snapshot: null field array (ux, uy, uz, solids_fraction)");
  if (f.n_particles > 0 && (!f.px || !f.py || !f.pz || !f.pux || !f.puy || !f.puz))
    throw std::invalid_argument("write_snapshot: null particle array with n_particles > 0");

  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw IoError(dir + ": cannot create directory: " + ec.message());

  const fs::path final_path = fs::path(dir) / snapshot_file_name(step);
  std::vector<unsigned char> img;
  {
    SnapFile s(final_path.string());
    const hsize_t cells[3] = {static_cast<hsize_t>(f.nz), static_cast<hsize_t>(f.ny), static_cast<hsize_t>(f.nx)};
    s.dataset("ux", 3, cells, f.ux);
    s.dataset("uy", 3, cells, f.uy);
    s.dataset("uz", 3, cells, f.uz);
    s.dataset("solids_fraction", 3, cells, f.solids_fraction);
    s.group("particles");
    const hsize_t np[1] = {static_cast<hsize_t>(f.n_particles)};
    s.dataset("particles/x", 1, np, f.px);
    s.dataset("particles/y", 1, np, f.py);
    s.dataset("particles/z", 1, np, f.pz);
    s.dataset("particles/ux", 1, np, f.pux);
    s.dataset("particles/uy", 1, np, f.puy);
    s.dataset("particles/uz", 1, np, f.puz);
    const std::int64_t ver = kSnapshotFormatVersion, nx = f.nx, ny = f.ny, nz = f.nz;
    const std::uint64_t n = f.n_particles;
    const double origin[3] = {0.0, 0.0, 0.0};
    s.attr_str("format", kSnapshotFormat);
    s.attr("format_version", H5T_STD_I64LE, H5T_NATIVE_INT64, &ver);
    s.attr("step", H5T_STD_I64LE, H5T_NATIVE_INT64, &step);
    s.attr("time", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &time);
    s.attr("dx", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &f.dx);
    s.attr("nx", H5T_STD_I64LE, H5T_NATIVE_INT64, &nx);
    s.attr("ny", H5T_STD_I64LE, H5T_NATIVE_INT64, &ny);
    s.attr("nz", H5T_STD_I64LE, H5T_NATIVE_INT64, &nz);
    s.attr("n_particles", H5T_STD_U64LE, H5T_NATIVE_UINT64, &n);
    s.attr("particle_diameter", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &f.diameter);
    s.attr("origin", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, origin, 3);
    img = s.image();
  }
  write_file_atomically(final_path.string(), img.data(), img.size(), /*durable=*/false);
  write_xdmf_index(dir);
}

}  // namespace slurry::io
