// Static solves with one factorisation and a block of right-hand sides.
#include "fem/static_solver.h"

#include <utility>

#include "common/error.h"
#include "fem/frame_element.h"

namespace flexstress::fem {

StaticSolver::StaticSolver(const BodyModel& m) : StaticSolver(m, m.supports) {}

StaticSolver::StaticSolver(const BodyModel& m, const std::vector<Support>& supports)
    : StaticSolver(m, supports, AssembleStiffness(m)) {}

StaticSolver::StaticSolver(const BodyModel& m, const std::vector<Support>& supports, SparseMatrix K)
    : map_(BuildDofMap(m, supports)), K_(std::move(K)), solver_(m.file + ": stiffness of body '" + m.name + "'") {
  if (map_.n_free() == 0) {
    throw InputError(m.file + ": body '" + m.name + "': no free dofs: the supports hold every dof of its " +
                     std::to_string(m.n_nodes()) + " node(s), so no load can deform it (remove supports)");
  }
  solver_.Factorize(FreeBlock(K_, map_));
}

Eigen::MatrixXd StaticSolver::Displacements(const Eigen::Ref<const Eigen::MatrixXd>& loads) const {
  return map_.Expand(solver_.Solve(map_.ReduceLoads(loads)));
}

Eigen::MatrixXd StaticSolver::Reactions(const Eigen::Ref<const Eigen::MatrixXd>& u,
                                        const Eigen::Ref<const Eigen::MatrixXd>& loads) const {
  // Only the rows T_support touches matter (the supported dofs and the dofs coupled to them), and K
  // is symmetric: row r of K u is column r of K against u. The full product K u took a second for
  // 108 cases on 100k dofs (bench/solid_modes.sh).
  const SparseMatrix& Ts = map_.T_support;
  std::vector<int> index(static_cast<size_t>(Ts.rows()), -1), rows;
  for (int c = 0; c < Ts.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(Ts, c); it; ++it) {
      if (index[static_cast<size_t>(it.row())] < 0) {
        index[static_cast<size_t>(it.row())] = static_cast<int>(rows.size());
        rows.push_back(static_cast<int>(it.row()));
      }
    }
  }
  Eigen::MatrixXd residual(static_cast<long>(rows.size()), u.cols());
  for (long c = 0; c < u.cols(); ++c) {
    for (size_t k = 0; k < rows.size(); ++k) {
      double sum = -loads(rows[k], c);
      for (SparseMatrix::InnerIterator it(K_, rows[k]); it; ++it) sum += it.value() * u(it.row(), c);
      residual(static_cast<long>(k), c) = sum;
    }
  }
  std::vector<Eigen::Triplet<double>> t;
  for (int c = 0; c < Ts.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(Ts, c); it; ++it) t.emplace_back(index[static_cast<size_t>(it.row())], c, it.value());
  }
  SparseMatrix Ts_rows(static_cast<long>(rows.size()), Ts.cols());
  Ts_rows.setFromTriplets(t.begin(), t.end());
  return Ts_rows.transpose() * residual;
}

Eigen::MatrixXd EndResultants(const BodyModel& m, const Eigen::Ref<const Eigen::MatrixXd>& u) {
  const int n_el = m.mesh.n_elements();
  Eigen::MatrixXd R(n_el * 12, u.cols());
  for (int e = 0; e < n_el; ++e) {
    const std::vector<int> dofs = ElementDofs(m, e);
    Eigen::VectorXd ue(static_cast<long>(dofs.size()));
    for (long c = 0; c < u.cols(); ++c) {
      for (size_t k = 0; k < dofs.size(); ++k) ue[static_cast<long>(k)] = u(dofs[k], c);
      const Eigen::Matrix<double, 2, 6> r = ElementEndResultants(m, e, ue);
      for (int end = 0; end < 2; ++end) R.block<6, 1>(ResultantRow(e, end, 0), c) = r.row(end).transpose();
    }
  }
  return R;
}

}  // namespace flexstress::fem
