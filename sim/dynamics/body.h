// The interface every body kind of the multibody equations implements (rigid and modal
// floating-frame bodies in floating_body.h, nodal beams in nodal_beam_body.h): its coordinates,
// mass, forces and their Jacobian blocks, the kinematics of its nodes for joints and loads, its
// rigid motions for the initial assembly, and its part of the trajectory. MultibodySystem sees
// only this interface, so a new body kind is one new class.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "common/trajectory_file.h"
#include "sim/model/scene_model.h"

namespace flexstress::sim {

/// Kinematics of a point or a body-fixed vector: inertial value, velocity Jacobian (3 x nv of the
/// body), the velocity-product part of its second derivative, and its rate J v.
struct PointKinematics {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  Eigen::MatrixXd J;
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d rate = Eigen::Vector3d::Zero();
};

/// A body's coordinates and what its kind derives from them at one state. Floating-frame bodies
/// fill the frame fields; a nodal beam keeps its node coordinates in q and v.
struct BodyState {
  Eigen::VectorXd q, v;                             ///< (nq), (nv) the body's own coordinates
  Eigen::Vector3d r = Eigen::Vector3d::Zero();      ///< frame origin, inertial
  Eigen::Matrix3d A = Eigen::Matrix3d::Identity();  ///< body -> inertial
  Eigen::Vector3d omega = Eigen::Vector3d::Zero();  ///< angular velocity, body frame
  Eigen::VectorXd a, ad;                            ///< modal coordinates and rates
  Eigen::MatrixXd T;                                ///< (6+m x nv): body-frame velocities nu = T v
  Eigen::VectorXd nu;
  /// (nv) v', where the caller knows it (the residual); empty means 0. Only a stiffened body's
  /// forces depend on it (its axial force comes from its accelerations).
  Eigen::VectorXd v_dot;
};

class Body {
 public:
  explicit Body(const SceneBody* model) : model_(model) {}
  virtual ~Body() = default;
  Body(const Body&) = delete;
  Body& operator=(const Body&) = delete;

  const SceneBody& model() const { return *model_; }
  const std::string& name() const { return model_->name; }

  virtual int nq() const = 0;
  virtual int nv() const = 0;
  /// Coordinates beyond the rigid motion: modal coordinates, or a nodal beam's node motions less
  /// its 3 rigid ones.
  virtual int n_deformation() const = 0;

  /// q and v from the scene's initial guess (undeformed, at rest relative to the frame).
  virtual Eigen::VectorXd InitialPositions() const = 0;
  virtual Eigen::VectorXd InitialVelocities() const = 0;
  virtual BodyState Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& v) const = 0;
  /// q' for a velocity-space vector w (the kinematic equation q' = T_q w). Must be linear in q for
  /// a fixed w (MultibodySystem::Jacobian takes one difference of it per position column).
  virtual Eigen::VectorXd PositionRate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::VectorXd& w) const = 0;

  /// Point of node `node` (index) and a body-fixed unit vector e there, turned with the node.
  virtual PointKinematics Point(const BodyState& s, int node) const = 0;
  virtual PointKinematics Vector(const BodyState& s, int node, const Eigen::Vector3d& e) const = 0;
  /// Body -> inertial rotation that a load in the body frame turns with at `node`.
  virtual Eigen::Matrix3d LoadFrame(const BodyState& s, int node) const = 0;

  virtual Eigen::MatrixXd MassMatrix(const BodyState& s) const = 0;
  /// M(s) a without forming M (the residual's mass term). Default: MassMatrix(s) * a.
  virtual Eigen::VectorXd MassTimes(const BodyState& s, const Eigen::VectorXd& a) const;
  /// Appends M(s) as triplets at (offset + i, offset + j). Default: every entry of MassMatrix.
  virtual void AddMassTriplets(const BodyState& s, int offset, std::vector<Eigen::Triplet<double>>& out) const;
  /// Pairs (i, j) of the body's own coordinates that its mass, forces and their Jacobians may
  /// couple: its dynamics rows' part of the DAE's sparsity pattern (i a v index, j a q or v
  /// index, each pair clipped to the block's size). Default: every pair (dense).
  virtual std::vector<std::pair<int, int>> LocalCouplings() const;
  /// The coordinates (q or v indices) that move with coordinate `index`: its node's, or all. A
  /// joint or load on one of them may depend on every one of them. Default: all.
  virtual std::vector<int> NodeCoordinates(int index) const;
  /// q' = w exactly (PositionRate the identity): the kinematic rows are diagonal.
  virtual bool IdentityKinematics() const { return false; }
  /// Pairs (i, j) of the kinematic rows q' - T_q(q) w: row i (a q index) depends on q column j
  /// for j < nq, on w column j - nq otherwise. Default: diagonal for identity kinematics, else all.
  virtual std::vector<std::pair<int, int>> KinematicCouplings() const;
  /// Generalised forces in v space except constraints and applied loads: gravity, quadratic
  /// velocity terms, elastic and damping forces.
  virtual Eigen::VectorXd Forces(const BodyState& s, const Eigen::Vector3d& gravity) const = 0;
  /// Generalised force of an inertial force and torque applied at a node.
  virtual Eigen::VectorXd NodeLoad(const BodyState& s, int node, const Eigen::Vector3d& force,
                                   const Eigen::Vector3d& torque) const = 0;
  /// -dForces/dv (nv x nv). Default: forward differences of Forces.
  virtual Eigen::MatrixXd ForceVelocityJacobian(const BodyState& s, const Eigen::Vector3d& gravity) const;
  /// dForces/dv' (nv x nv): Forces are linear in v', so the equations' mass is M - this. Empty
  /// (the default) when they do not depend on v'.
  virtual Eigen::MatrixXd ForceAccelerationJacobian(const BodyState& s, const Eigen::Vector3d& gravity) const;
  /// Position columns (nq) whose Jacobian MultibodySystem takes by differences of the whole
  /// residual: those the mass matrix, the kinematics, or the nodes where joints and loads attach
  /// depend on. Default: all.
  virtual std::vector<bool> WholeResidualColumns(const std::vector<int>& joint_nodes,
                                                 const std::vector<int>& load_nodes) const;
  /// Adds -dForces/dq for the position columns not in `whole` to J (nv x nq of this body).
  virtual void AddLocalPositionJacobian(const BodyState& s, const std::vector<bool>& whole,
                                        Eigen::Ref<Eigen::MatrixXd> J) const;
  /// Velocity coordinates IDA's error test sees (others are fast slaved variables). Default: all.
  virtual std::vector<bool> ErrorTestMask() const;

  /// Moves q by a velocity-space increment dv (nv): the first-order motion q + T_q dv, exact on
  /// rotations (the static preload's Newton steps). Default: q += dv (q and v the same space).
  virtual void Displace(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& dv) const;
  /// Velocity-space directions (nv x k) the initial assembly may move the body along: its rigid
  /// motions (modal coordinates and nodal-beam deformations stay 0).
  virtual Eigen::MatrixXd AssemblyDirections(const Eigen::VectorXd& q) const = 0;
  /// Moves q by `step` along AssemblyDirections, as a finite rigid motion.
  virtual void AssemblyStep(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& step) const = 0;
  /// Turns the body rigidly by `angle` (rad) about the inertial `axis` through `point`.
  virtual void Turn(Eigen::Ref<Eigen::VectorXd> q, const Eigen::Vector3d& axis, double angle,
                    const Eigen::Vector3d& point) const = 0;

  /// (kinetic, gravity potential, strain) energy in J.
  virtual Eigen::Vector3d Energy(const BodyState& s, const Eigen::Vector3d& gravity) const = 0;

  /// Sizes the body's trajectory for n_t outputs (attachments excluded) and fills what is fixed.
  virtual void StartTrajectory(long n_t, BodyTrajectory& out) const = 0;
  /// Output k: frame terms and modal coordinates, or node states, from the state and v'.
  virtual void RecordStep(long k, const BodyState& s, const Eigen::VectorXd& v_dot, const Eigen::Vector3d& gravity,
                          BodyTrajectory& out) const = 0;
  /// Rotation from the frame the trajectory stores attachment forces in to inertial.
  virtual Eigen::Matrix3d OutputFrame(const BodyState& s) const = 0;
  /// One line for the "what you modelled" summary.
  virtual std::string Describe() const = 0;

 private:
  const SceneBody* model_;
};

using BodyList = std::vector<std::unique_ptr<const Body>>;

/// The body of `model`'s kind in formulation f; `model` must outlive it.
std::unique_ptr<const Body> MakeBody(const SceneBody& model, Formulation f);

}  // namespace flexstress::sim
