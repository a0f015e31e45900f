// The flexstress-recover command: trajectory + influence files + stress points -> stress histories.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "recover/superposition.h"

namespace flexstress::recover {

struct RecoverOptions {
  std::string trajectory_path;              ///< HDF5 from flexstress-sim, or the external CSV layout
  std::vector<std::string> influence_paths;  ///< one per body with stress points
  std::string points_path;
  std::string output_path;                  ///< stress file (HDF5)
  std::string csv_path;                     ///< optional CSV twin
  std::vector<std::string> methods = {"mam", "mdm"};
  bool quiet = false;
  void Validate() const;
  std::string Describe() const;
};

struct BodyResidual {
  std::string body;
  double equilibrium_residual = 0;
  bool supports_are_real = false;
};

struct RecoverSummary {
  int n_points = 0;
  long n_steps = 0;
  std::vector<std::string> methods;  ///< as written (a rigid trajectory's MAM is labelled qsr)
  std::vector<BodyResidual> residuals;
  std::vector<std::pair<std::string, AxialIndicator>> axial;  ///< per body with points
  double seconds = 0;
};

RecoverSummary RunRecover(const RecoverOptions& options);

}  // namespace flexstress::recover
