// A nodal-beam body: its nodes are small rigid bodies of the planar formulation (x, y and frame
// angle each, q = v-space, node-major), joined by co-rotational Euler-Bernoulli elements
// (fem/corotational_beam.h). Joints and loads attach to any node. Planar scenes; spatial_nodal_beam_body.h is the 3D body.
#pragma once

#include "sim/dynamics/body.h"

namespace flexstress::sim {

class NodalBeamBody final : public Body {
 public:
  explicit NodalBeamBody(const SceneBody* model);

  int nq() const override { return 3 * n_; }
  int nv() const override { return 3 * n_; }
  int n_deformation() const override { return 3 * n_ - 3; }
  Eigen::VectorXd InitialPositions() const override;
  Eigen::VectorXd InitialVelocities() const override;
  BodyState Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) const override;
  Eigen::VectorXd PositionRate(const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::VectorXd& w) const override {
    return w;
  }

  PointKinematics Point(const BodyState& s, int node) const override;
  PointKinematics Vector(const BodyState& s, int node, const Eigen::Vector3d& e) const override;
  Eigen::Matrix3d LoadFrame(const BodyState& s, int node) const override;

  /// Lumped node masses and rotary inertias, plus the consistent coupling if the model asks.
  Eigen::MatrixXd MassMatrix(const BodyState& s) const override;
  Eigen::VectorXd MassTimes(const BodyState& s, const Eigen::VectorXd& a) const override;
  void AddMassTriplets(const BodyState& s, int offset, std::vector<Eigen::Triplet<double>>& out) const override;
  /// A node's 3 coordinates with its own and with those of the nodes it shares an element with.
  std::vector<std::pair<int, int>> LocalCouplings() const override;
  std::vector<int> NodeCoordinates(int index) const override { return {index / 3 * 3, index / 3 * 3 + 1, index / 3 * 3 + 2}; }
  bool IdentityKinematics() const override { return true; }
  /// Gravity on the node masses less the elements' elastic and damping forces.
  Eigen::VectorXd Forces(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  Eigen::VectorXd NodeLoad(const BodyState& s, int node, const Eigen::Vector3d& force,
                           const Eigen::Vector3d& torque) const override;
  /// The elements' damping matrices, exact.
  Eigen::MatrixXd ForceVelocityJacobian(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  /// Only the coordinates of attached nodes: every other node is seen by its two elements alone.
  std::vector<bool> WholeResidualColumns(const std::vector<int>& joint_nodes,
                                         const std::vector<int>& load_nodes) const override;
  /// Element-local differences.
  void AddLocalPositionJacobian(const BodyState& s, const std::vector<bool>& whole,
                                Eigen::Ref<Eigen::MatrixXd> J) const override;
  /// The node rotation rates are fast slaved variables (docs/nodal-beams.md): out of the test.
  std::vector<bool> ErrorTestMask() const override;

  /// Translations and a turn about the first node.
  Eigen::MatrixXd AssemblyDirections(const Eigen::VectorXd& q) const override;
  void AssemblyStep(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& step) const override;
  void Turn(Eigen::Ref<Eigen::VectorXd> q, const Eigen::Vector3d& axis, double angle,
            const Eigen::Vector3d& point) const override;

  Eigen::Vector3d Energy(const BodyState& s, const Eigen::Vector3d& gravity) const override;
  void StartTrajectory(long n_t, BodyTrajectory& out) const override;
  void RecordStep(long k, const BodyState& s, const Eigen::VectorXd& v_dot, const Eigen::Vector3d& gravity,
                  BodyTrajectory& out) const override;
  /// Attachment forces of a nodal beam are stored inertial.
  Eigen::Matrix3d OutputFrame(const BodyState&) const override { return Eigen::Matrix3d::Identity(); }
  std::string Describe() const override;

 private:
  const NodalBeamModel& beam() const { return model().nodal; }
  /// [q_a, q_b] of an element from the body's coordinates.
  fem::ElementCoordinates Slice(const fem::CorotationalElement& e, const Eigen::VectorXd& x) const;
  /// The consistent-mass correction's weight w of element k, coordinate c (0, 1 translation, 2
  /// rotation): the element adds w [-1 1; 1 -1] to the lumped mass.
  double ConsistentWeight(size_t k, int c) const;
  /// The elements' internal forces on all coordinates.
  Eigen::VectorXd InternalForces(const BodyState& s) const;

  int n_;
};

}  // namespace flexstress::sim
