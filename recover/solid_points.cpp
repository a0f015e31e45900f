// Solid stress points.
#include "recover/solid_points.h"

#include <cmath>

#include "common/error.h"
#include "fem/solid_stress.h"

namespace flexstress::recover {
namespace {

// Stress influence (6 x k) at natural point xi of element e for displacement columns D whose
// first 3 n_nodes rows are the mesh translations.
Eigen::MatrixXd InsideElement(const SolidMeshTable& mesh, int e, const Eigen::Vector3d& xi, const Eigen::MatrixXd& D) {
  const std::vector<int> nodes = mesh.NodesOf(e);
  Eigen::MatrixXd De(3 * static_cast<long>(nodes.size()), D.cols());
  for (size_t a = 0; a < nodes.size(); ++a) De.middleRows(3 * static_cast<long>(a), 3) = D.middleRows(3L * nodes[a], 3);
  return fem::StressOperator(mesh, e, xi) * De;
}

// The node within 1e-9 of the mesh size of x, or -1.
int NodeAt(const SolidMeshTable& mesh, const Eigen::Vector3d& x) {
  if (mesh.node_xyz_m.rows() == 0) return -1;
  const double size = (mesh.node_xyz_m.colwise().maxCoeff() - mesh.node_xyz_m.colwise().minCoeff()).norm();
  Eigen::Index best = 0;
  const double d = (mesh.node_xyz_m.rowwise() - x.transpose()).rowwise().squaredNorm().minCoeff(&best);
  return std::sqrt(d) <= 1e-9 * size ? static_cast<int>(best) : -1;
}

}  // namespace

PointInfluence SolidPointInfluence(const InfluenceData& inf, const std::vector<StressPoint>& points,
                                   const std::string& points_file) {
  const SolidInfluence& s = inf.solid;
  const long n_p = static_cast<long>(points.size());
  PointInfluence out;
  out.cases.resize(6 * n_p, s.case_node_stress.cols());
  out.modes.resize(6 * n_p, s.modal_node_stress.cols());
  for (long k = 0; k < n_p; ++k) {
    const StressPoint& p = points[static_cast<size_t>(k)];
    auto fail = [&](const std::string& what) {
      throw InputError(AtLocation(points_file, p.line, "point '" + p.name + "' on solid body '" + p.body + "': " + what));
    };
    switch (p.kind) {
      case PointKind::kBeamFibre:
        fail("a beam fibre (element, xi, fibre) needs a beam body; give node, element and ip, or at_m");
        break;  // not reached: fail throws
      case PointKind::kSolidNode: {
        const int node = s.mesh.NodeIndex(p.node_id);
        if (node < 0) fail("the mesh has no node " + std::to_string(p.node_id));
        out.cases.middleRows(6 * k, 6) = s.case_node_stress.middleRows(6L * node, 6);
        out.modes.middleRows(6 * k, 6) = s.modal_node_stress.middleRows(6L * node, 6);
        break;
      }
      case PointKind::kSolidIntegrationPoint: {
        const int e = s.mesh.ElementIndex(p.element_id);
        if (e < 0) fail("the mesh has no element " + std::to_string(p.element_id));
        const auto ips = fem::IntegrationPoints(s.mesh, e);
        if (p.ip > static_cast<int>(ips.size())) {
          fail("element " + std::to_string(p.element_id) + " (" + s.mesh.element_types[static_cast<size_t>(e)] + ") has " +
               std::to_string(ips.size()) + " integration points, not " + std::to_string(p.ip));
        }
        const Eigen::Vector3d& xi = ips[static_cast<size_t>(p.ip - 1)];
        out.cases.middleRows(6 * k, 6) = InsideElement(s.mesh, e, xi, s.case_displacements);
        out.modes.middleRows(6 * k, 6) = InsideElement(s.mesh, e, xi, inf.mode_shapes);
        break;
      }
      case PointKind::kSolidCoordinates: {
        // Coordinates on a mesh node give that node's (averaged) stress, as a node id would:
        // a point and the hot spot or field value at the same place must agree.
        const int node = NodeAt(s.mesh, p.at_m);
        if (node >= 0) {
          out.cases.middleRows(6 * k, 6) = s.case_node_stress.middleRows(6L * node, 6);
          out.modes.middleRows(6 * k, 6) = s.modal_node_stress.middleRows(6L * node, 6);
          break;
        }
        const fem::MeshLocation at = fem::LocatePoint(s.mesh, p.at_m);
        if (at.element < 0) {
          fail("(" + std::to_string(p.at_m.x()) + ", " + std::to_string(p.at_m.y()) + ", " + std::to_string(p.at_m.z()) +
               ") m lies in no element of the mesh");
        }
        out.cases.middleRows(6 * k, 6) = InsideElement(s.mesh, at.element, at.xi, s.case_displacements);
        out.modes.middleRows(6 * k, 6) = InsideElement(s.mesh, at.element, at.xi, inf.mode_shapes);
        break;
      }
    }
  }
  return out;
}

}  // namespace flexstress::recover
