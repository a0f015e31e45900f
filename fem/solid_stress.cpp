// Stress evaluation on solid mesh tables.
#include "fem/solid_stress.h"

#include "common/error.h"
#include "fem/element_batches.h"

namespace flexstress::fem {
namespace {

Eigen::MatrixXd Coordinates(const SolidMeshTable& t, const std::vector<int>& nodes) {
  Eigen::MatrixXd xyz(static_cast<long>(nodes.size()), 3);
  for (size_t k = 0; k < nodes.size(); ++k) xyz.row(static_cast<long>(k)) = t.node_xyz_m.row(nodes[k]);
  return xyz;
}

}  // namespace

SolidMeshTable MeshTableOf(const BodyModel& m) {
  SolidMeshTable t;
  t.node_ids = m.mesh.node_ids;
  t.node_xyz_m = m.mesh.node_xyz_m;
  t.offsets.push_back(0);
  t.elasticity.resize(m.mesh.n_elements(), 2);
  for (int e = 0; e < m.mesh.n_elements(); ++e) {
    const Element& el = m.mesh.elements[static_cast<size_t>(e)];
    t.element_ids.push_back(el.id);
    t.element_types.push_back(ElementTypeName(el.type));
    for (int n : el.nodes) t.connectivity.push_back(n);
    t.offsets.push_back(static_cast<std::int64_t>(t.connectivity.size()));
    t.elasticity.row(e) << m.MaterialOf(e).E_Pa, m.MaterialOf(e).nu;
  }
  return t;
}

SolidShape ShapeFromName(const std::string& name) {
  for (SolidShape s : {SolidShape::kTet4, SolidShape::kTet10, SolidShape::kHex8, SolidShape::kHex20, SolidShape::kHex20R}) {
    if (name == SolidShapeName(s)) return s;
  }
  throw InputError("unknown solid element type '" + name + "' (expected tet4, tet10, hex8, hex20 or hex20r)");
}

// The work runs on transposes (a node's k values contiguous): gathering element displacements
// from and scattering nodal stresses into the (dofs x k) column-major matrices touched one cache
// line per value. The element work (integration-point stresses, extrapolated to the element's
// nodes) runs on all cores; the sums at the nodes in element order.
Eigen::MatrixXd NodalStress(const SolidMeshTable& t, const Eigen::Ref<const Eigen::MatrixXd>& U, Extrapolation kind) {
  const long k = U.cols();
  const Eigen::MatrixXd Ut = U.transpose();                         // (k x 3 n)
  Eigen::MatrixXd St = Eigen::MatrixXd::Zero(k, 6L * t.n_nodes());  // (k x 6 n)
  Eigen::VectorXi count = Eigen::VectorXi::Zero(t.n_nodes());
  // One element's stresses at its nodes, (k x 6 n_element_nodes).
  auto element_stress = [&](int e) {
    const SolidShape s = ShapeFromName(t.element_types[static_cast<size_t>(e)]);
    const std::vector<int> nodes = t.NodesOf(e);
    const long n = static_cast<long>(nodes.size());
    Eigen::MatrixXd ue(3 * n, k);
    for (long a = 0; a < n; ++a) ue.middleRows(3 * a, 3) = Ut.middleCols(3L * nodes[static_cast<size_t>(a)], 3).transpose();
    const auto D = IsotropicElasticity(t.elasticity(e, 0), t.elasticity(e, 1));
    const Eigen::MatrixXd ip_t = SolidIntegrationPointStress(s, Coordinates(t, nodes), D, ue).transpose();  // (k x 6 n_ip)
    const Eigen::MatrixXd& E = IntegrationPointExtrapolation(s, kind);  // (n x n_ip)
    Eigen::MatrixXd out = Eigen::MatrixXd::Zero(k, 6 * n);
    for (long a = 0; a < n; ++a) {
      for (long g = 0; g < E.cols(); ++g) out.middleCols(6 * a, 6) += E(a, g) * ip_t.middleCols(6 * g, 6);
    }
    return out;
  };
  ForEachElementBatch<Eigen::MatrixXd>(t.n_elements(), element_stress, [&](int e, const Eigen::MatrixXd& out) {
    const std::vector<int> nodes = t.NodesOf(e);
    for (size_t a = 0; a < nodes.size(); ++a) {
      St.middleCols(6L * nodes[a], 6) += out.middleCols(6 * static_cast<long>(a), 6);
      ++count[nodes[a]];
    }
  });
  for (int p = 0; p < t.n_nodes(); ++p) {
    if (count[p] > 0) St.middleCols(6L * p, 6) /= count[p];
  }
  return St.transpose();
}

Eigen::MatrixXd StressOperator(const SolidMeshTable& t, int e, const Eigen::Vector3d& xi) {
  const SolidShape s = ShapeFromName(t.element_types[static_cast<size_t>(e)]);
  const auto D = IsotropicElasticity(t.elasticity(e, 0), t.elasticity(e, 1));
  return D * StrainDisplacement(s, Coordinates(t, t.NodesOf(e)), xi);
}

std::vector<Eigen::Vector3d> IntegrationPoints(const SolidMeshTable& t, int e) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& p : StiffnessRule(ShapeFromName(t.element_types[static_cast<size_t>(e)]))) out.push_back(p.xi);
  return out;
}

MeshLocation LocatePoint(const SolidMeshTable& t, const Eigen::Vector3d& x) {
  MeshLocation best;
  for (int e = 0; e < t.n_elements(); ++e) {
    const std::vector<int> nodes = t.NodesOf(e);
    const Eigen::MatrixXd xyz = Coordinates(t, nodes);
    const Eigen::RowVector3d lo = xyz.colwise().minCoeff(), hi = xyz.colwise().maxCoeff();
    const double pad = 1e-6 * (hi - lo).norm();
    if ((x.transpose().array() < lo.array() - pad).any() || (x.transpose().array() > hi.array() + pad).any()) continue;
    bool inside = false;
    const Eigen::Vector3d xi = NaturalCoordinatesOf(ShapeFromName(t.element_types[static_cast<size_t>(e)]), xyz, x, &inside);
    if (inside) {
      best.element = e;
      best.xi = xi;
      return best;
    }
  }
  return best;
}

}  // namespace flexstress::fem
