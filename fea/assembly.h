// Global matrices of a beam-frame body and the map between full and free (unsupported) dofs.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "fea/beam_model.h"

namespace flexstress::fea {

using SparseMatrix = Eigen::SparseMatrix<double>;

struct DofMap {
  int n_dofs = 0;
  std::vector<int> free_of_dof;   ///< (n_dofs) index among free dofs, or -1 if supported
  std::vector<int> free_dofs;     ///< (n_free) global dof of each free dof
  std::vector<int> support_dofs;  ///< global dofs held by supports, in model order
  int n_free() const { return static_cast<int>(free_dofs.size()); }
};

DofMap BuildDofMap(const BeamModel& m);

/// Global element dof indices of element e.
std::vector<int> ElementDofs(const BeamModel& m, int e);

/// Full stiffness (n_dofs x n_dofs).
SparseMatrix AssembleStiffness(const BeamModel& m);

/// Full mass matrix (n_dofs x n_dofs): lumped (half of each element's mass at each end node on
/// the translational dofs, no rotary inertia) or consistent, plus point masses.
SparseMatrix AssembleMass(const BeamModel& m);

/// Lumped translational mass per node (n_nodes), point masses included. This is m_p of
/// METHOD.md §3, used for the inertia load cases whatever mass matrix the modes used.
Eigen::VectorXd LumpedNodeMass(const BeamModel& m);

/// Rows and columns of the free dofs.
SparseMatrix FreeBlock(const SparseMatrix& A, const DofMap& map);

}  // namespace flexstress::fea
