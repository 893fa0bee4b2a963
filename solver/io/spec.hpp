// Run spec: parsed and validated against schemas/run_spec.yaml (compiled in), then resolved.
#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace slurry {

// A bad spec: the message names the key path, the value and the allowed range. Exit code 2.
struct SpecError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct RunSpec {
  std::string scene = "periodic_settling";
  // suspension
  double solids_fraction = 0.35, density_ratio = 4.0, re_inf = 1.85, d_over_nx = 1.0 / 24.0;
  double box_shape[3] = {2, 1, 1};  // suspension.box_shape: the box's proportions lx : ly : lz
  bool resolved_coupling = false;   // physics.coupling == resolved (issue 20): spheres of 8-24 cells
  // numerics
  double d_over_dx = 1.0, lambda_over_d = 1.5;  // lambda_over_d = +inf: uniform mapping
  double u_inf_lattice = 0.02, trt_magic = 0.1875, min_tau_margin = 0.002, speed_guard = 0.25;
  double max_weight_overlap = 0.05, max_lubrication_damping = 3.0;
  bool u_inf_auto = true;        // numerics.u_inf_lattice: auto (u_inf_lattice then holds a placeholder)
  double overlap_target = 0.01;  // d: the peak contact overlap auto aims for
  // physics
  double drag_beta = 2.65;
  bool drag_superficial_re = false;  // physics.drag.reynolds == superficial
  bool drag_undisturbed = false;     // physics.drag.velocity == undisturbed
  bool contacts = true, lubrication = true, rotation = false;
  bool momentum_remedy = true;  // liquid_impulse
  bool mass_remedy = true;      // uniform_density
  double contact_time_steps = 10.0, max_solids_fraction_cell = 0.9;
  // tank (scene stirred_tank; docs/tank.md)
  int tank_side = 64;
  double tank_reynolds = 1440.0, tank_tip_speed = 0.1, tank_smagorinsky = 0.1;
  double tank_solids_fraction = 0.0, tank_shields = 48.0, tank_d_over_D = 0.0229, tank_density_ratio = 2.5;
  double tank_bed_fraction = 0.5;
  std::vector<double> tank_snapshot_revolutions;
  // run
  double duration = 50.0, sample_every = 0.1, restart_every = 10.0, snapshot_every = 0.0;
  double progress_every = 2.0;
  unsigned long long seed = 1;
  int threads = 0;

  YAML::Node resolved;  // every schema key with its value (nested maps)
};

// Parses YAML text (file contents) plus "key.path=value" overrides. Throws SpecError.
RunSpec parse_run_spec(const std::string& yaml_text, const std::vector<std::string>& overrides,
                       const std::string& source_name);
RunSpec load_run_spec(const std::string& path, const std::vector<std::string>& overrides);

// Allowed range of a numeric key from the schema (false if the key is unknown).
bool schema_range(const std::string& path, double& lo, double& hi);
// Whether a key enters a run's identity (schema `physics`, default true).
bool schema_changes_physics(const std::string& path);
// All schema key paths (for "did you mean").
std::vector<std::string> schema_keys();
// The schema as a Markdown table (slurry keys).
std::string schema_markdown();

}  // namespace slurry
