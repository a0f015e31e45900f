// Geometrically exact planar beams as nodal bodies (docs/nodal-beams.md). Every node of the beam
// is a small rigid body of the multibody system (planar q = [x, y, theta]) carrying the lumped
// translational mass and rotary inertia of its half-elements; adjacent nodes are joined by
// co-rotational Euler-Bernoulli elements (Crisfield 1991, ch. 7): the element's rigid motion is
// carried exactly by its chord, so rotations of any size are exact, and only the deformation
// relative to the chord (stretch and the two end rotations) is taken as small and linear
// elastic. Axial force then changes the bending stiffness through the geometry, which a linear
// floating-frame body cannot show; the error of the chord approximation falls as h^2.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexstress::sim {

struct NodalElement {
  std::int64_t id = 0;
  int node_a = 0, node_b = 0;  ///< node index within the beam
  double length_m = 0;         ///< at rest
  double alpha_a = 0, alpha_b = 0;  ///< element direction (rad) in node a's / b's frame at rest
  double EA_N = 0, EI_Nm2 = 0;
  double mass_kg = 0;          ///< rho A L
  double rotary_kg_m2 = 0;     ///< rho I L
};

/// What the scene says about a nodal-beam body: its body model's mesh, section and masses.
struct NodalBeamModel {
  std::string name;
  std::string model_path;      ///< body-model TOML (the same file fea reads)
  std::string fingerprint;     ///< hash of that model
  std::vector<std::int64_t> node_ids;
  Eigen::MatrixXd node_xyz_m;  ///< (n x 3) body frame at rest
  Eigen::VectorXd node_mass_kg;     ///< lumped: half of each element, plus point masses
  Eigen::VectorXd node_rotary_kg_m2;  ///< half of each element's rho I L (Rayleigh beam)
  std::vector<NodalElement> elements;
  bool consistent_mass = false;  ///< linear-interpolation consistent mass instead of lumped
  double A_m2 = 0, Iz_m4 = 0, y_extreme_m = 0;
  /// Stiffness-proportional damping D = beta K on the element deformation rates.
  double damping_ratio = 0;    ///< target ratio at omega1
  double omega1_rad_s = 0;     ///< first flexible mode of the body model on its supports
  double beta_s = 0;           ///< 2 zeta / omega1
  int first_body = -1;         ///< index of node 0's rigid body in MultibodyModel::bodies

  int n_nodes() const { return static_cast<int>(node_ids.size()); }
  int NodeIndex(std::int64_t id) const;
  int ElementIndex(std::int64_t id) const;
  double TotalLength() const;
  /// Pinned-pinned Euler load pi^2 EI / L^2 of the whole beam (the axial-force indicator's scale).
  double EulerLoad() const;
};

/// Deformation of one element from the coordinates of its nodes, q = [xa, ya, tha, xb, yb, thb].
struct ElementDeformation {
  double stretch_m = 0;        ///< chord length minus rest length
  double theta_a = 0, theta_b = 0;  ///< end rotations relative to the chord (rad)
  Eigen::Matrix<double, 3, 6> B;    ///< d(stretch, theta_a, theta_b) / dq
};
ElementDeformation Deform(const NodalElement& e, const Eigen::Matrix<double, 6, 1>& q);

/// Local forces (N, M_a, M_b) work-conjugate to (stretch, theta_a, theta_b).
Eigen::Vector3d LocalForces(const NodalElement& e, const ElementDeformation& d);

/// Internal (elastic plus damping) force on the element's 6 coordinates: B^T (f + beta K B v).
Eigen::Matrix<double, 6, 1> ElementForce(const NodalElement& e, double beta_s, const Eigen::Matrix<double, 6, 1>& q,
                                         const Eigen::Matrix<double, 6, 1>& v);
/// Damping matrix beta B^T K B (6 x 6), the exact derivative of ElementForce in v.
Eigen::Matrix<double, 6, 6> ElementDamping(const NodalElement& e, double beta_s, const Eigen::Matrix<double, 6, 1>& q);
double ElementStrainEnergy(const NodalElement& e, const Eigen::Matrix<double, 6, 1>& q);

/// Axial force N and bending moment Mz (EI times the curvature of the local cubic, fea's sign:
/// sxx = N/A - Mz y / Iz) at xi in [0, 1] along the element.
Eigen::Vector2d SectionResultants(const NodalElement& e, const Eigen::Matrix<double, 6, 1>& q, double xi);

}  // namespace flexstress::sim
