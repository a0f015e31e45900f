// Stress recovery by superposition (METHOD.md §5): MAM, MDM and QSR at stress points of one body.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/influence_file.h"
#include "common/trajectory_file.h"
#include "recover/stress_points.h"

namespace flexstress::recover {

/// Weights (n_points x n_el*2*6) that turn element-end resultants into the normal stress at each
/// point: linear between the element ends (exact for nodal loads), sxx = N/A - Mz y/Iz - My z/Iy.
/// Resolves named fibres to offsets. @throws InputError for an unknown element.
Eigen::MatrixXd PointWeights(const InfluenceData& inf, std::vector<StressPoint>& points, const std::string& points_file);

struct BodyStress {
  Eigen::MatrixXd mam_Pa;  ///< (n_t x n_points)
  Eigen::MatrixXd mdm_Pa;  ///< (n_t x n_points), zero when the body has no modes
  double equilibrium_residual = 0;  ///< max |support reaction| / max |applied load| (METHOD.md §4)
};

/// Checks that `body` and `inf` belong together: fingerprint, mode count, frequencies, a load
/// case for every force and moment the trajectory applies, and no motion terms that the
/// influence's case set leaves out (planar: out-of-plane terms; fixed: any frame motion).
/// @throws InputError naming both files.
void CheckCompatible(const BodyTrajectory& body, const std::string& trajectory_file, const InfluenceData& inf,
                     const std::string& influence_file);

/// MAM and MDM stresses at the points with weights `G` (from PointWeights).
BodyStress Superpose(const InfluenceData& inf, const BodyTrajectory& body, const Eigen::MatrixXd& G);

}  // namespace flexstress::recover
