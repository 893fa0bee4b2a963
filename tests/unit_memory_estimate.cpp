// The memory estimate of `slurry info` (LatticeUnits::memory_bytes) against the bytes the scene
// really holds (PeriodicSettling::memory, counted from container capacities), for the settings
// that change it: resolution, kernel width, uniform mapping, rotation, contacts and lubrication off.
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

#include "scene_helpers.hpp"

using namespace slurry;

namespace {

struct Case {
  const char* name;
  std::vector<std::string> overrides;
};
void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class MemoryEstimate : public ::testing::TestWithParam<Case> {};

TEST_P(MemoryEstimate, WithinFifteenPercentOfTheCountedBytes) {
  const RunSpec spec = test::spec_with(GetParam().overrides);
  const LatticeUnits lu = derive_lattice_units(spec);
  PeriodicSettling scene(spec, lu);
  scene.initialise();
  for (int s = 0; s < 3; ++s) scene.step();  // every array at its working size
  const double counted = scene.memory().total(double(lu.n_cells), double(lu.n_particles));
  // 15%: the estimate assumes 6 phi pairs per particle within the cut-off, scaled to the Verlet
  // list's radius, and 1.5x vector growth for the pair arrays; the counted pairs per particle vary
  // with the packing and the list's age (about 3.1 in the list at phi = 0.35), and the per-cell
  // neighbour-search lists and the per-thread counts of the plane lists are not in the estimate.
  std::printf("%s: estimate %.0f B, counted %.0f B, ratio %.3f\n", GetParam().name, lu.memory_bytes, counted,
              lu.memory_bytes / counted);
  EXPECT_NEAR(lu.memory_bytes / counted, 1.0, 0.15)
      << GetParam().name << ": estimate " << lu.memory_bytes << " B, counted " << counted << " B";
}

INSTANTIATE_TEST_SUITE_P(
    Settings, MemoryEstimate,
    ::testing::Values(Case{"base_case", {}},
                      Case{"d2_lambda3", {"numerics.d_over_dx=2", "numerics.lambda_over_d=3"}},
                      Case{"d075_lambda1", {"numerics.d_over_dx=0.75", "numerics.lambda_over_d=1"}},
                      Case{"uniform", {"numerics.lambda_over_d=inf"}},
                      Case{"rotation", {"physics.rotation=true"}},
                      Case{"no_contacts_no_lubrication", {"physics.contacts=false", "physics.lubrication=false"}},
                      Case{"resolved", {"physics.coupling=resolved", "numerics.d_over_dx=8", "suspension.d_over_nx=0.125",
                                        "physics.rotation=true"}}),
    [](const ::testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

}  // namespace
