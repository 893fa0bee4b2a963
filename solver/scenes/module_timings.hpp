// Wall time per module of a scene's step (the cost breakdown a run prints at its end).
#pragma once
#include <chrono>
#include <string>

namespace slurry {

enum class Module { spatial_sort, map_volume, lattice_moments, interpolate, neighbour_search, contacts, drag, lubrication,
                    spread_force, lattice, rotation, integrate, diagnostics, immersed_boundary };
inline constexpr int kModules = 14;
inline constexpr const char* kModuleNames[kModules] = {
    "spatial_sort", "map_volume", "lattice_moments", "interpolate", "neighbour_search", "contacts", "drag", "lubrication",
    "spread_force", "lattice", "rotation", "integrate", "diagnostics", "immersed_boundary"};
struct ModuleTimings { double seconds[kModules] = {}; };
class ModuleClock {
 public:
  explicit ModuleClock(ModuleTimings& t) : t_(t), last_(std::chrono::steady_clock::now()) {}
  void lap(Module m) {
    const auto now = std::chrono::steady_clock::now();
    t_.seconds[static_cast<int>(m)] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }
 private:
  ModuleTimings& t_;
  std::chrono::steady_clock::time_point last_;
};

// "lattice 61.0%, drag 12.3%, ...": each module's share of the total, those never timed left out.
std::string module_shares(const ModuleTimings& t);

}  // namespace slurry
