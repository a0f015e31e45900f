// Automatic determinate supports. Any determinate support gives the same stress for a
// self-equilibrated load (METHOD.md §6.5); the choice only has to be well conditioned.
#include "fem/static_supports.h"

#include <algorithm>
#include <cmath>

#include <Eigen/SVD>

#include "common/error.h"
#include "common/skew.h"

namespace flexstress::fem {
namespace {

// The rows of the rigid-body motion [t; theta] -> u_d at point x: e_d^T [I, -skew(x)].
Eigen::Matrix<double, 1, 6> RigidRow(const Eigen::Vector3d& x, int d) {
  Eigen::Matrix<double, 1, 6> r = Eigen::Matrix<double, 1, 6>::Zero();
  r(d) = 1.0;
  r.tail<3>() = -Skew(x).row(d);
  return r;
}

double SmallestSingularValue(const Eigen::MatrixXd& A) {
  return Eigen::JacobiSVD<Eigen::MatrixXd>(A).singularValues().minCoeff();
}

int Farthest(const BodyModel& m, const Eigen::Vector3d& from) {
  int best = 0;
  double d = -1;
  for (int p = 0; p < m.n_nodes(); ++p) {
    const double q = (m.mesh.node_xyz_m.row(p).transpose() - from).squaredNorm();
    if (q > d) {
      d = q;
      best = p;
    }
  }
  return best;
}

}  // namespace

std::vector<Support> ThreeTwoOneSupport(const BodyModel& m) {
  const Eigen::Vector3d centroid = m.mesh.node_xyz_m.colwise().mean().transpose();
  const int a = Farthest(m, centroid);
  const Eigen::Vector3d xa = m.mesh.node_xyz_m.row(a).transpose();
  const int b = Farthest(m, xa);
  const Eigen::Vector3d xb = m.mesh.node_xyz_m.row(b).transpose();
  const Eigen::Vector3d axis = (xb - xa).normalized();
  int c = 0;
  double dc = -1;
  for (int p = 0; p < m.n_nodes(); ++p) {
    const Eigen::Vector3d r = m.mesh.node_xyz_m.row(p).transpose() - xa;
    const double q = (r - r.dot(axis) * axis).squaredNorm();
    if (q > dc) {
      dc = q;
      c = p;
    }
  }
  const double size = (xb - xa).norm();
  if (!(std::sqrt(dc) > 1e-6 * size)) {
    throw InputError(m.file + ": body '" + m.name + "': its nodes lie on one line; a 3-2-1 support needs three off it "
                     "(give [influence.supports])");
  }
  // Rows of the supported components, measured about the centroid for conditioning.
  Eigen::MatrixXd rows(0, 6);
  auto add = [&](int p, int d) {
    rows.conservativeResize(rows.rows() + 1, 6);
    rows.row(rows.rows() - 1) = RigidRow(m.mesh.node_xyz_m.row(p).transpose() - centroid, d);
  };
  for (int d = 0; d < 3; ++d) add(a, d);
  std::vector<Support> out = {{a, {0, 1, 2}}, {b, {}}, {c, {}}};
  // Two components at B, one at C, each time the one that keeps the constraint rows best conditioned
  // (rotation columns divided by the body size, so that both parts weigh alike).
  auto choose = [&](int p, Support& s) {
    int best = -1;
    double best_sigma = -1;
    for (int d = 0; d < 3; ++d) {
      if (std::find(s.dofs.begin(), s.dofs.end(), d) != s.dofs.end()) continue;
      Eigen::MatrixXd trial = rows;
      trial.conservativeResize(rows.rows() + 1, 6);
      trial.row(rows.rows()) = RigidRow(m.mesh.node_xyz_m.row(p).transpose() - centroid, d);
      trial.rightCols<3>() /= size;
      const double sigma = SmallestSingularValue(trial);
      if (sigma > best_sigma) {
        best_sigma = sigma;
        best = d;
      }
    }
    s.dofs.push_back(best);
    add(p, best);
  };
  choose(b, out[1]);
  choose(b, out[1]);
  choose(c, out[2]);
  Eigen::MatrixXd scaled = rows;
  scaled.rightCols<3>() /= size;
  if (!(SmallestSingularValue(scaled) > 1e-6)) {
    throw InputError(m.file + ": body '" + m.name + "': no well-conditioned 3-2-1 support found (give [influence.supports])");
  }
  return out;
}

std::vector<Support> StaticCaseSupports(const BodyModel& m, std::string* description) {
  if (!m.influence.static_supports.empty()) {
    *description = "the supports of [influence.supports]";
    return m.influence.static_supports;
  }
  if (!m.supports.empty()) {
    *description = "the modal supports";
    return m.supports;
  }
  if (m.n_interfaces() > 0) {
    *description = "interface '" + m.interfaces.front().name + "' (node " + std::to_string(m.interfaces.front().id) +
                   ") clamped, 6 dofs (chosen for the free body)";
    return {{m.n_nodes(), {0, 1, 2, 3, 4, 5}}};
  }
  if (!m.solid()) {
    // A frame node has rotations: one node clamped is determinate (the one nearest the centroid,
    // for short lever arms). A 3-2-1 support would hold rotations as if they were translations.
    const Eigen::Vector3d centroid = m.mesh.node_xyz_m.colwise().mean().transpose();
    Eigen::Index p = 0;
    (m.mesh.node_xyz_m.rowwise() - centroid.transpose()).rowwise().squaredNorm().minCoeff(&p);
    Support clamp{static_cast<int>(p), {}};
    for (int d = 0; d < m.dofs_per_node(); ++d) clamp.dofs.push_back(d);
    *description = "node " + std::to_string(m.PointId(clamp.node)) + " clamped (chosen for the free body)";
    return {clamp};
  }
  std::vector<Support> s = ThreeTwoOneSupport(m);
  *description = "3-2-1 on nodes " + std::to_string(m.PointId(s[0].node)) + ", " + std::to_string(m.PointId(s[1].node)) +
                 ", " + std::to_string(m.PointId(s[2].node)) + " (chosen for the free body)";
  return s;
}

}  // namespace flexstress::fem
