// Restart-file container on top of the HDF5 C API.
//
// An archive is a single HDF5 file holding flat, 1-D datasets (f64, i64, u64, string) plus root
// attributes: the format name and version chosen by the caller and an FNV-1a 64 checksum over every
// dataset (name, kind, length and raw little-endian bytes, in put order). Writing goes to
// `<path>.tmp`, which commit() fsyncs and renames atomically onto `<path>`, so a crash or a failure
// never leaves a half-written file under the final name.
//
// The reader verifies format name/version and the checksum when it is constructed, keeps the
// verified bytes in memory (the file is closed again before the constructor returns) and turns
// every problem with the file into CorruptFile.
//
// The writer builds the archive in memory (HDF5 core driver) and writes it with plain POSIX calls in
// commit(): peak memory is about twice the archive size during commit(), and a failing disk (ENOSPC,
// EFBIG, EIO) is reported with its errno text without ever putting HDF5 into an error state.
//
// Threading: the HDF5 library is serialised internally; do not share one H5Writer between threads.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace slurry::io {

// Cannot write/read: disk full, permissions, missing directory, ... (message has path and reason).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The file exists but is not a valid archive of the requested format: truncated, checksum mismatch,
// not HDF5 at all, wrong format name or version, missing dataset, wrong dataset type.
struct CorruptFile : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// FNV-1a 64-bit hash (offset basis 0xcbf29ce484222325, prime 0x100000001b3). Exposed for tests and
// for callers that want to fingerprint data the same way the archive does.
std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = 0xcbf29ce484222325ULL) noexcept;

// Writes n bytes to path + ".tmp" and renames it onto path (atomic replace). With durable, fsyncs the
// file before and the directory after the rename. Throws IoError("<file>: <step>: <strerror>") and
// removes the .tmp on failure (if only the directory fsync fails, the complete file stays in place).
void write_file_atomically(const std::string& path, const void* data, std::size_t n, bool durable);

class H5Writer {
 public:
  // Creates (truncates) final_path + ".tmp". Throws IoError if it cannot be created.
  // format_name must be non-empty.
  H5Writer(std::string final_path, std::string format_name, int format_version);
  ~H5Writer();  // without commit(): closes and removes the .tmp; never throws

  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;
  H5Writer(H5Writer&&) noexcept;
  H5Writer& operator=(H5Writer&&) noexcept;

  // Dataset names: non-empty, no '/', unique within the archive, not "." (std::invalid_argument
  // otherwise; std::logic_error after commit()). The data is copied at once (the caller may free it).
  // data may be null when n == 0.
  void put(const std::string& name, const double* data, std::size_t n);
  void put(const std::string& name, const std::vector<double>& v);
  template <class Alloc>  // a CellField (deduced, so a braced list still means std::vector<double>)
  void put(const std::string& name, const std::vector<double, Alloc>& v) { put(name, v.data(), v.size()); }
  void put_i64(const std::string& name, const std::vector<std::int64_t>& v);
  void put_u64(const std::string& name, const std::vector<std::uint64_t>& v);
  void put_string(const std::string& name, const std::string& s);  // any bytes, including '\0'

  // Writes checksum + format attributes, closes, fsyncs the file, renames .tmp -> final, fsyncs the
  // directory. On failure throws IoError("<path>: <step>: <reason>") and removes the .tmp. If only
  // the final directory fsync fails the (complete, valid) final file is left in place.
  // Calling commit() twice throws std::logic_error.
  void commit();

  const std::string& path() const noexcept;  // final path
  const std::string& tmp_path() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class H5Reader {
 public:
  // Opens, checks format name + version, reads and verifies every dataset against the checksum.
  // Throws IoError if the file does not exist / cannot be opened for reading (errno-level problem),
  // CorruptFile for everything else (garbage, truncation, checksum, format, version).
  H5Reader(const std::string& path, const std::string& format_name, int format_version);
  ~H5Reader();
  H5Reader(H5Reader&&) noexcept;
  H5Reader& operator=(H5Reader&&) noexcept;
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  bool has(const std::string& name) const;
  std::vector<std::string> names() const;  // in put order

  // Missing dataset or a dataset of another kind -> CorruptFile naming path and dataset.
  std::vector<double> get_f64(const std::string& name) const;
  std::vector<std::int64_t> get_i64(const std::string& name) const;
  std::vector<std::uint64_t> get_u64(const std::string& name) const;
  std::string get_string(const std::string& name) const;

  const std::string& path() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace slurry::io
