// The two commands of flexstress-fea: `modes` (normal modes of a body model) and `influence`
// (stress influence coefficients of the METHOD.md §3 load cases).
#pragma once

#include <string>

namespace flexstress::fea {

struct ModesOptions {
  std::string model_path;
  std::string output_path;
  int n_modes = -1;  ///< overrides [modes] count when > 0
  bool quiet = false;
  /// @throws InputError naming the option.
  void Validate() const;
  std::string Describe() const;
};

struct ModesSummary {
  int n_dofs = 0;
  int n_free = 0;
  int n_modes = 0;
  double omega_1_rad_s = 0;
  double seconds = 0;
};

ModesSummary RunModes(const ModesOptions& options);

struct InfluenceOptions {
  std::string model_path;
  std::string modes_path;
  std::string output_path;
  bool quiet = false;
  void Validate() const;
  std::string Describe() const;
};

struct InfluenceSummary {
  int n_cases = 0;
  int n_elements = 0;
  std::string case_set;
  double seconds = 0;
};

InfluenceSummary RunInfluence(const InfluenceOptions& options);

}  // namespace flexstress::fea
