// Assembly of global matrices through the element interface.
#include "fem/assembly.h"

#include <algorithm>
#include <utility>

#include "fem/element_batches.h"
#include "fem/element_kind.h"

namespace flexstress::fem {

std::vector<int> ElementDofs(const BodyModel& m, int e) {
  const int n = m.dofs_per_node();
  std::vector<int> dofs;
  for (int node : m.mesh.elements[static_cast<size_t>(e)].nodes) {
    for (int d = 0; d < n; ++d) dofs.push_back(node * n + d);
  }
  return dofs;
}

namespace {

const ElementKind& KindOfElement(const BodyModel& m, int e) { return KindOf(m.mesh.elements[static_cast<size_t>(e)].type); }

// Assembly into a compressed-column matrix whose pattern is built once from the node adjacency:
// column (node b, dof d) holds the dofs of every node sharing an element with b, node by node, so
// an element entry lands at a computed offset. Memory is the matrix itself (no triplet list, which
// for a 300k-dof tet10 mesh would be ~1 GB).
class BlockAssembler {
 public:
  explicit BlockAssembler(const BodyModel& m) : m_(m), dpn_(m.dofs_per_node()) {
    adj_.resize(static_cast<size_t>(m.n_nodes()));
    for (const auto& e : m.mesh.elements) {
      for (int a : e.nodes) adj_[static_cast<size_t>(a)].insert(adj_[static_cast<size_t>(a)].end(), e.nodes.begin(), e.nodes.end());
    }
    for (auto& list : adj_) {
      std::sort(list.begin(), list.end());
      list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    const long n = m.n_dofs();
    outer_.assign(static_cast<size_t>(n + 1), 0);
    for (int b = 0; b < m.n_nodes(); ++b) {
      for (int d = 0; d < dpn_; ++d) outer_[static_cast<size_t>(b * dpn_ + d + 1)] = static_cast<int>(adj_[static_cast<size_t>(b)].size()) * dpn_;
    }
    for (long c = 0; c < n; ++c) outer_[static_cast<size_t>(c + 1)] += outer_[static_cast<size_t>(c)];
    // The result is filled in place: no second copy of a matrix that is ~100 MB for 300k dofs.
    A_.resize(n, n);
    A_.resizeNonZeros(outer_.back());
    std::copy(outer_.begin(), outer_.end(), A_.outerIndexPtr());
    int* inner = A_.innerIndexPtr();
    for (int b = 0; b < m.n_nodes(); ++b) {
      for (int d = 0; d < dpn_; ++d) {
        int k = outer_[static_cast<size_t>(b * dpn_ + d)];
        for (int a : adj_[static_cast<size_t>(b)]) {
          for (int da = 0; da < dpn_; ++da) inner[k++] = a * dpn_ + da;
        }
      }
    }
    std::fill(A_.valuePtr(), A_.valuePtr() + A_.nonZeros(), 0.0);
  }

  void Add(int e, const Eigen::MatrixXd& ke) {
    const auto& nodes = m_.mesh.elements[static_cast<size_t>(e)].nodes;
    for (size_t j = 0; j < nodes.size(); ++j) {
      const auto& list = adj_[static_cast<size_t>(nodes[j])];
      for (size_t i = 0; i < nodes.size(); ++i) {
        const int pos = static_cast<int>(std::lower_bound(list.begin(), list.end(), nodes[i]) - list.begin());
        for (int db = 0; db < dpn_; ++db) {
          double* column = A_.valuePtr() + outer_[static_cast<size_t>(nodes[j] * dpn_ + db)] + pos * dpn_;
          for (int da = 0; da < dpn_; ++da) column[da] += ke(static_cast<long>(i) * dpn_ + da, static_cast<long>(j) * dpn_ + db);
        }
      }
    }
  }

  SparseMatrix Finish() {
    A_.prune(0.0);  // frames: exact zeros of the element blocks stay out of the pattern (in place)
    return std::move(A_);
  }

 private:
  const BodyModel& m_;
  int dpn_;
  std::vector<std::vector<int>> adj_;
  std::vector<int> outer_;
  SparseMatrix A_;
};

}  // namespace

SparseMatrix AssembleStiffness(const BodyModel& m) {
  BlockAssembler a(m);
  ForEachElementBatch<Eigen::MatrixXd>(
      m.mesh.n_elements(), [&](int e) { return KindOfElement(m, e).Stiffness(m, e); },
      [&](int e, const Eigen::MatrixXd& ke) { a.Add(e, ke); });
  return a.Finish();
}

namespace {
Eigen::VectorXd ElementSlice(const std::vector<int>& dofs, const Eigen::Ref<const Eigen::VectorXd>& u) {
  Eigen::VectorXd ue(static_cast<long>(dofs.size()));
  for (size_t k = 0; k < dofs.size(); ++k) ue[static_cast<long>(k)] = u[dofs[k]];
  return ue;
}
}  // namespace

SparseMatrix AssembleGeometricStiffness(const BodyModel& m, const Eigen::Ref<const Eigen::VectorXd>& u) {
  BlockAssembler a(m);
  for (int e = 0; e < m.mesh.n_elements(); ++e) {
    a.Add(e, KindOfElement(m, e).GeometricStiffness(m, e, ElementSlice(ElementDofs(m, e), u)));
  }
  return a.Finish();
}

Eigen::VectorXd ElementAxialForces(const BodyModel& m, const Eigen::Ref<const Eigen::VectorXd>& u) {
  Eigen::VectorXd N(m.mesh.n_elements());
  for (int e = 0; e < m.mesh.n_elements(); ++e) N[e] = KindOfElement(m, e).AxialForce(m, e, ElementSlice(ElementDofs(m, e), u));
  return N;
}

Eigen::VectorXd LumpedNodeMass(const BodyModel& m) {
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(m.n_nodes());
  for (int e = 0; e < m.mesh.n_elements(); ++e) {
    const auto& nodes = m.mesh.elements[static_cast<size_t>(e)].nodes;
    const Eigen::VectorXd me = KindOfElement(m, e).LumpedMass(m, e);
    for (size_t k = 0; k < nodes.size(); ++k) mass[nodes[k]] += me[static_cast<long>(k)];
  }
  for (const auto& p : m.point_masses) mass[p.node] += p.mass_kg;
  return mass;
}

SparseMatrix AssembleMass(const BodyModel& m) {
  const int n = m.dofs_per_node();
  const int n_trans = TranslationalDofs(m.layout);
  if (m.mass_kind == MassKind::kConsistent) {
    BlockAssembler a(m);
    ForEachElementBatch<Eigen::MatrixXd>(
        m.mesh.n_elements(), [&](int e) { return KindOfElement(m, e).ConsistentMass(m, e); },
        [&](int e, const Eigen::MatrixXd& me) { a.Add(e, me); });
    SparseMatrix M = a.Finish();
    for (const auto& p : m.point_masses) {
      for (int d = 0; d < n_trans; ++d) M.coeffRef(p.node * n + d, p.node * n + d) += p.mass_kg;
    }
    return M;
  }
  std::vector<Eigen::Triplet<double>> trip;
  const Eigen::VectorXd mass = LumpedNodeMass(m);
  for (int p = 0; p < m.n_nodes(); ++p) {
    for (int d = 0; d < n_trans; ++d) trip.emplace_back(p * n + d, p * n + d, mass[p]);
  }
  SparseMatrix M(m.n_dofs(), m.n_dofs());
  M.setFromTriplets(trip.begin(), trip.end());
  return M;
}

SparseMatrix FreeBlock(const SparseMatrix& A, const DofMap& map) { return map.Reduce(A); }

}  // namespace flexstress::fem
