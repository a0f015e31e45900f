// Stress recovery by superposition (METHOD.md §5): MAM, MDM and QSR at stress points of one body.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/influence_file.h"
#include "common/trajectory_file.h"
#include "common/stress_points.h"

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

/// How close the body's axial force comes to its Euler load (a linear floating-frame model leaves
/// out the bending-stiffness change the axial force causes).
struct AxialIndicator {
  bool available = false;   ///< false when the influence file has no element lengths
  double ratio = 0;         ///< max over time and elements of |N| / P_E
  double time_s = 0;
  double force_N = 0;       ///< signed axial force there (< 0: compression)
  double euler_load_N = 0;  ///< pi^2 E I / L^2, L = sum of the element lengths, I the in-plane (or smaller) moment
};

/// Axial force of every element by MAM, against the Euler load of the body as a pinned-pinned
/// column (the model of a two-pin link).
AxialIndicator AxialForceIndicator(const InfluenceData& inf, const BodyTrajectory& body, const Eigen::VectorXd& time_s);

}  // namespace flexstress::recover
