// A rigid or modal body in the floating frame of reference: rigid motion of the body frame plus
// linear elastic modes. Two formulations share the inertia terms (model/inertia_invariants.h):
//   planar:  q = [x, y, theta, a],          v = [xd, yd, thetad, ad]
//   spatial: q = [r (3), p (4, Euler parameters), a], v = [rd (3, inertial), omega (3, body), ad]
// A ground-fixed modal body keeps only q = a, v = ad (its frame is the inertial frame). The
// body-frame velocities nu = [A^T rd, omega, ad] = T v feed InertiaInvariants. A stiffened modal
// body (docs/stiffening.md) adds the geometric stiffness of its inertia load cases to its modal
// stiffness and the second-order displacement of its load nodes to their kinematics.
#pragma once

#include "sim/dynamics/body.h"

namespace flexstress::sim {

class FloatingBody final : public Body {
 public:
  FloatingBody(const SceneBody* model, Formulation f);

  int nq() const override { return n_rigid_q_ + m_; }
  int nv() const override { return n_rigid_v_ + m_; }
  int n_deformation() const override { return m_; }
  Eigen::VectorXd InitialPositions() const override;
  Eigen::VectorXd InitialVelocities() const override;
  BodyState Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) const override;
  Eigen::VectorXd PositionRate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::VectorXd& w) const override;

  /// Node point u = s0 + Phi a (+ the second-order displacement of a stiffened body's load node).
  PointKinematics Point(const BodyState& s, int node) const override;
  /// Body-fixed unit vector e at a node, turned by the node's modal rotation (to first order).
  PointKinematics Vector(const BodyState& s, int node, const Eigen::Vector3d& e) const override;
  Eigen::Matrix3d LoadFrame(const BodyState& s, int) const override { return s.A; }

  Eigen::MatrixXd MassMatrix(const BodyState& s) const override;
  Eigen::VectorXd Forces(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  Eigen::VectorXd NodeLoad(const BodyState& s, int node, const Eigen::Vector3d& force,
                           const Eigen::Vector3d& torque) const override;
  /// A ground-fixed (unstiffened) body's forces are linear in (a, ad): its Jacobian blocks are
  /// exact, and its positions reach beyond them only through joints (a load on it does not
  /// depend on a).
  Eigen::MatrixXd ForceVelocityJacobian(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  /// A stiffened body's modal stiffness depends on its accelerations (rdd, wd, add).
  Eigen::MatrixXd ForceAccelerationJacobian(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  std::vector<bool> WholeResidualColumns(const std::vector<int>& joint_nodes,
                                         const std::vector<int>& load_nodes) const override;
  void AddLocalPositionJacobian(const BodyState& s, const std::vector<bool>& whole,
                                Eigen::Ref<Eigen::MatrixXd> J) const override;

  Eigen::MatrixXd AssemblyDirections(const Eigen::VectorXd& q) const override;
  void AssemblyStep(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& step) const override;
  void Turn(Eigen::Ref<Eigen::VectorXd> q, const Eigen::Vector3d& axis, double angle,
            const Eigen::Vector3d& point) const override;

  Eigen::Vector3d Energy(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  void StartTrajectory(long n_t, BodyTrajectory& out) const override;
  void RecordStep(long k, const BodyState& s, const Eigen::VectorXd& v_dot, const Eigen::Vector3d& gravity,
                  BodyTrajectory& out) const override;
  Eigen::Matrix3d OutputFrame(const BodyState& s) const override { return s.A; }
  std::string Describe() const override;

  /// Moves q by a small velocity-space displacement dx (rotation increment in the body frame).
  void Displace(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& dx) const override;

 private:
  Eigen::MatrixXd Phi(int node) const { return model().phi.middleRows(3 * node, 3).leftCols(m_); }
  Eigen::MatrixXd Psi(int node) const { return model().psi.middleRows(3 * node, 3).leftCols(m_); }
  /// Position u of a node in the body frame and its shape du/da (3 x m); with `bias`, the part of
  /// u'' that is quadratic in ad. The second-order terms of a stiffened body's load node included.
  void NodeShape(const BodyState& s, int node, Eigen::Vector3d& u, Eigen::MatrixXd& shape, Eigen::Vector3d* bias) const;
  /// A stiffened body's geometric-stiffness force on its modes (m), -sum_c l_c G_c a, with the
  /// case coefficients of its inertia cases at accelerations v_dot (nv).
  Eigen::VectorXd StiffeningForce(const BodyState& s, const Eigen::Vector3d& gravity, const Eigen::VectorXd& v_dot) const;

  Formulation f_;
  int m_;
  int n_rigid_q_, n_rigid_v_;  ///< 3/3 planar, 7/6 spatial, 0/0 ground-fixed
};

}  // namespace flexstress::sim
