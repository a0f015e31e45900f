// Case load vectors: -m_p R(s0)[:,k], -m_p phi_i(p) (and its planar/general variants), unit forces.
#include "fea/load_vectors.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"

namespace flexstress::fea {

Eigen::MatrixXd CaseLoadVectors(const fem::BodyModel& m, const Eigen::VectorXd& node_mass_kg, const ModesData& modes,
                                const std::vector<LoadCase>& cases) {
  const int nd = m.dofs_per_node();
  const int n_trans = TranslationalDofs(m.layout);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(m.n_dofs(), static_cast<long>(cases.size()));
  for (size_t ci = 0; ci < cases.size(); ++ci) {
    const LoadCase& lc = cases[ci];
    const long c = static_cast<long>(ci);
    if (lc.kind == CaseKind::kNodalForce || lc.kind == CaseKind::kNodalMoment) {
      const int p = m.PointIndex(lc.node_id);
      if (p < 0) throw InputError(m.file + ": load case '" + lc.Label() + "': node is not in the model");
      const DofLayout layout = m.PointLayout(p);
      int dof = -1;
      if (lc.kind == CaseKind::kNodalForce) {
        if (lc.component < TranslationalDofs(layout)) dof = lc.component;
      } else {
        dof = RotationDof(layout, lc.component);
      }
      if (dof < 0) {
        throw InputError(m.file + ": load case '" + lc.Label() + "' has no dof at its node" +
                         (layout == DofLayout::kSolid ? " (a mesh node of a solid has no rotations: moments act on interface nodes)"
                                                      : " in a planar model"));
      }
      F(m.PointDof(p, dof), c) = 1.0;
      continue;
    }
    for (int p = 0; p < m.n_nodes(); ++p) {
      const double mp = node_mass_kg[p];
      if (mp == 0.0) continue;
      Eigen::Vector3d f = Eigen::Vector3d::Zero();
      switch (lc.kind) {
        case CaseKind::kRigid: f = -mp * RigidInertiaShape(m.mesh.node_xyz_m.row(p).transpose()).col(lc.j); break;
        case CaseKind::kDeformation: f[lc.j] = -mp * modes.Translation(lc.mode, p)[lc.k]; break;
        case CaseKind::kDeformationFixed: f = -mp * modes.Translation(lc.mode, p); break;
        case CaseKind::kDeformationInPlane: {
          const Eigen::Vector3d phi = modes.Translation(lc.mode, p);
          f = -mp * Eigen::Vector3d(phi.x(), phi.y(), 0.0);  // the motion across the plane has its own case
          break;
        }
        case CaseKind::kDeformationOutOfPlane: f.z() = -mp * modes.Translation(lc.mode, p).z(); break;
        case CaseKind::kDeformationCross: {
          const Eigen::Vector3d phi = modes.Translation(lc.mode, p);
          f = -mp * Eigen::Vector3d(-phi.y(), phi.x(), 0.0);  // J phi
          break;
        }
        default: break;
      }
      for (int d = 0; d < n_trans; ++d) F(p * nd + d, c) = f[d];
    }
  }
  return F;
}

std::vector<bool> ModesLeaveThePlane(const fem::BodyModel& m, const ModesData& modes) {
  std::vector<bool> out(static_cast<size_t>(modes.n_modes()), false);
  if (m.planar()) return out;
  for (int i = 0; i < modes.n_modes(); ++i) {
    double largest = 0, across = 0;
    for (int p = 0; p < modes.n_points(); ++p) {
      const Eigen::Vector3d t = modes.Translation(i, p);
      largest = std::max(largest, t.cwiseAbs().maxCoeff());
      across = std::max(across, std::abs(t.z()));
    }
    out[static_cast<size_t>(i)] = across > 1e-9 * largest;
  }
  return out;
}

Eigen::MatrixXd NetForce(const fem::BodyModel& m, const Eigen::MatrixXd& loads) {
  Eigen::MatrixXd net = Eigen::MatrixXd::Zero(3, loads.cols());
  for (int p = 0; p < m.n_nodes() + m.n_interfaces(); ++p) {
    for (int d = 0; d < TranslationalDofs(m.PointLayout(p)); ++d) net.row(d) += loads.row(m.PointDof(p, d));
  }
  return net;
}

}  // namespace flexstress::fea
