// Stress recovery by superposition (METHOD.md §5): MAM, MDM and QSR at stress points of one body.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/influence_file.h"
#include "common/trajectory_file.h"
#include "recover/solid_points.h"

namespace flexstress::recover {

struct BodyStress {
  Eigen::MatrixXd mam_Pa;  ///< (n_t x n_points)
  Eigen::MatrixXd mdm_Pa;  ///< (n_t x n_points), zero when the body has no modes
  /// (n_t x n_points) the quasi-static part of MAM: rigid-body inertia, gravity and the forces,
  /// without the deformation inertia and damping (what QSR would give on this trajectory).
  Eigen::MatrixXd static_Pa;
  double equilibrium_residual = 0;  ///< max |support reaction| / max |applied load| (METHOD.md §4)
  /// (n_t) each step's largest support reaction over the run's largest applied load.
  Eigen::VectorXd residual_per_step;
};

/// Checks that `body` and `inf` belong together: fingerprint, mode count, frequencies, a load
/// case for every force and moment the trajectory applies, and no motion terms that the
/// influence's case set leaves out (planar: out-of-plane terms; fixed: any frame motion).
/// @throws InputError naming both files.
void CheckCompatible(const BodyTrajectory& body, const std::string& trajectory_file, const InfluenceData& inf,
                     const std::string& influence_file);

/// MAM and MDM stresses of the point influence `p` (its rows: one per beam point, six per solid
/// point): (n_t x rows) each, computed in chunks of `chunk_steps` steps (0: ChunkSteps).
BodyStress Superpose(const InfluenceData& inf, const BodyTrajectory& body, const PointInfluence& p, long chunk_steps = 0);
/// Frames: the same with weights `G` on the element-end resultants (from PointWeights, or
/// AxialForceRows for the axial force itself).
BodyStress Superpose(const InfluenceData& inf, const BodyTrajectory& body, const Eigen::MatrixXd& G);

/// Stiffened MAM (docs/stiffening.md): at each step the reduced stiffened quasi-static problem
/// (K + sum_c l_c K_sigma(c)) x = F l - D 2 zeta w ad, with the case coefficients l_c of MAM, then
/// the stresses of x at the points with weights `G`: (n_t x n_points).
/// @throws InputError if the influence file has no stiffened data; NumericalError naming the time
/// when K + K_sigma is not positive definite (the body buckles on its static supports).
Eigen::MatrixXd StiffenedMam(const InfluenceData& inf, const std::string& influence_file, const BodyTrajectory& body,
                             const Eigen::MatrixXd& G, const Eigen::VectorXd& time_s);

}  // namespace flexstress::recover
