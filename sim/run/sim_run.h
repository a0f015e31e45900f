// The flexstress-sim command: read a scene, simulate, write the trajectory file.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "common/axial_indicator.h"
#include "common/linear_range.h"
#include "common/provenance.h"
#include "sim/run/ida_integrator.h"

namespace flexstress::sim {

struct SimOptions {
  std::string scene_path;
  std::string output_path;
  std::string csv_body;      ///< also write this body's trajectory as CSV (empty: no)
  std::string csv_path;
  std::map<std::string, std::string> modes_overrides;  ///< body -> modes file
  std::vector<std::string> overrides;  ///< --set PATH=VALUE on the scene
  std::optional<double> rtol;  ///< overrides the scene's tolerances
  std::optional<double> atol;
  std::string formulation;   ///< "" (scene decides), auto, planar or spatial
  bool quiet = false;
  void Validate() const;
  std::string Describe() const;
};

struct SimSummary {
  std::string formulation;
  int n_bodies = 0;
  int n_modes_total = 0;
  long n_steps_out = 0;
  IdaStats stats;
  double rtol = 0, atol = 0;
  std::string integrator = "ida";   ///< "ida" or "generalized_alpha"
  std::string error_weights;  ///< "uniform" or "scaled" (TimeSettings::error_weights)
  double step_s = 0, rho_inf = 0;   ///< generalized_alpha only
  int redundant_rows = 0;
  double max_position_residual = 0, max_velocity_residual = 0;
  double min_constraint_conditioning = 1;
  std::vector<std::string> stiffened;  ///< bodies integrated stiffened
  int passes = 1;                      ///< 2 when stiffening = "auto" switched a body on
  /// Per modal body with stiffening data: max |N| / Euler load over the run.
  std::vector<std::pair<std::string, AxialIndicator>> axial;
  /// Per modal body with modes used: its elastic deflection and rotation over the run
  /// (docs/multibody.md §8.1).
  std::vector<std::pair<std::string, LinearRange>> linear_range;
  double seconds = 0;
  SummaryRecord Record() const;
};

SimSummary RunSim(const SimOptions& options);

}  // namespace flexstress::sim
