// Assembly of global matrices from the frame elements.
#include "fea/assembly.h"

#include "fea/beam_element.h"

namespace flexstress::fea {

DofMap BuildDofMap(const BeamModel& m) {
  DofMap map;
  map.n_dofs = m.n_dofs();
  std::vector<bool> held(static_cast<size_t>(map.n_dofs), false);
  for (const auto& s : m.supports) {
    for (int d : s.dofs) {
      const int g = s.node * m.dofs_per_node() + d;
      if (!held[static_cast<size_t>(g)]) map.support_dofs.push_back(g);
      held[static_cast<size_t>(g)] = true;
    }
  }
  map.free_of_dof.assign(static_cast<size_t>(map.n_dofs), -1);
  for (int g = 0; g < map.n_dofs; ++g) {
    if (!held[static_cast<size_t>(g)]) {
      map.free_of_dof[static_cast<size_t>(g)] = map.n_free();
      map.free_dofs.push_back(g);
    }
  }
  return map;
}

std::vector<int> ElementDofs(const BeamModel& m, int e) {
  const int n = m.dofs_per_node();
  const auto& el = m.elements[static_cast<size_t>(e)];
  std::vector<int> dofs;
  for (int node : {el.node_a, el.node_b}) {
    for (int d = 0; d < n; ++d) dofs.push_back(node * n + d);
  }
  return dofs;
}

namespace {
void Scatter(std::vector<Eigen::Triplet<double>>& trip, const std::vector<int>& dofs, const Eigen::MatrixXd& k) {
  for (size_t r = 0; r < dofs.size(); ++r) {
    for (size_t c = 0; c < dofs.size(); ++c) {
      const double v = k(static_cast<long>(r), static_cast<long>(c));
      if (v != 0.0) trip.emplace_back(dofs[r], dofs[c], v);
    }
  }
}
}  // namespace

SparseMatrix AssembleStiffness(const BeamModel& m) {
  std::vector<Eigen::Triplet<double>> trip;
  for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
    const Eigen::MatrixXd T = ElementRotation(m, e);
    Scatter(trip, ElementDofs(m, e), T.transpose() * ElementStiffnessLocal(m, e) * T);
  }
  SparseMatrix K(m.n_dofs(), m.n_dofs());
  K.setFromTriplets(trip.begin(), trip.end());
  return K;
}

Eigen::VectorXd LumpedNodeMass(const BeamModel& m) {
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(m.n_nodes());
  for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
    const double half = 0.5 * m.material.rho_kg_m3 * m.section.A_m2 * m.ElementLength(e);
    mass[m.elements[static_cast<size_t>(e)].node_a] += half;
    mass[m.elements[static_cast<size_t>(e)].node_b] += half;
  }
  for (const auto& p : m.point_masses) mass[p.node] += p.mass_kg;
  return mass;
}

SparseMatrix AssembleMass(const BeamModel& m) {
  std::vector<Eigen::Triplet<double>> trip;
  const int n = m.dofs_per_node();
  const int n_trans = m.planar ? 2 : 3;
  if (m.mass_kind == "lumped") {
    const Eigen::VectorXd mass = LumpedNodeMass(m);
    for (int p = 0; p < m.n_nodes(); ++p) {
      for (int d = 0; d < n_trans; ++d) trip.emplace_back(p * n + d, p * n + d, mass[p]);
    }
  } else {
    for (int e = 0; e < static_cast<int>(m.elements.size()); ++e) {
      const Eigen::MatrixXd T = ElementRotation(m, e);
      Scatter(trip, ElementDofs(m, e), T.transpose() * ElementConsistentMassLocal(m, e) * T);
    }
    for (const auto& p : m.point_masses) {
      for (int d = 0; d < n_trans; ++d) trip.emplace_back(p.node * n + d, p.node * n + d, p.mass_kg);
    }
  }
  SparseMatrix M(m.n_dofs(), m.n_dofs());
  M.setFromTriplets(trip.begin(), trip.end());
  return M;
}

SparseMatrix FreeBlock(const SparseMatrix& A, const DofMap& map) {
  std::vector<Eigen::Triplet<double>> trip;
  for (int c = 0; c < A.outerSize(); ++c) {
    for (SparseMatrix::InnerIterator it(A, c); it; ++it) {
      const int r = map.free_of_dof[static_cast<size_t>(it.row())];
      const int cc = map.free_of_dof[static_cast<size_t>(it.col())];
      if (r >= 0 && cc >= 0) trip.emplace_back(r, cc, it.value());
    }
  }
  SparseMatrix B(map.n_free(), map.n_free());
  B.setFromTriplets(trip.begin(), trip.end());
  return B;
}

}  // namespace flexstress::fea
