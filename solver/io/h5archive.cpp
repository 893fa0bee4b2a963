#include "io/h5archive.hpp"

#include <hdf5.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstring>
#include <map>
#include <set>
#include <utility>

namespace slurry::io {

namespace {

constexpr const char* kContainerTag = "slurry.h5archive";
constexpr std::int64_t kContainerVersion = 1;
constexpr const char* kAttrContainer = "container";
constexpr const char* kAttrContainerVersion = "container_version";
constexpr const char* kAttrFormatName = "format_name";
constexpr const char* kAttrFormatVersion = "format_version";
constexpr const char* kAttrCount = "dataset_count";
constexpr const char* kAttrChecksum = "checksum_fnv1a64";

enum class Kind : unsigned char { F64 = 1, I64 = 2, U64 = 3, Str = 4 };

const char* kind_name(Kind k) {
  switch (k) {
    case Kind::F64: return "f64";
    case Kind::I64: return "i64";
    case Kind::U64: return "u64";
    case Kind::Str: return "string";
  }
  return "?";
}

std::size_t kind_size(Kind k) { return k == Kind::Str ? 1 : 8; }

// HDF5 must never print to stderr or abort on our behalf; errors are collected and rethrown.
// The setting is per thread in thread-safe HDF5 builds, so it is re-applied at every entry point.
void quiet_hdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

herr_t collect_error(unsigned n, const H5E_error2_t* e, void* client) {
  auto* out = static_cast<std::vector<std::string>*>(client);
  (void)n;
  if (e && e->desc) out->emplace_back(e->desc);
  return 0;
}

// Human-readable reason for the most recent HDF5 failure on this thread. Prefers the OS error
// message HDF5's file driver records ("error message = 'No space left on device'").
std::string hdf5_reason() {
  std::vector<std::string> descs;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, collect_error, &descs);
  H5Eclear2(H5E_DEFAULT);
  for (const auto& d : descs) {
    const std::string key = "error message = '";
    auto p = d.find(key);
    if (p != std::string::npos) {
      auto q = d.find('\'', p + key.size());
      if (q != std::string::npos) return d.substr(p + key.size(), q - p - key.size());
    }
  }
  if (descs.empty()) return "unknown HDF5 error";
  std::string s = descs.back();  // innermost
  if (descs.size() > 1 && descs.front() != s) s = descs.front() + ": " + s;
  return s;
}

struct Hid {
  hid_t id = -1;
  herr_t (*closer)(hid_t) = nullptr;
  Hid() = default;
  Hid(hid_t i, herr_t (*c)(hid_t)) : id(i), closer(c) {}
  Hid(const Hid&) = delete;
  Hid& operator=(const Hid&) = delete;
  ~Hid() {
    if (id >= 0 && closer) closer(id);
  }
  bool ok() const { return id >= 0; }
  operator hid_t() const { return id; }
};

void hash_u64(std::uint64_t& h, std::uint64_t v) {
  unsigned char b[8];
  for (int i = 0; i < 8; ++i) b[i] = static_cast<unsigned char>(v >> (8 * i));
  h = fnv1a64(b, 8, h);
}

// Hash of one dataset's record; data is in native byte order, hashed as little-endian.
void hash_dataset(std::uint64_t& h, const std::string& name, Kind kind, const void* data, std::size_t n) {
  hash_u64(h, name.size());
  h = fnv1a64(name.data(), name.size(), h);
  const unsigned char k = static_cast<unsigned char>(kind);
  h = fnv1a64(&k, 1, h);
  hash_u64(h, n);
  const std::size_t es = kind_size(kind);
  if constexpr (std::endian::native == std::endian::little) {
    if (n) h = fnv1a64(data, n * es, h);
  } else {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) {
      unsigned char tmp[8];
      for (std::size_t j = 0; j < es; ++j) tmp[j] = p[i * es + (es - 1 - j)];
      h = fnv1a64(tmp, es, h);
    }
  }
}

hid_t file_type(Kind k) {
  switch (k) {
    case Kind::F64: return H5T_IEEE_F64LE;
    case Kind::I64: return H5T_STD_I64LE;
    case Kind::U64: return H5T_STD_U64LE;
    case Kind::Str: return H5T_STD_U8LE;  // raw bytes; may contain '\0'
  }
  return -1;
}

hid_t mem_type(Kind k) {
  switch (k) {
    case Kind::F64: return H5T_NATIVE_DOUBLE;
    case Kind::I64: return H5T_NATIVE_INT64;
    case Kind::U64: return H5T_NATIVE_UINT64;
    case Kind::Str: return H5T_NATIVE_UCHAR;
  }
  return -1;
}

std::string errno_text(int e) { return std::strerror(e); }

std::string dir_of(const std::string& path) {
  auto p = path.find_last_of('/');
  if (p == std::string::npos) return ".";
  if (p == 0) return "/";
  return path.substr(0, p);
}

// Bob Jenkins' lookup3 hashlittle(), byte-wise, as HDF5 uses for metadata checksums.
std::uint32_t lookup3(const unsigned char* k, std::size_t length, std::uint32_t initval) {
  auto rot = [](std::uint32_t x, int r) { return (x << r) | (x >> (32 - r)); };
  std::uint32_t a, b, c;
  a = b = c = 0xdeadbeefU + static_cast<std::uint32_t>(length) + initval;
  auto w = [&](std::size_t i) { return static_cast<std::uint32_t>(k[i]); };
  while (length > 12) {
    a += w(0) + (w(1) << 8) + (w(2) << 16) + (w(3) << 24);
    b += w(4) + (w(5) << 8) + (w(6) << 16) + (w(7) << 24);
    c += w(8) + (w(9) << 8) + (w(10) << 16) + (w(11) << 24);
    a -= c; a ^= rot(c, 4);  c += b;
    b -= a; b ^= rot(a, 6);  a += c;
    c -= b; c ^= rot(b, 8);  b += a;
    a -= c; a ^= rot(c, 16); c += b;
    b -= a; b ^= rot(a, 19); a += c;
    c -= b; c ^= rot(b, 4);  b += a;
    length -= 12;
    k += 12;
  }
  switch (length) {
    case 12: c += w(11) << 24; [[fallthrough]];
    case 11: c += w(10) << 16; [[fallthrough]];
    case 10: c += w(9) << 8; [[fallthrough]];
    case 9: c += w(8); [[fallthrough]];
    case 8: b += w(7) << 24; [[fallthrough]];
    case 7: b += w(6) << 16; [[fallthrough]];
    case 6: b += w(5) << 8; [[fallthrough]];
    case 5: b += w(4); [[fallthrough]];
    case 4: a += w(3) << 24; [[fallthrough]];
    case 3: a += w(2) << 16; [[fallthrough]];
    case 2: a += w(1) << 8; [[fallthrough]];
    case 1: a += w(0); break;
    case 0: return c;
  }
  c ^= b; c -= rot(b, 14);
  a ^= c; a -= rot(c, 11);
  b ^= a; b -= rot(a, 25);
  c ^= b; c -= rot(b, 16);
  a ^= c; a -= rot(c, 4);
  b ^= a; b -= rot(a, 14);
  c ^= b; c -= rot(b, 24);
  return c;
}

// HDF5 1.10.8's H5Fget_file_image() leaves a stale checksum in version 2/3 superblocks (the image
// of a file still open for writing). Recompute it; a no-op when the stored checksum is right.
// Superblock v2/v3 at offset 0: signature(8) version(1) sizeof_offsets(1) sizeof_lengths(1)
// flags(1) base/extension/EOF/root addresses (4 x sizeof_offsets) checksum(4).
void fix_superblock_checksum(std::vector<unsigned char>& img) {
  static const unsigned char sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
  if (img.size() < 12 || std::memcmp(img.data(), sig, 8) != 0) return;
  if (img[8] != 2 && img[8] != 3) return;
  const std::size_t body = 12 + 4 * static_cast<std::size_t>(img[9]);
  if (img.size() < body + 4) return;
  const std::uint32_t c = lookup3(img.data(), body, 0);
  for (int i = 0; i < 4; ++i) img[body + static_cast<std::size_t>(i)] = static_cast<unsigned char>(c >> (8 * i));
}

}  // namespace

std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h) noexcept {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  return h;
}

void write_file_atomically(const std::string& path, const void* data, std::size_t n, bool durable) {
  const std::string tmp = path + ".tmp";
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(tmp + ": cannot create: " + errno_text(errno));
  auto fail = [&](const std::string& what, int e) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw IoError(tmp + ": " + what + ": " + errno_text(e));
  };
  const auto* p = static_cast<const unsigned char*>(data);
  std::size_t done = 0;
  while (done < n) {
    const ssize_t w = ::write(fd, p + done, n - done);
    if (w < 0) {
      if (errno == EINTR) continue;
      fail("write failed after " + std::to_string(done) + " of " + std::to_string(n) + " bytes", errno);
    }
    if (w == 0) fail("write made no progress", EIO);
    done += static_cast<std::size_t>(w);
  }
  if (durable && ::fsync(fd) != 0) fail("fsync failed", errno);
  if (::close(fd) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw IoError(tmp + ": close failed: " + errno_text(e));
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    throw IoError(path + ": renaming " + tmp + " into place failed: " + errno_text(e));
  }
  if (!durable) return;
  const std::string dir = dir_of(path);
  int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd < 0) throw IoError(path + ": written, but opening directory " + dir + " for fsync failed: " + errno_text(errno));
  if (::fsync(dfd) != 0 && errno != EINVAL && errno != EROFS) {
    const int e = errno;
    ::close(dfd);
    throw IoError(path + ": written, but fsync of directory " + dir + " failed: " + errno_text(e));
  }
  ::close(dfd);
}

// ------------------------------------------------------------------------------------------------
// Writer

struct H5Writer::Impl {
  std::string path, tmp, format_name;
  int format_version = 0;
  hid_t file = -1;
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  std::uint64_t count = 0;
  std::set<std::string> names;
  bool committed = false;
  bool failed = false;

  [[noreturn]] void fail(const std::string& what, const std::string& reason) {
    failed = true;
    throw IoError(tmp + ": " + what + ": " + reason);
  }

  void close_and_remove() noexcept {
    if (file >= 0) {
      H5Fclose(file);
      file = -1;
    }
    ::unlink(tmp.c_str());
    H5Eclear2(H5E_DEFAULT);
  }

  void write_attr_i64(const char* name, std::int64_t v) {
    Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    Hid a(H5Acreate2(file, name, H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.ok() || H5Awrite(a, H5T_NATIVE_INT64, &v) < 0) fail(std::string("writing attribute ") + name, hdf5_reason());
  }
  void write_attr_u64(const char* name, std::uint64_t v) {
    Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    Hid a(H5Acreate2(file, name, H5T_STD_U64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.ok() || H5Awrite(a, H5T_NATIVE_UINT64, &v) < 0) fail(std::string("writing attribute ") + name, hdf5_reason());
  }
  void write_attr_str(const char* name, const std::string& v) {
    Hid type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, v.empty() ? 1 : v.size());
    H5Tset_strpad(type, H5T_STR_NULLPAD);
    Hid space(H5Screate(H5S_SCALAR), H5Sclose);
    Hid a(H5Acreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    std::string buf = v.empty() ? std::string(1, '\0') : v;
    if (!a.ok() || H5Awrite(a, type, buf.data()) < 0) fail(std::string("writing attribute ") + name, hdf5_reason());
  }

  void put(const std::string& name, Kind kind, const void* data, std::size_t n) {
    quiet_hdf5();
    if (committed) throw std::logic_error("H5Writer::put after commit (" + path + ")");
    if (failed) throw IoError(tmp + ": an earlier write failed; archive abandoned");
    if (name.empty() || name == "." || name.find('/') != std::string::npos)
      throw std::invalid_argument("H5Writer: invalid dataset name '" + name + "' (empty, '.' or contains '/')");
    if (!names.insert(name).second) throw std::invalid_argument("H5Writer: duplicate dataset name '" + name + "' in " + path);
    if (n > 0 && data == nullptr) throw std::invalid_argument("H5Writer: null data for dataset '" + name + "'");
    hsize_t dims[1] = {static_cast<hsize_t>(n)};
    Hid space(H5Screate_simple(1, dims, nullptr), H5Sclose);
    Hid dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    H5Pset_obj_track_times(dcpl, 0);  // identical content -> identical bytes
    Hid ds(H5Dcreate2(file, name.c_str(), file_type(kind), space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
    if (!ds.ok()) fail("creating dataset '" + name + "'", hdf5_reason());
    if (n > 0 && H5Dwrite(ds, mem_type(kind), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
      fail("writing dataset '" + name + "'", hdf5_reason());
    hash_dataset(hash, name, kind, data, n);
    ++count;
  }
};

H5Writer::H5Writer(std::string final_path, std::string format_name, int format_version)
    : impl_(std::make_unique<Impl>()) {
  quiet_hdf5();
  if (final_path.empty()) throw std::invalid_argument("H5Writer: empty path");
  if (format_name.empty()) throw std::invalid_argument("H5Writer: empty format name");
  auto& I = *impl_;
  I.path = std::move(final_path);
  I.tmp = I.path + ".tmp";
  I.format_name = std::move(format_name);
  I.format_version = format_version;

  // Create the .tmp now so that a bad directory / permissions fail fast. The archive itself is
  // built in memory (HDF5 core driver) and written to the .tmp with plain POSIX calls in commit():
  // HDF5 never sees a failing disk write, whose recovery path in 1.10 leaves a broken file id that
  // crashes the library at exit; and the error message carries the real errno text.
  int fd = ::open(I.tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(I.tmp + ": cannot create: " + errno_text(errno));
  ::close(fd);

  Hid fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
  H5Pset_link_creation_order(fcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
  H5Pset_obj_track_times(fcpl, 0);  // no timestamps in the root group: identical content -> identical bytes
  Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_core(fapl, 4u << 20, /*backing_store=*/0);
  // v2 superblock / object headers: HDF5 checksums its own metadata, so damage there is refused
  // cleanly (with v0/v1 metadata, HDF5 1.10 can segfault on a corrupted header byte).
  H5Pset_libver_bounds(fapl, H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
  I.file = H5Fcreate(I.tmp.c_str(), H5F_ACC_TRUNC, fcpl, fapl);
  if (I.file < 0) {
    std::string reason = hdf5_reason();
    ::unlink(I.tmp.c_str());
    throw IoError(I.tmp + ": cannot create HDF5 file: " + reason);
  }
}

H5Writer::~H5Writer() {
  if (impl_ && !impl_->committed) impl_->close_and_remove();
}

H5Writer::H5Writer(H5Writer&&) noexcept = default;
H5Writer& H5Writer::operator=(H5Writer&& o) noexcept {
  if (this != &o) {
    if (impl_ && !impl_->committed) impl_->close_and_remove();
    impl_ = std::move(o.impl_);
  }
  return *this;
}

namespace {
template <class P>
auto& need(P& p) {
  if (!p) throw std::logic_error("H5Writer: use of moved-from writer");
  return *p;
}
}  // namespace

void H5Writer::put(const std::string& name, const double* data, std::size_t n) {
  need(impl_).put(name, Kind::F64, data, n);
}
void H5Writer::put(const std::string& name, const std::vector<double>& v) {
  need(impl_).put(name, Kind::F64, v.data(), v.size());
}
void H5Writer::put_i64(const std::string& name, const std::vector<std::int64_t>& v) {
  need(impl_).put(name, Kind::I64, v.data(), v.size());
}
void H5Writer::put_u64(const std::string& name, const std::vector<std::uint64_t>& v) {
  need(impl_).put(name, Kind::U64, v.data(), v.size());
}
void H5Writer::put_string(const std::string& name, const std::string& s) {
  need(impl_).put(name, Kind::Str, s.data(), s.size());
}

const std::string& H5Writer::path() const noexcept { return impl_->path; }
const std::string& H5Writer::tmp_path() const noexcept { return impl_->tmp; }

void H5Writer::commit() {
  auto& I = need(impl_);
  quiet_hdf5();
  if (I.committed) throw std::logic_error("H5Writer::commit called twice (" + I.path + ")");
  try {
    if (I.failed) throw IoError(I.tmp + ": an earlier write failed; archive abandoned");
    I.write_attr_str(kAttrContainer, kContainerTag);
    I.write_attr_i64(kAttrContainerVersion, kContainerVersion);
    I.write_attr_str(kAttrFormatName, I.format_name);
    I.write_attr_i64(kAttrFormatVersion, I.format_version);
    I.write_attr_u64(kAttrCount, I.count);
    I.write_attr_u64(kAttrChecksum, I.hash);
    if (H5Fflush(I.file, H5F_SCOPE_LOCAL) < 0) I.fail("flushing HDF5 metadata", hdf5_reason());
    const ssize_t size = H5Fget_file_image(I.file, nullptr, 0);
    if (size <= 0) I.fail("getting HDF5 file image", hdf5_reason());
    std::vector<unsigned char> image(static_cast<std::size_t>(size));
    if (H5Fget_file_image(I.file, image.data(), image.size()) != size) I.fail("getting HDF5 file image", hdf5_reason());
    fix_superblock_checksum(image);
    hid_t f = I.file;
    I.file = -1;
    H5Fclose(f);  // in-memory file: nothing can fail that matters any more
    write_file_atomically(I.path, image.data(), image.size(), /*durable=*/true);
  } catch (...) {
    I.failed = true;
    I.close_and_remove();
    I.committed = true;  // nothing left to clean up in the destructor
    throw;
  }
  I.committed = true;
}

// ------------------------------------------------------------------------------------------------
// Reader

struct H5Reader::Impl {
  struct Entry {
    Kind kind;
    std::size_t n;
    std::vector<unsigned char> bytes;  // native byte order
  };
  std::string path;
  std::map<std::string, Entry> data;
  std::vector<std::string> order;

  [[noreturn]] void corrupt(const std::string& what) const { throw CorruptFile(path + ": " + what); }

  const Entry& entry(const std::string& name, Kind want) const {
    auto it = data.find(name);
    if (it == data.end()) corrupt("dataset '" + name + "' is missing");
    if (it->second.kind != want)
      corrupt(std::string("dataset '") + name + "' holds " + kind_name(it->second.kind) + ", not " + kind_name(want));
    return it->second;
  }

  bool read_attr_i64(hid_t file, const char* name, std::int64_t& v) {
    if (H5Aexists(file, name) <= 0) return false;
    Hid a(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) return false;
    Hid t(H5Aget_type(a), H5Tclose);
    Hid s(H5Aget_space(a), H5Sclose);
    if (!t.ok() || !s.ok() || H5Tget_class(t) != H5T_INTEGER || H5Sget_simple_extent_npoints(s) != 1) return false;
    return H5Aread(a, H5T_NATIVE_INT64, &v) >= 0;
  }
  bool read_attr_u64(hid_t file, const char* name, std::uint64_t& v) {
    if (H5Aexists(file, name) <= 0) return false;
    Hid a(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) return false;
    Hid t(H5Aget_type(a), H5Tclose);
    Hid s(H5Aget_space(a), H5Sclose);
    if (!t.ok() || !s.ok() || H5Tget_class(t) != H5T_INTEGER || H5Tget_size(t) != 8 || H5Tget_sign(t) != H5T_SGN_NONE ||
        H5Sget_simple_extent_npoints(s) != 1)
      return false;
    return H5Aread(a, H5T_NATIVE_UINT64, &v) >= 0;
  }
  bool read_attr_str(hid_t file, const char* name, std::string& v) {
    if (H5Aexists(file, name) <= 0) return false;
    Hid a(H5Aopen(file, name, H5P_DEFAULT), H5Aclose);
    if (!a.ok()) return false;
    Hid t(H5Aget_type(a), H5Tclose);
    Hid s(H5Aget_space(a), H5Sclose);
    if (!t.ok() || !s.ok() || H5Tget_class(t) != H5T_STRING || H5Tis_variable_str(t) != 0 ||
        H5Sget_simple_extent_npoints(s) != 1)
      return false;
    std::size_t sz = H5Tget_size(t);
    if (sz == 0 || sz > 65536) return false;
    std::string buf(sz, '\0');
    if (H5Aread(a, t, buf.data()) < 0) return false;
    auto z = buf.find('\0');
    if (z != std::string::npos) buf.resize(z);
    v = std::move(buf);
    return true;
  }

  void load(const std::string& format_name, int format_version) {
    {
      int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd < 0) throw IoError(path + ": cannot open for reading: " + errno_text(errno));
      struct stat st {};
      bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
      unsigned char head[9] = {};
      const ssize_t got = regular ? ::pread(fd, head, sizeof head, 0) : 0;
      ::close(fd);
      if (!regular) corrupt("not a regular file");
      // The writer always puts a version 2/3 superblock at offset 0: HDF5 then checksums all its
      // metadata. Refuse anything else before HDF5 parses it: with version 0/1 superblocks and v1
      // object headers nothing is checksummed and HDF5 1.10 trusts damaged metadata.
      static const unsigned char sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
      if (got < 9 || std::memcmp(head, sig, 8) != 0) corrupt("not an HDF5 file (no HDF5 signature)");
      if (head[8] != 2 && head[8] != 3)
        corrupt("HDF5 superblock version " + std::to_string(head[8]) +
                ": not a slurry archive (those have superblock version 2 or 3, with checksummed metadata)");
    }
    htri_t is = H5Fis_hdf5(path.c_str());
    if (is <= 0) {
      H5Eclear2(H5E_DEFAULT);
      corrupt("not an HDF5 file (no HDF5 signature)");
    }
    Hid fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    H5Pset_fclose_degree(fapl, H5F_CLOSE_STRONG);
    Hid file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl), H5Fclose);
    if (!file.ok()) corrupt("cannot open as HDF5 (truncated or damaged): " + hdf5_reason());

    std::string tag, fname;
    std::int64_t cver = 0, fver = 0;
    std::uint64_t count = 0, checksum = 0;
    if (!read_attr_str(file, kAttrContainer, tag) || tag != kContainerTag)
      corrupt("not a slurry archive (missing or wrong '" + std::string(kAttrContainer) + "' attribute)");
    if (!read_attr_i64(file, kAttrContainerVersion, cver) || cver != kContainerVersion)
      corrupt("unsupported archive container version " + std::to_string(cver));
    if (!read_attr_str(file, kAttrFormatName, fname)) corrupt("format name attribute missing or unreadable");
    if (!read_attr_i64(file, kAttrFormatVersion, fver)) corrupt("format version attribute missing or unreadable");
    if (fname != format_name) corrupt("has format '" + fname + "', expected '" + format_name + "'");
    if (fver != format_version)
      corrupt("format '" + fname + "' version " + std::to_string(fver) + ", expected version " + std::to_string(format_version));
    if (!read_attr_u64(file, kAttrCount, count) || !read_attr_u64(file, kAttrChecksum, checksum))
      corrupt("checksum attributes missing or unreadable (incomplete archive)");

    H5G_info_t gi{};
    if (H5Gget_info(file, &gi) < 0) corrupt("cannot list datasets: " + hdf5_reason());
    if (gi.nlinks != count)
      corrupt("holds " + std::to_string(gi.nlinks) + " datasets, header says " + std::to_string(count));

    struct stat st {};
    const std::uint64_t file_size = ::stat(path.c_str(), &st) == 0 ? static_cast<std::uint64_t>(st.st_size) : 0;
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (hsize_t i = 0; i < gi.nlinks; ++i) {
      ssize_t len = H5Lget_name_by_idx(file, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
      if (len <= 0 || len > 65536) corrupt("cannot read name of dataset #" + std::to_string(i));
      std::string name(static_cast<std::size_t>(len) + 1, '\0');
      if (H5Lget_name_by_idx(file, ".", H5_INDEX_CRT_ORDER, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0)
        corrupt("cannot read name of dataset #" + std::to_string(i));
      name.resize(static_cast<std::size_t>(len));
      Hid ds(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
      if (!ds.ok()) corrupt("cannot open dataset '" + name + "': " + hdf5_reason());
      Hid t(H5Dget_type(ds), H5Tclose);
      Hid s(H5Dget_space(ds), H5Sclose);
      if (!t.ok() || !s.ok()) corrupt("cannot read type/shape of dataset '" + name + "'");
      Kind kind;
      const H5T_class_t cls = H5Tget_class(t);
      const std::size_t tsz = H5Tget_size(t);
      if (cls == H5T_FLOAT && tsz == 8) kind = Kind::F64;
      else if (cls == H5T_INTEGER && tsz == 8 && H5Tget_sign(t) == H5T_SGN_2) kind = Kind::I64;
      else if (cls == H5T_INTEGER && tsz == 8 && H5Tget_sign(t) == H5T_SGN_NONE) kind = Kind::U64;
      else if (cls == H5T_INTEGER && tsz == 1 && H5Tget_sign(t) == H5T_SGN_NONE) kind = Kind::Str;
      else corrupt("dataset '" + name + "' has an unsupported datatype");
      if (H5Sget_simple_extent_ndims(s) != 1) corrupt("dataset '" + name + "' is not 1-D");
      hsize_t dims[1] = {0};
      H5Sget_simple_extent_dims(s, dims, nullptr);
      const std::uint64_t nbytes = static_cast<std::uint64_t>(dims[0]) * kind_size(kind);
      if (dims[0] > file_size || nbytes > file_size)
        corrupt("dataset '" + name + "' claims " + std::to_string(nbytes) + " bytes, more than the file holds");
      Entry e{kind, static_cast<std::size_t>(dims[0]), std::vector<unsigned char>(static_cast<std::size_t>(nbytes))};
      if (e.n > 0 && H5Dread(ds, mem_type(kind), H5S_ALL, H5S_ALL, H5P_DEFAULT, e.bytes.data()) < 0)
        corrupt("cannot read dataset '" + name + "' (truncated?): " + hdf5_reason());
      hash_dataset(h, name, kind, e.bytes.data(), e.n);
      order.push_back(name);
      data.emplace(name, std::move(e));
    }
    if (h != checksum) corrupt("checksum mismatch (data damaged)");
  }
};

H5Reader::H5Reader(const std::string& path, const std::string& format_name, int format_version)
    : impl_(std::make_unique<Impl>()) {
  quiet_hdf5();
  impl_->path = path;
  try {
    impl_->load(format_name, format_version);
  } catch (const IoError&) {
    throw;
  } catch (const CorruptFile&) {
    H5Eclear2(H5E_DEFAULT);
    throw;
  } catch (const std::bad_alloc&) {
    throw CorruptFile(path + ": implausible dataset sizes (out of memory while reading)");
  } catch (const std::length_error&) {
    throw CorruptFile(path + ": implausible dataset sizes");
  }
}

H5Reader::~H5Reader() = default;
H5Reader::H5Reader(H5Reader&&) noexcept = default;
H5Reader& H5Reader::operator=(H5Reader&&) noexcept = default;

bool H5Reader::has(const std::string& name) const { return impl_->data.count(name) != 0; }
std::vector<std::string> H5Reader::names() const { return impl_->order; }
const std::string& H5Reader::path() const noexcept { return impl_->path; }

std::vector<double> H5Reader::get_f64(const std::string& name) const {
  const auto& e = impl_->entry(name, Kind::F64);
  std::vector<double> v(e.n);
  if (e.n) std::memcpy(v.data(), e.bytes.data(), e.bytes.size());
  return v;
}
std::vector<std::int64_t> H5Reader::get_i64(const std::string& name) const {
  const auto& e = impl_->entry(name, Kind::I64);
  std::vector<std::int64_t> v(e.n);
  if (e.n) std::memcpy(v.data(), e.bytes.data(), e.bytes.size());
  return v;
}
std::vector<std::uint64_t> H5Reader::get_u64(const std::string& name) const {
  const auto& e = impl_->entry(name, Kind::U64);
  std::vector<std::uint64_t> v(e.n);
  if (e.n) std::memcpy(v.data(), e.bytes.data(), e.bytes.size());
  return v;
}
std::string H5Reader::get_string(const std::string& name) const {
  const auto& e = impl_->entry(name, Kind::Str);
  return std::string(reinterpret_cast<const char*>(e.bytes.data()), e.n);
}

}  // namespace slurry::io
