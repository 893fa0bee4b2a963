// libFuzzer target: the run-spec parser (slurry::parse_run_spec) on arbitrary text.
//
// The input is the spec text. Lines of the form "#set key.path=value" (YAML comments, so the
// parser ignores them) are also passed as --set overrides, so the override path is fuzzed too.
// Contract checked: parse_run_spec either returns a spec whose values are inside the schema's
// ranges or throws SpecError. Any other exception, a crash or a sanitizer report is a finding.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "io/spec.hpp"

namespace {

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_spec: %s: %s\n", what, detail.c_str());
  std::abort();
}

void check_range(const char* path, double v) {
  double lo, hi;
  if (!slurry::schema_range(path, lo, hi)) finding("schema lost a key", path);
  // NaN fails both comparisons, so it is caught here as well
  if (!(v >= lo && v <= hi) && !(std::isinf(v) && std::string(path) == "numerics.lambda_over_d"))
    finding("accepted a value outside the schema range", std::string(path) + " = " + std::to_string(v));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  for (std::size_t pos = 0; pos < text.size();) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    if (text.compare(pos, 5, "#set ") == 0) overrides.push_back(text.substr(pos + 5, end - pos - 5));
    pos = end + 1;
  }
  try {
    const slurry::RunSpec s = slurry::parse_run_spec(text, overrides, "fuzz.yaml");
    check_range("suspension.solids_fraction", s.solids_fraction);
    check_range("suspension.density_ratio", s.density_ratio);
    check_range("suspension.re_inf", s.re_inf);
    check_range("suspension.d_over_nx", s.d_over_nx);
    check_range("numerics.d_over_dx", s.d_over_dx);
    check_range("numerics.lambda_over_d", s.lambda_over_d);
    check_range("numerics.u_inf_lattice", s.u_inf_lattice);
    check_range("run.duration", s.duration);
    check_range("run.threads", s.threads);
    if (!s.resolved.IsMap()) finding("resolved spec is not a map", "");
  } catch (const slurry::SpecError&) {
    // the documented way to refuse a spec
  } catch (const std::exception& e) {
    finding("exception other than SpecError escaped", e.what());
  }
  return 0;
}
