// One body of a multibody scene in the floating frame of reference: rigid motion of the body
// frame plus linear elastic modes. Two formulations share the inertia terms:
//   planar:  q = [x, y, theta, a],          v = [xd, yd, thetad, ad]
//   spatial: q = [r (3), p (4, Euler parameters), a], v = [rd (3, inertial), omega (3, body), ad]
// The body-frame velocities nu = [A^T rd, omega, ad] = T v feed InertiaInvariants.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/inertia_invariants.h"

namespace flexstress::sim {

enum class Formulation { kPlanar, kSpatial };

/// What the scene says about a body (independent of the formulation).
struct BodyModel {
  std::string name;
  bool flexible = false;
  std::string modes_path;      ///< modes file the body came from ("" for a rigid body from mass properties)
  std::string fingerprint;     ///< modal basis (flexible bodies), or of the file the masses came from
  InertiaInvariants inertia;
  std::vector<std::int64_t> node_ids;
  Eigen::MatrixXd node_xyz_m;  ///< (n x 3) body frame
  Eigen::MatrixXd phi;         ///< (3n x m) translational mode shapes, node-major
  Eigen::MatrixXd psi;         ///< (3n x m) rotational mode shapes
  Eigen::VectorXd omega_rad_s, damping_ratio;  ///< (m)
  bool planar_modes = true;    ///< no out-of-plane translation or in-plane rotation in any mode
  int nodal_beam = -1;         ///< >= 0: a node of this nodal beam (MultibodyModel::beams), not a user body
  // Initial guess of the pose and velocity (inertial), corrected by the assembly.
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();

  int n_modes() const { return static_cast<int>(omega_rad_s.size()); }
  int NodeIndex(std::int64_t id) const;
};

/// Kinematics of a point or a body-fixed vector: inertial value, velocity Jacobian (3 x nv of the
/// body), the velocity-product part of its second derivative, and its rate J v.
struct PointKinematics {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  Eigen::MatrixXd J;
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();
};

/// Everything the equations need from one body at one state.
struct BodyState {
  Eigen::Vector3d r = Eigen::Vector3d::Zero();
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();  ///< body -> inertial
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< body frame
  Eigen::VectorXd a, ad;
  Eigen::MatrixXd T;                                ///< (6+m x nv): nu = T v
  Eigen::VectorXd nu;
};

class FloatingBody {
 public:
  FloatingBody(const BodyModel* model, Formulation f);

  int nq() const { return (f_ == Formulation::kPlanar ? 3 : 7) + m_; }
  int nv() const { return (f_ == Formulation::kPlanar ? 3 : 6) + m_; }
  int n_modes() const { return m_; }
  const BodyModel& model() const { return *model_; }
  Formulation formulation() const { return f_; }

  /// q from the model's initial pose (a = 0).
  Eigen::VectorXd InitialPositions() const;
  /// v from the model's initial velocity guess (ad = 0).
  Eigen::VectorXd InitialVelocities() const;
  BodyState Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) const;
  /// q' for a velocity-space vector w (the kinematic equation q' = T_q w).
  Eigen::VectorXd PositionRate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::VectorXd& w) const;
  /// Moves q by a small velocity-space displacement dx (rotation increment in the body frame).
  void Displace(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& dx) const;

  /// Node point u = s0 + Phi a.
  PointKinematics Point(const BodyState& s, int node) const;
  /// Body-fixed unit vector e at a node, turned by the node's modal rotation (to first order).
  PointKinematics Vector(const BodyState& s, int node, const Eigen::Vector3d& e) const;

  Eigen::MatrixXd MassMatrix(const BodyState& s) const;
  /// Generalised forces in v space: gravity, quadratic velocity terms, modal stiffness and damping.
  Eigen::VectorXd Forces(const BodyState& s, const Eigen::Vector3d& gravity_inertial) const;
  /// Generalised force of an inertial force and torque applied at a node.
  Eigen::VectorXd NodeLoad(const BodyState& s, int node, const Eigen::Vector3d& force, const Eigen::Vector3d& torque) const;

  double KineticEnergy(const BodyState& s) const;
  double GravityPotential(const BodyState& s, const Eigen::Vector3d& gravity_inertial) const;
  double StrainEnergy(const BodyState& s) const;
  /// Unit quaternion (w, x, y, z) of the body frame.
  Eigen::Vector4d Orientation(const BodyState& s) const;

 private:
  Eigen::MatrixXd Phi(int node) const { return model_->phi.middleRows(3 * node, 3).leftCols(m_); }
  Eigen::MatrixXd Psi(int node) const { return model_->psi.middleRows(3 * node, 3).leftCols(m_); }

  const BodyModel* model_;
  Formulation f_;
  int m_;
};

}  // namespace flexstress::sim
