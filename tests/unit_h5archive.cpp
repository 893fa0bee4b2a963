// Unit tests for slurry::io::H5Writer / H5Reader (restart-file container).
#include "io/h5archive.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>

#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using slurry::io::CorruptFile;
using slurry::io::H5Reader;
using slurry::io::H5Writer;
using slurry::io::IoError;

// HDF5 1.10 leaks small free-list blocks when it fails to open objects in damaged files (the
// corruption tests below do that thousands of times). Those leaks are inside libhdf5, not ours;
// keep LeakSanitizer (SLURRY_SANITIZE builds) quiet about them only.
extern "C" const char* __lsan_default_suppressions() { return "leak:libhdf5\n"; }

namespace {

constexpr const char* kFmt = "slurry-restart";
constexpr int kVer = 3;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "h5archive_test_XXXXXX").string();
    char* p = ::mkdtemp(tmpl.data());
    if (!p) throw std::runtime_error("mkdtemp failed");
    path = p;
  }
  ~TempDir() {
    std::error_code ec;
    fs::permissions(path, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& n) const { return (path / n).string(); }
};

std::vector<unsigned char> slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void spit(const std::string& p, const std::vector<unsigned char>& b) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(b.size()));
}

double from_bits(std::uint64_t b) { return std::bit_cast<double>(b); }

std::vector<double> special_doubles() {
  return {
      0.0,
      -0.0,
      1.0,
      -3.141592653589793,
      std::numeric_limits<double>::denorm_min(),
      -std::numeric_limits<double>::denorm_min(),
      from_bits(0x000fffffffffffffULL),  // largest subnormal
      std::numeric_limits<double>::min(),
      std::numeric_limits<double>::max(),
      std::numeric_limits<double>::infinity(),
      -std::numeric_limits<double>::infinity(),
      from_bits(0x7ff8000000000000ULL),  // canonical quiet NaN
      from_bits(0x7ff80000deadbeefULL),  // quiet NaN with payload
      from_bits(0xfff0000000000001ULL),  // negative signalling NaN, minimal payload
      from_bits(0x7ff4000000000abcULL),  // signalling NaN with payload
      0.1 + 0.2,
  };
}

void expect_bits_equal(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a[i]), std::bit_cast<std::uint64_t>(b[i])) << "index " << i;
}

// A small archive with every kind; returns the path.
std::string write_sample(const TempDir& d, const std::string& name = "sample.h5") {
  const std::string p = d.file(name);
  H5Writer w(p, kFmt, kVer);
  w.put("f", special_doubles());
  w.put_i64("i", {0, -1, 42, std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::max()});
  w.put_u64("u", {0, 1, std::numeric_limits<std::uint64_t>::max(), 0x0123456789abcdefULL});
  w.put_string("s", std::string("scene: \"bed\"\n\0tail", 18));
  w.commit();
  return p;
}

void expect_sample(const H5Reader& r) {
  expect_bits_equal(r.get_f64("f"), special_doubles());
  EXPECT_EQ(r.get_i64("i"), (std::vector<std::int64_t>{0, -1, 42, std::numeric_limits<std::int64_t>::min(),
                                                        std::numeric_limits<std::int64_t>::max()}));
  EXPECT_EQ(r.get_u64("u"),
            (std::vector<std::uint64_t>{0, 1, std::numeric_limits<std::uint64_t>::max(), 0x0123456789abcdefULL}));
  EXPECT_EQ(r.get_string("s"), std::string("scene: \"bed\"\n\0tail", 18));
}

}  // namespace

TEST(H5Archive, Fnv1a64KnownVectors) {
  EXPECT_EQ(slurry::io::fnv1a64("", 0), 0xcbf29ce484222325ULL);
  EXPECT_EQ(slurry::io::fnv1a64("a", 1), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(slurry::io::fnv1a64("foobar", 6), 0x85944171f73967e8ULL);
}

TEST(H5Archive, RoundTripEveryTypeBitExact) {
  TempDir d;
  const std::string p = d.file("rt.h5");
  std::vector<double> big(100000);
  std::mt19937_64 rng(7);
  for (auto& x : big) x = from_bits(rng());  // arbitrary bit patterns, incl. NaNs with random payloads
  {
    H5Writer w(p, kFmt, kVer);
    w.put("special", special_doubles());
    w.put("random_bits", big.data(), big.size());
    w.put("empty_f64", std::vector<double>{});
    w.put("null_ptr_empty", nullptr, 0);
    w.put_i64("i64", {std::numeric_limits<std::int64_t>::min(), -1, 0, 1, std::numeric_limits<std::int64_t>::max()});
    w.put_i64("empty_i64", {});
    w.put_u64("u64", {0, 1, 0x8000000000000000ULL, std::numeric_limits<std::uint64_t>::max()});
    w.put_u64("empty_u64", {});
    w.put_string("text", "particles: 1200\nseed: 42\n\xc2\xb5m");
    w.put_string("binary", std::string("\0\x01\xff\0", 4));
    w.put_string("empty_string", "");
    w.put("name with spaces.and-dots", std::vector<double>{2.5});
    w.commit();
  }
  EXPECT_TRUE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p + ".tmp"));

  H5Reader r(p, kFmt, kVer);
  expect_bits_equal(r.get_f64("special"), special_doubles());
  expect_bits_equal(r.get_f64("random_bits"), big);
  EXPECT_TRUE(r.get_f64("empty_f64").empty());
  EXPECT_TRUE(r.get_f64("null_ptr_empty").empty());
  EXPECT_EQ(r.get_i64("i64"), (std::vector<std::int64_t>{std::numeric_limits<std::int64_t>::min(), -1, 0, 1,
                                                         std::numeric_limits<std::int64_t>::max()}));
  EXPECT_TRUE(r.get_i64("empty_i64").empty());
  EXPECT_EQ(r.get_u64("u64"),
            (std::vector<std::uint64_t>{0, 1, 0x8000000000000000ULL, std::numeric_limits<std::uint64_t>::max()}));
  EXPECT_TRUE(r.get_u64("empty_u64").empty());
  EXPECT_EQ(r.get_string("text"), "particles: 1200\nseed: 42\n\xc2\xb5m");
  EXPECT_EQ(r.get_string("binary"), std::string("\0\x01\xff\0", 4));
  EXPECT_EQ(r.get_string("empty_string"), "");
  EXPECT_EQ(r.get_f64("name with spaces.and-dots"), std::vector<double>{2.5});
  EXPECT_TRUE(r.has("text"));
  EXPECT_FALSE(r.has("nope"));
  const std::vector<std::string> order{"special",   "random_bits", "empty_f64", "null_ptr_empty",
                                       "i64",       "empty_i64",   "u64",       "empty_u64",
                                       "text",      "binary",      "empty_string", "name with spaces.and-dots"};
  EXPECT_EQ(r.names(), order);
}

TEST(H5Archive, IdenticalContentGivesIdenticalBytes) {
  TempDir d;
  const auto a = write_sample(d, "a.h5");
  const auto b = write_sample(d, "b.h5");
  EXPECT_EQ(slurp(a), slurp(b));
}

TEST(H5Archive, MissingDatasetAndWrongKindAreCorruptFileNamingIt) {
  TempDir d;
  const auto p = write_sample(d);
  H5Reader r(p, kFmt, kVer);
  try {
    r.get_string("velocity_x");
    FAIL() << "expected CorruptFile";
  } catch (const CorruptFile& e) {
    EXPECT_NE(std::string(e.what()).find("velocity_x"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
  EXPECT_THROW(r.get_f64("missing"), CorruptFile);
  EXPECT_THROW(r.get_i64("u"), CorruptFile);
  EXPECT_THROW(r.get_u64("i"), CorruptFile);
  EXPECT_THROW(r.get_f64("s"), CorruptFile);
  EXPECT_THROW(r.get_string("f"), CorruptFile);
}

TEST(H5Archive, ChecksumDetectsFlippedByteInDataRegion) {
  TempDir d;
  const std::string p = d.file("flip.h5");
  std::vector<double> v(4096);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = 1.0 + static_cast<double>(i) * 0.25;
  {
    H5Writer w(p, kFmt, kVer);
    w.put("u", v);
    w.commit();
  }
  auto bytes = slurp(p);
  // Locate the raw data of element 1000 in the file and flip one bit of its mantissa.
  const double marker = v[1000];
  unsigned char mb[8];
  std::memcpy(mb, &marker, 8);
  auto it = std::search(bytes.begin(), bytes.end(), mb, mb + 8);
  ASSERT_NE(it, bytes.end());
  *(it + 2) ^= 0x10;
  spit(p, bytes);
  try {
    H5Reader r(p, kFmt, kVer);
    FAIL() << "flipped byte not detected";
  } catch (const CorruptFile& e) {
    EXPECT_NE(std::string(e.what()).find("checksum"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

// Every single-byte corruption anywhere in the file is either refused with CorruptFile or (for
// bytes HDF5 never interprets, e.g. padding) harmless; never a crash, abort or wrong data.
TEST(H5Archive, EveryByteFlipRefusedOrHarmless) {
  TempDir d;
  const auto p = write_sample(d);
  const auto good = slurp(p);
  const std::string q = d.file("mutant.h5");
  std::size_t refused = 0;
  for (std::size_t off = 0; off < good.size(); ++off) {
    auto b = good;
    b[off] ^= 0xff;
    spit(q, b);
    try {
      H5Reader r(q, kFmt, kVer);
      expect_sample(r);
      if (::testing::Test::HasFailure()) {
        ADD_FAILURE() << "wrong data accepted after flipping byte " << off;
        return;
      }
    } catch (const CorruptFile&) {
      ++refused;
    }
  }
  EXPECT_GT(refused, good.size() / 2);
}

TEST(H5Archive, TruncatedFileRefusedAtEveryLength) {
  TempDir d;
  const auto p = write_sample(d);
  const auto good = slurp(p);
  const std::string q = d.file("trunc.h5");
  for (std::size_t len = 0; len < good.size(); ++len) {
    spit(q, std::vector<unsigned char>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(len)));
    EXPECT_THROW(H5Reader(q, kFmt, kVer), CorruptFile) << "length " << len << " of " << good.size();
  }
}

TEST(H5Archive, TruncatedLargeFileRefused) {
  TempDir d;
  const std::string p = d.file("large.h5");
  {
    H5Writer w(p, kFmt, kVer);
    w.put("a", std::vector<double>(200000, 1.5));
    w.put("b", std::vector<double>(200000, -2.5));
    w.commit();
  }
  const auto good = slurp(p);
  for (std::size_t cut : {good.size() - 1, good.size() - 4096, good.size() / 2, std::size_t{4096}, std::size_t{100}}) {
    spit(p + ".cut", std::vector<unsigned char>(good.begin(), good.begin() + static_cast<std::ptrdiff_t>(cut)));
    try {
      H5Reader r(p + ".cut", kFmt, kVer);
      ADD_FAILURE() << "truncation to " << cut << " accepted";
    } catch (const CorruptFile& e) {
      EXPECT_NE(std::string(e.what()).find(p + ".cut"), std::string::npos) << e.what();
    }
  }
}

TEST(H5Archive, GarbageFilesRefused) {
  TempDir d;
  const std::string q = d.file("garbage.h5");
  std::mt19937 rng(1234);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<unsigned char> b(static_cast<std::size_t>(rng() % 20000));
    for (auto& c : b) c = static_cast<unsigned char>(rng());
    if (trial % 2 == 1 && b.size() >= 8) {  // valid HDF5 signature followed by garbage
      const unsigned char sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
      std::copy(sig, sig + 8, b.begin());
    }
    spit(q, b);
    EXPECT_THROW(H5Reader(q, kFmt, kVer), CorruptFile) << "trial " << trial;
  }
  spit(q, {});
  EXPECT_THROW(H5Reader(q, kFmt, kVer), CorruptFile);
  std::ofstream(q) << "# not an archive\nstep: 12\n";
  EXPECT_THROW(H5Reader(q, kFmt, kVer), CorruptFile);
}

// A plain HDF5 file (library default: superblock version 0, v1 object headers, no metadata
// checksums) is refused before HDF5 parses its metadata (tests/fuzz/corpus/restart has one).
TEST(H5Archive, UnchecksummedSuperblockVersionRefused) {
  TempDir d;
  const std::string q = d.file("plain.h5");
  hid_t f = H5Fcreate(q.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  H5Fclose(f);
  try {
    H5Reader r(q, kFmt, kVer);
    FAIL() << "version 0 superblock accepted";
  } catch (const CorruptFile& e) {
    EXPECT_NE(std::string(e.what()).find("superblock version 0"), std::string::npos) << e.what();
  }
}

TEST(H5Archive, WrongFormatVersionOrNameRefused) {
  TempDir d;
  const auto p = write_sample(d);
  try {
    H5Reader r(p, kFmt, kVer + 1);
    FAIL() << "wrong version accepted";
  } catch (const CorruptFile& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p), std::string::npos) << m;
    EXPECT_NE(m.find("version 3"), std::string::npos) << m;
    EXPECT_NE(m.find("expected version 4"), std::string::npos) << m;
  }
  EXPECT_THROW(H5Reader(p, "slurry-snapshot", kVer), CorruptFile);
  EXPECT_NO_THROW(H5Reader(p, kFmt, kVer));
}

TEST(H5Archive, MissingFileIsIoError) {
  TempDir d;
  EXPECT_THROW(H5Reader(d.file("does_not_exist.h5"), kFmt, kVer), IoError);
}

TEST(H5Archive, DestructorWithoutCommitLeavesNoFile) {
  TempDir d;
  const std::string p = d.file("abandoned.h5");
  {
    H5Writer w(p, kFmt, kVer);
    w.put("x", std::vector<double>(1000, 1.0));
    EXPECT_TRUE(fs::exists(p + ".tmp"));
  }
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p + ".tmp"));
  // Same when unwinding from an exception, and an older committed file stays untouched.
  write_sample(d, "abandoned.h5");
  const auto before = slurp(p);
  try {
    H5Writer w(p, kFmt, kVer);
    w.put("x", std::vector<double>(10, 2.0));
    throw std::runtime_error("solver blew up");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(p + ".tmp"));
  EXPECT_EQ(slurp(p), before);
  H5Reader r(p, kFmt, kVer);
  expect_sample(r);
}

TEST(H5Archive, CommitReplacesExistingFileAndStaleTmp) {
  TempDir d;
  const std::string p = d.file("r.h5");
  write_sample(d, "r.h5");
  spit(p + ".tmp", {1, 2, 3});  // left over from a crashed run
  {
    H5Writer w(p, kFmt, kVer);
    w.put("only", std::vector<double>{9.0});
    w.commit();
    EXPECT_THROW(w.commit(), std::logic_error);
  }
  H5Reader r(p, kFmt, kVer);
  EXPECT_EQ(r.names(), std::vector<std::string>{"only"});
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST(H5Archive, InvalidNamesRejected) {
  TempDir d;
  H5Writer w(d.file("n.h5"), kFmt, kVer);
  EXPECT_THROW(w.put("", std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(w.put("a/b", std::vector<double>{1}), std::invalid_argument);
  EXPECT_THROW(w.put(".", std::vector<double>{1}), std::invalid_argument);
  w.put("a", std::vector<double>{1});
  EXPECT_THROW(w.put_i64("a", {1}), std::invalid_argument);
  EXPECT_THROW(w.put("p", nullptr, 3), std::invalid_argument);
  w.commit();
  H5Reader r(d.file("n.h5"), kFmt, kVer);
  EXPECT_EQ(r.names(), std::vector<std::string>{"a"});
}

TEST(H5Archive, CreateInMissingDirectoryThrowsIoError) {
  TempDir d;
  const std::string p = d.file("no/such/dir/r.h5");
  try {
    H5Writer w(p, kFmt, kVer);
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p), std::string::npos) << m;
    EXPECT_NE(m.find("No such file or directory"), std::string::npos) << m;
  }
}

TEST(H5Archive, CommitToUnwritableDirectoryThrowsIoError) {
  if (::geteuid() == 0) GTEST_SKIP() << "running as root: directory permissions are not enforced";
  TempDir d;
  const std::string p = d.file("r.h5");
  H5Writer w(p, kFmt, kVer);
  w.put("x", std::vector<double>(100, 3.0));
  fs::permissions(d.path, fs::perms::owner_read | fs::perms::owner_exec, fs::perm_options::replace);
  try {
    w.commit();
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(p), std::string::npos) << m;
    EXPECT_NE(m.find("Permission denied"), std::string::npos) << m;
  }
  fs::permissions(d.path, fs::perms::owner_all, fs::perm_options::replace);
  EXPECT_FALSE(fs::exists(p));
}

// Works as root too: the rename target is a non-empty directory, so the rename fails.
TEST(H5Archive, CommitFailingRenameThrowsIoErrorAndRemovesTmp) {
  TempDir d;
  const std::string p = d.file("r.h5");
  fs::create_directory(p);
  std::ofstream(p + "/keep") << "x";
  H5Writer w(p, kFmt, kVer);
  w.put("x", std::vector<double>(100, 3.0));
  try {
    w.commit();
    FAIL() << "expected IoError";
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(p + ".tmp"));
  EXPECT_TRUE(fs::is_directory(p));
}

// Disk-full stand-in: RLIMIT_FSIZE makes write(2) fail with EFBIG once the file passes the limit.
TEST(H5Archive, WriteFailureThrowsIoErrorWithReasonAndLeavesNothing) {
  TempDir d;
  const std::string p = d.file("big.h5");
  rlimit old{};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  auto old_handler = ::signal(SIGXFSZ, SIG_IGN);
  rlimit lim = old;
  lim.rlim_cur = 256 * 1024;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &lim), 0);
  std::string msg;
  try {
    H5Writer w(p, kFmt, kVer);
    w.put("a", std::vector<double>(16 * 1024, 1.0));   // 128 KiB: fits
    w.put("b", std::vector<double>(64 * 1024, 2.0));   // 512 KiB: exceeds
    w.put("c", std::vector<double>(64 * 1024, 2.0));
    w.commit();
  } catch (const IoError& e) {
    msg = e.what();
  }
  ::setrlimit(RLIMIT_FSIZE, &old);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_NE(msg.find("File too large"), std::string::npos) << msg;
  EXPECT_NE(msg.find(p), std::string::npos) << msg;
  EXPECT_FALSE(fs::exists(p));
  EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST(H5Archive, MovedWriterStillCommits) {
  TempDir d;
  const std::string p = d.file("m.h5");
  H5Writer a(p, kFmt, kVer);
  a.put("x", std::vector<double>{1, 2});
  H5Writer b(std::move(a));
  b.put("y", std::vector<double>{3});
  b.commit();
  H5Reader r(p, kFmt, kVer);
  EXPECT_EQ(r.get_f64("y"), std::vector<double>{3});
}
