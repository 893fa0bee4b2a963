// Small shared helpers: error types with exit codes, files, time, host, strings.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace slurry::pipe {

// Exit codes of `campaign` (documented in docs/campaigns.md).
enum Exit : int {
  kOk = 0,
  kUsage = 1,        // bad command line, unknown campaign/run
  kBadSpec = 2,      // invalid campaign or run spec
  kRunsFailed = 3,   // some runs failed, diverged, are not steady or are unfinished
  kDbBusy = 4,       // database locked longer than the busy timeout
  kInternal = 5,     // I/O or other error
};

struct SpecError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
struct DbBusy : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string read_file(const std::string& path);
bool file_exists(const std::string& path);
// Writes path.tmp then renames it over path.
void write_file_atomic(const std::string& path, const std::string& text);
double now_unix();
std::string now_iso();
std::string hostname();
bool pid_alive(long pid);
std::string trim(const std::string& s);
std::vector<std::string> split(const std::string& s, char sep);
std::string json_escape(const std::string& s);
std::size_t edit_distance(const std::string& a, const std::string& b);
std::string closest(const std::string& word, const std::vector<std::string>& candidates);
// Last `lines` lines of a text file ("" if unreadable).
std::string tail_file(const std::string& path, int lines);
// Formats a double with `sig` significant digits ("" for NaN).
std::string fmt_num(double x, int sig = 4);
// `path` relative to `base` where it lies inside it, else `path` unchanged.
std::string relative_if_inside(const std::string& path, const std::string& base);
// "2%" -> 0.02, "0.02" -> 0.02. Throws UsageError.
double parse_fraction(const std::string& s);

}  // namespace slurry::pipe
