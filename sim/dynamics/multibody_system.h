// The equations of motion of a multibody scene as one DAE for IDA, in the stabilised index-2
// form of Gear, Gupta and Leimkuhler (1985):
//   q' = T_q(q) (v + C^T mu)        kinematics, mu = 0 on the exact solution
//   M(q) v' + C^T lambda = Q(q,v,t) dynamics, lambda = constraint multipliers
//   C(q,t) v + phi_t = 0            velocity constraints
//   phi(q,t) = 0                    position constraints
// y = [q, v, lambda, mu]; lambda and mu are algebraic (excluded from IDA's error test). The
// bodies are seen through the Body interface only. Redundant constraint rows (e.g. a planar loop
// modelled with spatial revolute joints) are left out: which rows are kept is a RowSelection,
// chosen once by the initial assembly (sim/assembly/initial_assembly.h) and fixed after.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/dynamics/body.h"
#include "sim/dynamics/joint_constraints.h"
#include "sim/model/scene_model.h"

namespace flexstress::sim {

/// The constraint rows the equations keep (independent rows), out of all rows. Immutable.
class RowSelection {
 public:
  /// Every row.
  static RowSelection All(int n_rows);
  /// `active`: sorted, distinct indices below n_rows.
  RowSelection(std::vector<int> active, int n_rows);
  const std::vector<int>& active() const { return active_; }
  int n_rows() const { return n_rows_; }
  int n_active() const { return static_cast<int>(active_.size()); }
  bool IsActive(int row) const;

 private:
  std::vector<int> active_;
  int n_rows_ = 0;
};

/// Accelerations and multipliers at a state, from the index-1 (acceleration-level) system.
struct Dynamics {
  std::vector<BodyState> states;
  Eigen::VectorXd v_dot;        ///< (nv)
  Eigen::VectorXd lambda;       ///< (all rows; zero on rows left out)
  double position_residual = 0, velocity_residual = 0;
};

class MultibodySystem {
 public:
  /// `model` must outlive the system.
  MultibodySystem(const MultibodyModel& model, Formulation f, RowSelection rows);
  /// With every constraint row (what the initial assembly starts from).
  MultibodySystem(const MultibodyModel& model, Formulation f);

  int nq() const { return nq_; }
  int nv() const { return nv_; }
  int n_active_rows() const { return rows_.n_active(); }
  int n() const { return nq_ + nv_ + 2 * n_active_rows(); }
  const BodyList& bodies() const { return bodies_; }
  const ConstraintSet& constraints() const { return constraints_; }
  const RowSelection& rows() const { return rows_; }
  const MultibodyModel& model() const { return model_; }
  Formulation formulation() const { return f_; }
  int q_offset(int b) const { return q_off_[static_cast<size_t>(b)]; }
  int v_offset(int b) const { return v_off_[static_cast<size_t>(b)]; }
  /// Labels of the rows left out as redundant.
  std::vector<std::string> RedundantRows() const;

  /// q and v of every body from the scene's initial guesses.
  Eigen::VectorXd InitialPositions() const;
  Eigen::VectorXd InitialVelocities() const;
  /// y = [q, v, lambda, mu] and y' consistent with (q, v) at t: v' and lambda from Solve, mu = 0
  /// (the start, and a restart after a load discontinuity).
  void ConsistentState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& y,
                       Eigen::VectorXd& yp) const;

  void Residual(double t, const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& yp,
                Eigen::Ref<Eigen::VectorXd> r) const;
  /// The constraint rows of Residual alone (velocity, then position: 2 n_active_rows()), without
  /// the forces: for a scheme that takes them at another point than the dynamics
  /// (generalised-alpha takes them at the step's end).
  void ConstraintResidual(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> r) const;
  /// dF/dy + cj dF/dy': exact in y', the multipliers and the linear velocity terms; forward
  /// differences in q (whole residual where a column reaches joints, loads or the mass matrix,
  /// body-local elsewhere) and in each body's own velocity-dependent forces.
  void Jacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::MatrixXd> J) const;
  /// The nonzeros Jacobian may have, compressed by columns (n + 1 column starts, rows): each
  /// body's LocalCouplings in its dynamics rows, its kinematic rows (diagonal for
  /// IdentityKinematics), the diagonal, and for each constraint row the coordinates of the nodes
  /// it reaches (the nonzero columns of C at y and at two perturbed states, widened to whole
  /// nodes) against each other, its multipliers and its own rows. Linear in the number of nodes
  /// for nodal beams (tests/sim/sparse_jacobian_test.cpp checks that no Jacobian entry falls
  /// outside it).
  void JacobianPattern(double t, const Eigen::VectorXd& y, std::vector<long>& column_starts,
                       std::vector<long>& rows) const;
  /// True when a body is a nodal beam: IDA then factors the sparse pattern (KLU) and Solve uses
  /// a sparse LU, so the cost grows with the elements, not with their square or cube.
  bool sparse() const { return sparse_; }
  /// Overrides the choice (the scene's [time] linear_solver).
  void set_sparse(bool sparse) { sparse_ = sparse; }
  /// Which entries of y IDA's error test sees.
  std::vector<bool> DifferentialMask() const;

  /// The bodies' states at y (or at [q, v]: the first nq + nv entries are read).
  std::vector<BodyState> States(const Eigen::Ref<const Eigen::VectorXd>& y) const;
  /// ... with each body's v' from yp (what a stiffened body's forces depend on).
  std::vector<BodyState> States(const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& yp) const;
  Dynamics Solve(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const;
  /// All constraint rows at a state (the assembly uses them before rows are selected).
  ConstraintEval AllConstraints(const std::vector<BodyState>& s, double t, bool with_c2) const;
  /// Force and moment (inertial) of joint j on its side s, from all-row multipliers.
  void JointReaction(const Dynamics& d, int joint, int side, double t, Eigen::Vector3d& force, Eigen::Vector3d& moment) const;
  /// Inertial force and torque vector of an applied load at t.
  void LoadVector(const AppliedLoad& l, const BodyState& s, double t, Eigen::Vector3d& force, Eigen::Vector3d& torque) const;
  /// (kinetic, gravity potential, strain) energy in J.
  Eigen::Vector3d Energy(const Eigen::Ref<const Eigen::VectorXd>& y) const;
  /// Smallest / largest singular value of the kept constraint Jacobian, and the row that
  /// dominates the weakest direction.
  double ConstraintConditioning(double t, const Eigen::Ref<const Eigen::VectorXd>& y, int* weakest_row) const;

  /// Columns (nv x k) of the motions the assembly and the velocity projection may use: every
  /// body's AssemblyDirections at positions q.
  Eigen::MatrixXd AssemblyBasis(const Eigen::VectorXd& q) const;
  /// Moves every body by its part of `step` (k) along AssemblyBasis.
  void AssemblyStep(Eigen::VectorXd& q, const Eigen::VectorXd& step) const;

 private:
  ConstraintEval Active(const ConstraintEval& all) const;
  /// The bodies' mass matrices; with `effective`, M - dQ/dv', the mass of the dynamics rows when
  /// the v'-dependent part of the forces (a stiffened body's) is moved to the left.
  Eigen::MatrixXd MassMatrix(const std::vector<BodyState>& s, bool effective = true) const;
  /// The acceleration-level system [M C^T; C 0] x = rhs by a dense full-pivoting LU, or by a
  /// sparse LU when sparse(); throws when it is singular.
  Eigen::VectorXd SolveKkt(const std::vector<BodyState>& s, const Eigen::MatrixXd& C, const Eigen::VectorXd& rhs,
                           double t) const;
  Eigen::VectorXd Forces(const std::vector<BodyState>& s, double t) const;

  const MultibodyModel& model_;
  Formulation f_;
  BodyList bodies_;
  ConstraintSet constraints_;
  RowSelection rows_;
  std::vector<int> q_off_, v_off_;
  int nq_ = 0, nv_ = 0;
  /// q columns whose Jacobian needs differences of the whole residual (Body::WholeResidualColumns).
  std::vector<bool> full_difference_;
  bool sparse_ = false;
};

}  // namespace flexstress::sim
