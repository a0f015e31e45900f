// Static response of a supported body model to blocks of nodal loads: displacements, support
// reactions and (frames) element-end section resultants, with one CHOLMOD factorisation.
#pragma once

#include <string>

#include <Eigen/Core>

#include "common/element_table.h"
#include "fem/assembly.h"
#include "fem/body_model.h"
#include "fem/cholmod_solver.h"

namespace flexstress::fem {

class StaticSolver {
 public:
  /// Assembles and factorises the free-dof stiffness on `supports` (default: the model's own).
  /// @throws NumericalError for a mechanism.
  explicit StaticSolver(const BodyModel& m);
  StaticSolver(const BodyModel& m, const std::vector<Support>& supports);
  /// With the model's stiffness already assembled (AssembleStiffness(m)), e.g. by a modes run
  /// that then shares this factorisation (ComputeModes' `factor_of_K`).
  StaticSolver(const BodyModel& m, const std::vector<Support>& supports, SparseMatrix K);

  /// Full displacements (n_dofs x k) for full nodal loads (n_dofs x k); supported dofs stay 0.
  Eigen::MatrixXd Displacements(const Eigen::Ref<const Eigen::MatrixXd>& loads) const;

  /// Support reactions (n_support_dofs x k): K u - F on the supported dofs.
  Eigen::MatrixXd Reactions(const Eigen::Ref<const Eigen::MatrixXd>& u, const Eigen::Ref<const Eigen::MatrixXd>& loads) const;

  const DofMap& dof_map() const { return map_; }
  const SparseMatrix& stiffness() const { return K_; }
  /// The factorisation of the free-dof stiffness, dof_map().Reduce(stiffness()).
  const CholmodSolver& factor() const { return solver_; }

 private:
  DofMap map_;
  SparseMatrix K_;
  CholmodSolver solver_;
};

/// Element-end resultants (n_el*2*6 x k) of full displacement columns (n_dofs x k); row
/// ((e*2 + end)*6 + component), components N, Vy, Vz, T, My, Mz.
Eigen::MatrixXd EndResultants(const BodyModel& m, const Eigen::Ref<const Eigen::MatrixXd>& u);

}  // namespace flexstress::fem
