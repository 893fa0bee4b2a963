// Campaign spec: a base run spec plus sweep axes (product), zip groups and exclusions.
// Parsing validates against schemas/campaign_spec.yaml and schemas/run_spec.yaml.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "run_schema.hpp"

namespace slurry::pipe {

struct Axis {
  std::vector<std::string> keys;                 // one key, or several for a zip group
  std::vector<std::vector<std::string>> points;  // points[i][k]: value of keys[k] at point i
};

struct CampaignSpec {
  std::string name, description, root, path, text;
  FlatSpec base;  // given keys only (canonical)
  std::vector<Axis> axes;
  std::vector<std::map<std::string, std::vector<std::string>>> excludes;
  std::optional<double> until_error;
  double max_extend_factor = 8.0;
  std::vector<std::string> swept_keys() const;
};

struct RunPlan {
  std::size_t idx = 0;
  FlatSpec spec;                              // resolved: every schema key
  std::map<std::string, std::string> params;  // swept keys of this run
};

CampaignSpec parse_campaign(const std::string& text, const std::string& source);
CampaignSpec load_campaign(const std::string& path);
std::vector<RunPlan> expand(const CampaignSpec& c);

}  // namespace slurry::pipe
