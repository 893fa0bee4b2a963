// Run identity: FNV-1a 64 of the canonical resolved spec (physics keys only, sorted, defaults
// filled in) and the solver version. Keys with `physics: false` in the schema stay out.
#pragma once
#include <cstdint>
#include <string>

#include "run_schema.hpp"

namespace slurry::pipe {

std::uint64_t fnv1a64(const std::string& data);
// "key=value\n" lines for every physics key, sorted by key path.
std::string canonical_text(const FlatSpec& resolved);
// 16 lower-case hex digits.
std::string run_id(const FlatSpec& resolved, const std::string& solver_version);

}  // namespace slurry::pipe
