// Static response of a supported beam-frame body to blocks of nodal loads: displacements,
// element-end section resultants and support reactions, with one CHOLMOD factorisation.
#pragma once

#include <string>

#include <Eigen/Core>

#include "fea/assembly.h"
#include "fea/beam_model.h"
#include "fea/cholmod_solver.h"

namespace flexstress::fea {

class StaticSolver {
 public:
  /// Assembles and factorises the free-dof stiffness. @throws NumericalError for a mechanism.
  explicit StaticSolver(const BeamModel& m);

  /// Full displacements (n_dofs x k) for full nodal loads (n_dofs x k); supported dofs stay 0.
  Eigen::MatrixXd Displacements(const Eigen::Ref<const Eigen::MatrixXd>& loads) const;

  /// Support reactions (n_support_dofs x k): K u - F on the supported dofs.
  Eigen::MatrixXd Reactions(const Eigen::Ref<const Eigen::MatrixXd>& u, const Eigen::Ref<const Eigen::MatrixXd>& loads) const;

  const DofMap& dof_map() const { return map_; }
  const SparseMatrix& stiffness() const { return K_; }

 private:
  const BeamModel& model_;
  DofMap map_;
  SparseMatrix K_;
  CholmodSolver solver_;
};

/// Element-end resultants (n_el*2*6 x k) of full displacement columns (n_dofs x k); row
/// ((e*2 + end)*6 + component), components N, Vy, Vz, T, My, Mz.
Eigen::MatrixXd EndResultants(const BeamModel& m, const Eigen::Ref<const Eigen::MatrixXd>& u);

}  // namespace flexstress::fea
