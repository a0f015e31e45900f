// The equations of motion of a multibody scene as one DAE for IDA, in the stabilised index-2
// form of Gear, Gupta and Leimkuhler (1985):
//   q' = T_q(q) (v + C^T mu)        kinematics, mu = 0 on the exact solution
//   M(q) v' + C^T lambda = Q(q,v,t) dynamics, lambda = constraint multipliers
//   C(q,t) v + phi_t = 0            velocity constraints
//   phi(q,t) = 0                    position constraints
// y = [q, v, lambda, mu]; lambda and mu are algebraic (excluded from IDA's error test).
// Redundant constraint rows (e.g. a planar loop modelled with spatial revolute joints) are found
// at the assembled configuration and left out; their reactions are reported as zero.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/floating_body.h"
#include "sim/joint_constraints.h"
#include "sim/load_history.h"
#include "sim/nodal_beam.h"

namespace flexstress::sim {

struct AppliedLoad {
  std::string name;
  int body = 0;
  int node = 0;
  std::int64_t node_id = 0;
  bool torque = false;          ///< torque (N m) instead of force (N)
  bool body_frame = false;      ///< direction turns with the body frame
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit
  LoadHistory history;
};

struct MultibodyModel {
  std::string file;             ///< scene file, for messages
  std::vector<BodyModel> bodies;
  std::vector<JointModel> joints;
  std::vector<DriverModel> drivers;
  std::vector<AppliedLoad> loads;
  /// Nodal beams; their nodes are rigid bodies in `bodies` (BodyModel::nodal_beam).
  std::vector<NodalBeamModel> beams;
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();
};

/// Accelerations and multipliers at a state, from the index-1 (acceleration-level) system.
struct Dynamics {
  std::vector<BodyState> states;
  Eigen::VectorXd v_dot;        ///< (nv)
  Eigen::VectorXd lambda;       ///< (all rows; zero on redundant rows)
  double position_residual = 0, velocity_residual = 0;
};

class MultibodySystem {
 public:
  MultibodySystem(const MultibodyModel& model, Formulation f);

  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int n_active_rows() const { return static_cast<int>(active_.size()); }
  int n() const { return nq_ + nv_ + 2 * n_active_rows(); }
  const std::vector<FloatingBody>& bodies() const { return bodies_; }
  const ConstraintSet& constraints() const { return constraints_; }
  const MultibodyModel& model() const { return model_; }
  Formulation formulation() const { return f_; }
  int q_offset(int b) const { return q_off_[static_cast<size_t>(b)]; }
  int v_offset(int b) const { return v_off_[static_cast<size_t>(b)]; }
  /// Labels of the rows left out as redundant.
  std::vector<std::string> RedundantRows() const;

  /// Consistent initial state at t: assembles the positions (Newton, minimum-norm corrections of
  /// the guessed poses, modal coordinates kept at zero), selects independent rows, projects the
  /// guessed velocities onto the velocity constraints, and solves for v' and lambda.
  /// @throws InputError naming the joint that cannot be closed.
  void InitialConditions(double t, Eigen::VectorXd& y, Eigen::VectorXd& yp);
  /// y' and multipliers consistent with a given (q, v) (restart after a load discontinuity).
  void Reinitialise(double t, Eigen::VectorXd& y, Eigen::VectorXd& yp) const;

  void Residual(double t, const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& yp,
                Eigen::Ref<Eigen::VectorXd> r) const;
  /// dF/dy + cj dF/dy': exact in y', the multipliers and the linear velocity terms; forward
  /// differences in q (whole residual) and in each body's own velocity-dependent forces.
  void Jacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::MatrixXd> J) const;
  std::vector<bool> DifferentialMask() const;

  std::vector<BodyState> States(const Eigen::Ref<const Eigen::VectorXd>& y) const;
  Dynamics Solve(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const;
  /// Force and moment (inertial) of joint j on its side s, from all-row multipliers.
  void JointReaction(const Dynamics& d, int joint, int side, double t, Eigen::Vector3d& force, Eigen::Vector3d& moment) const;
  /// Inertial force and torque vector of an applied load at t.
  void LoadVector(const AppliedLoad& l, const BodyState& s, double t, Eigen::Vector3d& force, Eigen::Vector3d& torque) const;
  /// Coordinates [q_a, q_b] (velocity: [v_a, v_b]) of an element's two nodes; base: first entry of q or v in x.
  Eigen::Matrix<double, 6, 1> ElementSlice(const NodalBeamModel& nb, const NodalElement& e,
                                           const Eigen::Ref<const Eigen::VectorXd>& x, int base, bool velocity) const;
  /// (kinetic, gravity potential, strain) energy in J.
  Eigen::Vector3d Energy(const Eigen::Ref<const Eigen::VectorXd>& y) const;
  /// Smallest / largest singular value of the active constraint Jacobian, and the row that
  /// dominates the weakest direction.
  double ConstraintConditioning(double t, const Eigen::Ref<const Eigen::VectorXd>& y, int* weakest_row) const;

 private:
  ConstraintEval Active(const ConstraintEval& all) const;
  Eigen::MatrixXd MassMatrix(const std::vector<BodyState>& s) const;
  Eigen::VectorXd Forces(const std::vector<BodyState>& s, double t) const;
  ConstraintEval Constraints(const std::vector<BodyState>& s, double t, bool with_c2) const;
  void Assemble(double t, Eigen::VectorXd& q) const;
  void AlignDrivenBodies(double t, Eigen::VectorXd& q) const;
  /// Refuses an assembly on the wrong root of a driver or a turned-over joint frame.
  void CheckAssembly(double t, const Eigen::VectorXd& q) const;
  /// Columns (nv x k) of the motions the assembly and the velocity projection may use: the
  /// rigid-body coordinates of each floating-frame body (modal coordinates stay 0) and the rigid
  /// motion of each nodal beam as a whole (so that neither starts deformed), at positions q.
  Eigen::MatrixXd AssemblyBasis(const Eigen::VectorXd& q) const;
  /// Bodies that move with body b when the assembly turns it: b, or all nodes of its nodal beam.
  std::vector<int> BodiesMovingWith(int b) const;
  /// Adds the nodal beams' elastic and damping forces to a residual's dynamics rows (r += f).
  void AddBeamForces(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dynamics) const;
  /// Adds the consistent-mass coupling of the nodal beams (their node bodies carry the lumped part).
  void AddBeamMass(Eigen::MatrixXd& M) const;

  const MultibodyModel& model_;
  Formulation f_;
  std::vector<FloatingBody> bodies_;
  ConstraintSet constraints_;
  std::vector<int> q_off_, v_off_;
  int nq_ = 0, nv_ = 0;
  std::vector<int> active_;     ///< independent rows
  /// q columns whose Jacobian needs differences of the whole residual: all but the nodes of
  /// nodal beams that carry no joint or load (only their elements see those coordinates).
  std::vector<bool> full_difference_;
};

}  // namespace flexstress::sim
