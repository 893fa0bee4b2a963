// libFuzzer target: the restart-file reader (slurry::io::H5Reader) on arbitrary bytes.
//
// The bytes are written to a private temporary file (the reader opens a path, as `slurry resume`
// does) and opened as a "slurry-restart" version 1 archive. Contract checked: the reader either
// accepts the file, and then every dataset it lists reads back with its own kind, or throws
// CorruptFile. Any other exception (IoError included: the file exists and is readable), a crash,
// a hang or a sanitizer report is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "io/h5archive.hpp"

// HDF5 1.10 leaks small free-list blocks when it fails on damaged files; that is inside libhdf5.
extern "C" const char* __lsan_default_suppressions() { return "leak:libhdf5\n"; }

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_restart: %s: %s\n", what, detail.c_str());
  std::abort();
}

const std::string& temp_path() {
  static const std::string p = [] {
    const char* dir = std::getenv("TMPDIR");
    std::string t = std::string(dir && *dir ? dir : "/tmp") + "/fuzz_restart_" + std::to_string(::getpid()) + ".h5";
    return t;
  }();
  return p;
}

void write_all(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) finding("cannot create the temporary file", path);
  if (size && std::fwrite(data, 1, size, f) != size) finding("cannot write the temporary file", path);
  std::fclose(f);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = temp_path();
  write_all(path, data, size);
  try {
    slurry::io::H5Reader r(path, "slurry-restart", 1);
    for (const auto& name : r.names()) {
      if (!r.has(name)) finding("listed dataset not found", name);
      // exactly one of the four getters must succeed for each dataset
      int kinds = 0;
      try { (void)r.get_f64(name); ++kinds; } catch (const slurry::io::CorruptFile&) {}
      try { (void)r.get_i64(name); ++kinds; } catch (const slurry::io::CorruptFile&) {}
      try { (void)r.get_u64(name); ++kinds; } catch (const slurry::io::CorruptFile&) {}
      try { (void)r.get_string(name); ++kinds; } catch (const slurry::io::CorruptFile&) {}
      if (kinds != 1) finding("dataset readable as other than exactly one kind", name);
    }
  } catch (const slurry::io::CorruptFile&) {
    // the documented way to refuse a damaged file
  } catch (const std::exception& e) {
    finding("exception other than CorruptFile escaped", e.what());
  }
  ::unlink(path.c_str());
  return 0;
}
