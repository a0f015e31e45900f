// A nodal-beam body in the spatial formulation: its nodes are small rigid bodies (position and an
// unnormalised quaternion, q = 7 per node; inertial velocity and angular velocity in the node
// frame, v = 6 per node, as the spatial floating frame), joined by spatial co-rotational
// Euler-Bernoulli elements (fem/corotational_beam_3d.h). The quaternion's direction alone is the
// rotation, so no rotation is singular. Lumped node masses and rotary inertias (constant in the
// node frames), stiffness-proportional damping on the element deformation rates.
#pragma once

#include "sim/dynamics/body.h"
#include "sim/model/nodal_beam_model.h"

namespace flexstress::sim {

class SpatialNodalBeamBody final : public Body {
 public:
  explicit SpatialNodalBeamBody(const SceneBody* model);

  int nq() const override { return 7 * n_; }
  int nv() const override { return 6 * n_; }
  int n_deformation() const override { return 6 * n_ - 6; }
  Eigen::VectorXd InitialPositions() const override;
  Eigen::VectorXd InitialVelocities() const override;
  BodyState Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) const override;
  /// Per node: x' = velocity, p' = 1/2 p (x) (0, omega).
  Eigen::VectorXd PositionRate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::VectorXd& w) const override;

  PointKinematics Point(const BodyState& s, int node) const override;
  PointKinematics Vector(const BodyState& s, int node, const Eigen::Vector3d& e) const override;
  Eigen::Matrix3d LoadFrame(const BodyState& s, int node) const override;

  Eigen::MatrixXd MassMatrix(const BodyState& s) const override;
  Eigen::VectorXd MassTimes(const BodyState& s, const Eigen::VectorXd& a) const override;
  /// Per node: the mass on the translations, the 3 x 3 rotary inertia.
  void AddMassTriplets(const BodyState& s, int offset, std::vector<Eigen::Triplet<double>>& out) const override;
  /// Gravity on the node masses, the nodes' gyroscopic moments, less the elements' elastic and
  /// damping forces.
  Eigen::VectorXd Forces(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  Eigen::VectorXd NodeLoad(const BodyState& s, int node, const Eigen::Vector3d& force,
                           const Eigen::Vector3d& torque) const override;
  /// The elements' damping matrices and the gyroscopic terms, exact.
  Eigen::MatrixXd ForceVelocityJacobian(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  /// A node's coordinates with its own and its element neighbours'. Each pair's column is used
  /// as a q and as a v index (body.h), so a node lists both its q (7) and its v (6) indices.
  std::vector<std::pair<int, int>> LocalCouplings() const override;
  /// Node `index / 6`'s q and v indices, together (a superset of each).
  std::vector<int> NodeCoordinates(int index) const override;
  /// Per node: positions against velocities; the quaternion rows also against the quaternion.
  std::vector<std::pair<int, int>> KinematicCouplings() const override;
  /// Only the coordinates of attached nodes.
  std::vector<bool> WholeResidualColumns(const std::vector<int>& joint_nodes,
                                         const std::vector<int>& load_nodes) const override;
  /// Element-local differences.
  void AddLocalPositionJacobian(const BodyState& s, const std::vector<bool>& whole,
                                Eigen::Ref<Eigen::MatrixXd> J) const override;
  /// Node angular velocities are fast slaved variables (as in the planar body): out of the test.
  std::vector<bool> ErrorTestMask() const override;

  /// Per node: the position by the translation, the quaternion by the turn (node frame).
  void Displace(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& dv) const override;
  /// Translations and turns about the first node.
  Eigen::MatrixXd AssemblyDirections(const Eigen::VectorXd& q) const override;
  void AssemblyStep(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& step) const override;
  void Turn(Eigen::Ref<Eigen::VectorXd> q, const Eigen::Vector3d& axis, double angle,
            const Eigen::Vector3d& point) const override;

  Eigen::Vector3d Energy(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  void StartTrajectory(long n_t, BodyTrajectory& out) const override;
  void RecordStep(long k, const BodyState& s, const Eigen::VectorXd& v_dot, const Eigen::Vector3d& gravity,
                  BodyTrajectory& out) const override;
  Eigen::Matrix3d OutputFrame(const BodyState&) const override { return Eigen::Matrix3d::Identity(); }
  std::string Describe() const override;

 private:
  const NodalBeamModel& beam() const { return model().nodal; }
  fem::NodePose Pose(const Eigen::VectorXd& q, int node) const;
  Eigen::Matrix3d NodeRotation(const Eigen::VectorXd& q, int node) const;
  /// The elements' internal (elastic and damping) forces on all velocity coordinates.
  Eigen::VectorXd InternalForces(const BodyState& s) const;
  /// An element's B on the velocity coordinates of its two nodes (12 columns: node a's velocity
  /// and angular velocity in its frame, then node b's), and its deformations.
  void ElementB(const fem::SpatialCorotationalElement& e, const Eigen::VectorXd& q, Eigen::Matrix<double, 7, 1>& d,
                Eigen::Matrix<double, 7, 12>& B) const;

  int n_;
};

}  // namespace flexstress::sim
