// The commands of flexstress-fea: `modes` (normal modes of a body model), `influence` (stress
// influence coefficients of the METHOD.md §3 load cases) and `model` (the effective body model
// after --set overrides, checked and written as TOML, for tools that read body models
// themselves: nodal-beam bodies in sim).
#pragma once

#include <string>
#include <vector>

#include "common/provenance.h"

namespace flexstress::fea {

struct ModesOptions {
  std::string model_path;
  std::string output_path;
  int n_modes = -1;  ///< overrides [modes] count when > 0
  bool quiet = false;
  std::vector<std::string> overrides;  ///< --set PATH=VALUE on the body model
  /// When set, also the influence file (as `influence` would write it), in the same run: one
  /// mesh reading and assembly, and one factorisation when the static cases use the modal supports.
  std::string influence_path;
  /// @throws InputError naming the option.
  void Validate() const;
  std::string Describe() const;
};

struct ModesSummary {
  int n_dofs = 0;
  int n_free = 0;
  int n_modes = 0;
  double omega_1_rad_s = 0;
  int n_stiffening_cases = 0;  ///< load cases with axial force (their G_c are in the file)
  std::string solver;          ///< "dense" or "shift-invert Lanczos"
  double stiffness_nonzeros = 0;
  double factor_nonzeros = 0;  ///< sparse solver: nonzeros of the Cholesky factor
  double mass_kg = 0;
  double peak_memory_MiB = 0;
  double assembly_seconds = 0;  ///< K and M
  double eigen_seconds = 0;     ///< reduction to the free dofs, factorisation, eigen iterations
  double stress_seconds = 0;    ///< modal stresses at the nodes (solids)
  double seconds = 0;           ///< all but writing the file
  SummaryRecord Record() const;
};

ModesSummary RunModes(const ModesOptions& options);

struct InfluenceOptions {
  std::string model_path;
  std::string modes_path;
  std::string output_path;
  bool quiet = false;
  std::vector<std::string> overrides;
  void Validate() const;
  std::string Describe() const;
};

struct InfluenceSummary {
  int n_cases = 0;
  int n_elements = 0;
  int n_stiffened_basis = 0;  ///< size of the stiffened recovery's Ritz basis (0: no axial force)
  std::string case_set;
  int n_free_dofs = 0;
  double peak_memory_MiB = 0;
  double solve_seconds = 0;   ///< assembly, factorisation and the solve of all cases
  double stress_seconds = 0;  ///< stresses (solids: at the nodes) and reactions
  double seconds = 0;         ///< all but writing the file
  SummaryRecord Record() const;
};

InfluenceSummary RunInfluence(const InfluenceOptions& options);

struct ModelOptions {
  std::string model_path;
  std::string output_path;  ///< effective body model (TOML)
  bool quiet = false;
  std::vector<std::string> overrides;
  void Validate() const;
  std::string Describe() const;
};

/// Parses the model with its overrides (every check of `modes` and `influence` applies) and
/// writes the result. @throws InputError naming the file, key or override.
void RunModel(const ModelOptions& options);

}  // namespace flexstress::fea
