// The free dofs of a body model: supports removed and the couplings of its interface nodes
// eliminated. Every full displacement is u = T u_free, so a matrix A on the full dofs becomes
// T^T A T on the free ones; for a model without interfaces T is a column selection and the
// reduced matrices are the free blocks, entry for entry.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "fem/body_model.h"

namespace flexstress::fem {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct DofMap {
  int n_dofs = 0;
  SparseMatrix T;                 ///< (n_dofs x n_free): u = T u_free
  std::vector<int> support_dofs;  ///< global dofs held by supports, in model order
  /// (n_dofs x n_support): how the full dofs move with a unit motion of each supported dof; the
  /// support reactions of a displacement u under loads F are T_support^T (K u - F).
  SparseMatrix T_support;
  /// T split as S + D for Reduce: the column of each full dof whose row of T is a single 1 (a
  /// free dof; -1 otherwise), and the rows of the dofs a coupling makes dependent (D's rows).
  std::vector<int> free_column;
  std::vector<int> dependent_dofs;
  SparseMatrix D;  ///< (dependent_dofs.size() x n_free)
  int n_free() const { return static_cast<int>(T.cols()); }

  /// T^T A T (n_free x n_free) of a symmetric A.
  SparseMatrix Reduce(const SparseMatrix& A) const;
  /// T^T F for load columns on the full dofs (n_dofs x k).
  Eigen::MatrixXd ReduceLoads(const Eigen::Ref<const Eigen::MatrixXd>& F) const;
  /// T u_free (n_dofs x k).
  Eigen::MatrixXd Expand(const Eigen::Ref<const Eigen::MatrixXd>& u_free) const;
};

/// Free dofs of `supports` (the model's own, or the static cases' supports) with the model's
/// interface couplings: a rigid coupling makes its set's dofs follow the interface node; a
/// distributing one makes the interface node follow the weighted mean motion of its set (its six
/// dofs become dependent; a held one constrains the set instead, docs/solid-elements.md §2).
/// @throws InputError for a support on a dof that a rigid coupling ties to its interface node.
DofMap BuildDofMap(const BodyModel& m, const std::vector<Support>& supports);
DofMap BuildDofMap(const BodyModel& m);

/// The rigid-body motions of the model's points (n_dofs x 6): translations along x, y, z and
/// rotations about the body-frame axes through the origin (planar frames: the in-plane ones, 3
/// columns).
Eigen::MatrixXd RigidBodyModes(const BodyModel& m);

}  // namespace flexstress::fem
