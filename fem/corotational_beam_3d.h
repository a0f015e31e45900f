// Co-rotational spatial Euler-Bernoulli beam element (Battini and Pacoste 2002, after Crisfield
// 1990). Each node is a small rigid body with a position and a rotation; the element's rigid
// motion is carried by a co-rotated frame (the chord, and the mean of the two nodes' carried
// section axes), so rotations of any size are exact, and only the deformation relative to that
// frame (stretch, twist and the four end bending rotations) is small and linear elastic. The
// planar element (corotational_beam.h) is its special case about z.
//
// Virtual motions are node displacements and inertial spins (delta R = skew(delta w) R), so B is
// the exact derivative of the 7 local deformations; the internal force B^T K d is the exact
// gradient of the strain energy, which keeps undamped runs energy-conserving.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "fem/body_model.h"

namespace flexstress::fem {

struct SpatialCorotationalElement {
  std::int64_t id = 0;
  int node_a = 0, node_b = 0;  ///< node indices
  double length_m = 0;         ///< at rest
  /// Element axes at rest (columns: x along a -> b, section y, section z, as fea's ElementAxes)
  /// in node a's and node b's frames.
  Eigen::Matrix3d axes_in_a = Eigen::Matrix3d::Identity(), axes_in_b = Eigen::Matrix3d::Identity();
  double EA_N = 0, GJ_Nm2 = 0, EIy_Nm2 = 0, EIz_Nm2 = 0;
};

/// The elements of a frame model (planar or spatial), every node frame starting as the body frame.
/// Planar models get the spatial section axes fea's planar frames imply (local z = global z).
std::vector<SpatialCorotationalElement> SpatialCorotationalElements(const BodyModel& m);

/// A node's pose: position (m) and rotation node frame -> inertial.
struct NodePose {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

/// Local deformations d = (stretch_m, theta_a (3), theta_b (3)), the end rotations of the section
/// axes relative to the co-rotated frame as rotation vectors in that frame, and their derivative
/// B = dd / d(x_a, w_a, x_b, w_b) for node displacements x and inertial spins w.
struct SpatialDeformation {
  Eigen::Matrix<double, 7, 1> d;
  Eigen::Matrix<double, 7, 12> B;
  Eigen::Matrix3d frame;  ///< co-rotated frame -> inertial (columns: chord, y, z)
};
SpatialDeformation Deform(const SpatialCorotationalElement& e, const NodePose& a, const NodePose& b);

/// Local stiffness on d: EA/L on the stretch, GJ/L on the twist difference, EI/L [4 2; 2 4] in
/// each bending plane.
Eigen::Matrix<double, 7, 7> LocalStiffness(const SpatialCorotationalElement& e);

double ElementStrainEnergy(const SpatialCorotationalElement& e, const NodePose& a, const NodePose& b);

/// Section resultants (N, Vy, Vz, T, My, Mz) at the two ends in the layout and signs of fea's
/// frame resultants (sxx = N/A - Mz y/Iz - My z/Iy), from the local cubics of the deformation.
Eigen::Matrix<double, 2, 6> EndResultants(const SpatialCorotationalElement& e, const NodePose& a, const NodePose& b);

/// The rotation vector of R (|theta| <= pi), accurate to round-off at small angles.
Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R);
/// The inverse of the left Jacobian of the rotation vector: d theta = InverseLeftJacobian(theta) w
/// for a spin w (delta R = skew(w) R).
Eigen::Matrix3d InverseLeftJacobian(const Eigen::Vector3d& theta);

}  // namespace flexstress::fem
