// Elimination of supports and interface couplings. Each coupling gives "dependent" dofs, written
// as combinations of independent ones; the constraint u_dep = sum c_j u_j is exact, so solving on
// the free dofs is the same as solving the constrained problem with Lagrange multipliers, and the
// choice of which dofs are eliminated does not change the solution.
#include "fem/dof_map.h"

#include <map>
#include <numeric>

#include <Eigen/LU>
#include <Eigen/QR>

#include "common/error.h"
#include "common/skew.h"

namespace flexstress::fem {
namespace {

struct Dependent {
  int dof = 0;
  std::vector<std::pair<int, double>> terms;  // u_dof = sum coefficient * u_j
};

// Rigid spider: u_p = u_ref + theta_ref x (x_p - x_ref) for every node p of the set.
void RigidCoupling(const BodyModel& m, int k, std::vector<Dependent>& deps) {
  const Interface& it = m.interfaces[static_cast<size_t>(k)];
  const int ref = m.n_nodes() + k;
  for (int p : it.nodes) {
    const Eigen::Vector3d r = m.mesh.node_xyz_m.row(p).transpose() - it.xyz_m;
    const Eigen::Matrix3d theta_part = -Skew(r);  // theta x r = -r x theta
    for (int d = 0; d < 3; ++d) {
      Dependent dep;
      dep.dof = m.PointDof(p, d);
      dep.terms.push_back({m.PointDof(ref, d), 1.0});
      for (int a = 0; a < 3; ++a) {
        if (theta_part(d, a) != 0.0) dep.terms.push_back({m.PointDof(ref, 3 + a), theta_part(d, a)});
      }
      deps.push_back(dep);
    }
  }
}

// Distributing coupling (RBE3): the interface node follows the weighted least-squares rigid
// motion of its set, t = sum w_i u_i / W, theta = I^-1 sum w_i r_i x u_i with I = sum w_i
// (|r|^2 1 - r r^T) about the weighted centroid c; the node at x_ref moves by t + theta x (x_ref - c).
// These 6 equations [u_ref; theta_ref] = C u_set make the interface dofs dependent, which adds no
// stiffness coupling (the interface node has none of its own). Rows whose interface dof a support
// holds become constraints on the set instead, solved for as many of the set's unsupported dofs
// (chosen by pivoted QR); only those couple the set densely.
void DistributingCoupling(const BodyModel& m, int k, const std::vector<bool>& held, std::vector<Dependent>& deps) {
  const Interface& it = m.interfaces[static_cast<size_t>(k)];
  const int ref = m.n_nodes() + k;
  const int n = static_cast<int>(it.nodes.size());
  const double W = std::accumulate(it.weights.begin(), it.weights.end(), 0.0);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) c += it.weights[static_cast<size_t>(i)] * m.mesh.node_xyz_m.row(it.nodes[static_cast<size_t>(i)]).transpose();
  c /= W;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d r = m.mesh.node_xyz_m.row(it.nodes[static_cast<size_t>(i)]).transpose() - c;
    I += it.weights[static_cast<size_t>(i)] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  const Eigen::Matrix3d I_inv = I.inverse();
  const Eigen::Matrix3d e_skew = Skew(it.xyz_m - c);
  Eigen::MatrixXd C(6, 3 * n);
  for (int i = 0; i < n; ++i) {
    const double w = it.weights[static_cast<size_t>(i)];
    const Eigen::Vector3d r = m.mesh.node_xyz_m.row(it.nodes[static_cast<size_t>(i)]).transpose() - c;
    const Eigen::Matrix3d A = w * I_inv * Skew(r);
    C.block<3, 3>(0, 3 * i) = (w / W) * Eigen::Matrix3d::Identity() - e_skew * A;
    C.block<3, 3>(3, 3 * i) = A;
  }
  auto set_dof = [&](int j) { return m.PointDof(it.nodes[static_cast<size_t>(j / 3)], j % 3); };
  std::vector<int> held_rows, free_rows;
  for (int a = 0; a < 6; ++a) (held[static_cast<size_t>(m.PointDof(ref, a))] ? held_rows : free_rows).push_back(a);
  const int h = static_cast<int>(held_rows.size());
  // Pivots: h unsupported set dofs that the held rows determine.
  std::vector<int> pivot;
  std::vector<bool> is_pivot(static_cast<size_t>(3 * n), false);
  Eigen::MatrixXd G;  // C_HP^-1 (h x h)
  if (h > 0) {
    std::vector<int> candidates;
    for (int j = 0; j < 3 * n; ++j) {
      if (!held[static_cast<size_t>(set_dof(j))]) candidates.push_back(j);
    }
    Eigen::MatrixXd Cc(h, static_cast<long>(candidates.size()));
    for (int q = 0; q < h; ++q) {
      for (size_t j = 0; j < candidates.size(); ++j) Cc(q, static_cast<long>(j)) = C(held_rows[static_cast<size_t>(q)], candidates[j]);
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Cc);
    const Eigen::MatrixXd R = qr.matrixR().triangularView<Eigen::Upper>();
    if (static_cast<int>(candidates.size()) < h || !(std::abs(R(h - 1, h - 1)) > 1e-10 * std::abs(R(0, 0)))) {
      throw InputError(m.file + ": interface '" + it.name + "': its set '" + it.set +
                       "' has too few unsupported dofs to carry the supported dofs of the interface node");
    }
    Eigen::MatrixXd CP(h, h);
    for (int q = 0; q < h; ++q) {
      pivot.push_back(candidates[static_cast<size_t>(qr.colsPermutation().indices()[q])]);
      is_pivot[static_cast<size_t>(pivot.back())] = true;
    }
    for (int q = 0; q < h; ++q) {
      for (int p = 0; p < h; ++p) CP(q, p) = C(held_rows[static_cast<size_t>(q)], pivot[static_cast<size_t>(p)]);
    }
    G = CP.inverse();
  }
  // C_H restricted to the non-pivot dofs (h x 3n, pivot columns zero) and its reduction.
  Eigen::MatrixXd CH_F = Eigen::MatrixXd::Zero(h, 3 * n);
  for (int q = 0; q < h; ++q) {
    for (int j = 0; j < 3 * n; ++j) {
      if (!is_pivot[static_cast<size_t>(j)]) CH_F(q, j) = C(held_rows[static_cast<size_t>(q)], j);
    }
  }
  const Eigen::MatrixXd GCH_F = h > 0 ? Eigen::MatrixXd(G * CH_F) : Eigen::MatrixXd(0, 3 * n);
  // Pivots: u_P = G (u_ref_H - C_HF u_F).
  for (int q = 0; q < h; ++q) {
    Dependent dep;
    dep.dof = set_dof(pivot[static_cast<size_t>(q)]);
    for (int a = 0; a < h; ++a) dep.terms.push_back({m.PointDof(ref, held_rows[static_cast<size_t>(a)]), G(q, a)});
    for (int f = 0; f < 3 * n; ++f) {
      if (GCH_F(q, f) != 0.0) dep.terms.push_back({set_dof(f), -GCH_F(q, f)});
    }
    deps.push_back(dep);
  }
  // Free interface dofs: u_ref_R = C_RP u_P + C_RF u_F, with u_P substituted.
  for (int r : free_rows) {
    Dependent dep;
    dep.dof = m.PointDof(ref, r);
    Eigen::RowVectorXd coef = Eigen::RowVectorXd::Zero(3 * n);
    Eigen::RowVectorXd ref_coef = Eigen::RowVectorXd::Zero(h);
    for (int f = 0; f < 3 * n; ++f) {
      if (!is_pivot[static_cast<size_t>(f)]) coef[f] = C(r, f);
    }
    for (int q = 0; q < h; ++q) {
      const double c_rp = C(r, pivot[static_cast<size_t>(q)]);
      if (c_rp == 0.0) continue;
      ref_coef += c_rp * G.row(q);
      coef -= c_rp * GCH_F.row(q);
    }
    for (int a = 0; a < h; ++a) {
      if (ref_coef[a] != 0.0) dep.terms.push_back({m.PointDof(ref, held_rows[static_cast<size_t>(a)]), ref_coef[a]});
    }
    for (int f = 0; f < 3 * n; ++f) {
      if (coef[f] != 0.0) dep.terms.push_back({set_dof(f), coef[f]});
    }
    deps.push_back(dep);
  }
}

}  // namespace

// T^T A T = S^T A S + (Y + Y^T) + D^T A_dd D with Y = D^T A_df, for T = S + D. S^T A S (the free
// block) is one pass over A; the coupling terms touch only the rows of the few dependent dofs.
// General sparse products T^T A T took 2 s for a 100k-dof solid (bench/solid_modes.sh).
SparseMatrix DofMap::Reduce(const SparseMatrix& A) const {
  const int n = n_free();
  // Two passes over A, the second writing straight into the compressed storage of the result.
  SparseMatrix free_block(n, n);
  long nnz = 0;
  for (int g = 0; g < A.outerSize(); ++g) {
    if (free_column[static_cast<size_t>(g)] < 0) continue;
    for (SparseMatrix::InnerIterator it(A, g); it; ++it) nnz += free_column[static_cast<size_t>(it.row())] >= 0 ? 1 : 0;
  }
  free_block.resizeNonZeros(nnz);
  int* outer = free_block.outerIndexPtr();
  int* inner = free_block.innerIndexPtr();
  double* values = free_block.valuePtr();
  long pos = 0;
  outer[0] = 0;
  for (int g = 0; g < A.outerSize(); ++g) {
    const int c = free_column[static_cast<size_t>(g)];
    if (c < 0) continue;
    for (SparseMatrix::InnerIterator it(A, g); it; ++it) {
      const int r = free_column[static_cast<size_t>(it.row())];
      if (r < 0) continue;
      inner[pos] = r;  // free columns are numbered in dof order: rows stay sorted
      values[pos++] = it.value();
    }
    outer[c + 1] = static_cast<int>(pos);
  }
  if (dependent_dofs.empty()) return free_block;
  const long k = static_cast<long>(dependent_dofs.size());
  std::vector<int> dependent_index(static_cast<size_t>(A.rows()), -1);
  for (long q = 0; q < k; ++q) dependent_index[static_cast<size_t>(dependent_dofs[static_cast<size_t>(q)])] = static_cast<int>(q);
  std::vector<Eigen::Triplet<double>> df, dd;  // A_df (k x n_free) and A_dd (k x k), from A's columns (A symmetric)
  for (long q = 0; q < k; ++q) {
    for (SparseMatrix::InnerIterator it(A, dependent_dofs[static_cast<size_t>(q)]); it; ++it) {
      const int c = free_column[static_cast<size_t>(it.row())];
      const int d = dependent_index[static_cast<size_t>(it.row())];
      if (c >= 0) df.emplace_back(static_cast<int>(q), c, it.value());
      if (d >= 0) dd.emplace_back(static_cast<int>(q), d, it.value());
    }
  }
  SparseMatrix A_df(k, n), A_dd(k, k);
  A_df.setFromTriplets(df.begin(), df.end());
  A_dd.setFromTriplets(dd.begin(), dd.end());
  const SparseMatrix Dt = D.transpose();
  const SparseMatrix Y = Dt * A_df;
  const SparseMatrix Yt = Y.transpose();
  const SparseMatrix A_dd_D = A_dd * D;
  const SparseMatrix Z = Dt * A_dd_D;
  return free_block + Y + Yt + Z;
}

Eigen::MatrixXd DofMap::ReduceLoads(const Eigen::Ref<const Eigen::MatrixXd>& F) const { return T.transpose() * F; }

Eigen::MatrixXd DofMap::Expand(const Eigen::Ref<const Eigen::MatrixXd>& u_free) const { return T * u_free; }

DofMap BuildDofMap(const BodyModel& m, const std::vector<Support>& supports) {
  DofMap map;
  map.n_dofs = m.n_dofs();
  std::vector<bool> held(static_cast<size_t>(map.n_dofs), false);
  for (const auto& s : supports) {
    for (int d : s.dofs) {
      const int g = m.PointDof(s.node, d);
      if (!held[static_cast<size_t>(g)]) map.support_dofs.push_back(g);
      held[static_cast<size_t>(g)] = true;
    }
  }
  std::vector<Dependent> deps;
  for (int k = 0; k < m.n_interfaces(); ++k) {
    if (m.interfaces[static_cast<size_t>(k)].coupling == Coupling::kRigid) {
      RigidCoupling(m, k, deps);
    } else {
      DistributingCoupling(m, k, held, deps);
    }
  }
  std::vector<int> dependent(static_cast<size_t>(map.n_dofs), -1);
  for (size_t q = 0; q < deps.size(); ++q) dependent[static_cast<size_t>(deps[q].dof)] = static_cast<int>(q);
  for (int g : map.support_dofs) {
    if (dependent[static_cast<size_t>(g)] < 0) continue;
    // Only rigid couplings eliminate dofs that could be supported (distributing ones choose
    // unsupported dofs), and their dependents are mesh dofs.
    const int p = g / m.dofs_per_node();
    for (const auto& it : m.interfaces) {
      for (int q : it.nodes) {
        if (q == p) {
          throw InputError(m.file + ": a support holds node " + std::to_string(m.mesh.node_ids[static_cast<size_t>(p)]) +
                           ", which the rigid coupling of interface '" + it.name + "' moves with node " +
                           std::to_string(it.id) + ": support the interface node instead");
        }
      }
    }
  }
  std::vector<int> column(static_cast<size_t>(map.n_dofs), -1), support_column(static_cast<size_t>(map.n_dofs), -1);
  int n_free = 0;
  for (int g = 0; g < map.n_dofs; ++g) {
    if (!held[static_cast<size_t>(g)] && dependent[static_cast<size_t>(g)] < 0) column[static_cast<size_t>(g)] = n_free++;
  }
  for (size_t s = 0; s < map.support_dofs.size(); ++s) support_column[static_cast<size_t>(map.support_dofs[s])] = static_cast<int>(s);
  std::vector<Eigen::Triplet<double>> t, ts;
  for (int g = 0; g < map.n_dofs; ++g) {
    if (column[static_cast<size_t>(g)] >= 0) t.emplace_back(g, column[static_cast<size_t>(g)], 1.0);
    if (support_column[static_cast<size_t>(g)] >= 0) ts.emplace_back(g, support_column[static_cast<size_t>(g)], 1.0);
  }
  for (const auto& dep : deps) {
    for (const auto& [j, c] : dep.terms) {
      if (column[static_cast<size_t>(j)] >= 0) t.emplace_back(dep.dof, column[static_cast<size_t>(j)], c);
      if (support_column[static_cast<size_t>(j)] >= 0) ts.emplace_back(dep.dof, support_column[static_cast<size_t>(j)], c);
    }
  }
  map.T.resize(map.n_dofs, n_free);
  map.T.setFromTriplets(t.begin(), t.end());
  map.free_column = column;
  std::vector<Eigen::Triplet<double>> td;
  for (size_t q = 0; q < deps.size(); ++q) {
    map.dependent_dofs.push_back(deps[q].dof);
    for (const auto& [j, c] : deps[q].terms) {
      if (column[static_cast<size_t>(j)] >= 0) td.emplace_back(static_cast<int>(q), column[static_cast<size_t>(j)], c);
    }
  }
  map.D.resize(static_cast<long>(deps.size()), n_free);
  map.D.setFromTriplets(td.begin(), td.end());
  map.T_support.resize(map.n_dofs, static_cast<long>(map.support_dofs.size()));
  map.T_support.setFromTriplets(ts.begin(), ts.end());
  return map;
}

DofMap BuildDofMap(const BodyModel& m) { return BuildDofMap(m, m.supports); }

Eigen::MatrixXd RigidBodyModes(const BodyModel& m) {
  const int n_modes = m.planar() ? 3 : 6;
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(m.n_dofs(), n_modes);
  const int n_points = m.n_nodes() + m.n_interfaces();
  for (int p = 0; p < n_points; ++p) {
    const Eigen::Vector3d x = p < m.n_nodes() ? Eigen::Vector3d(m.mesh.node_xyz_m.row(p).transpose())
                                              : m.interfaces[static_cast<size_t>(p - m.n_nodes())].xyz_m;
    const DofLayout layout = m.PointLayout(p);
    if (layout == DofLayout::kPlanarFrame) {
      R(m.PointDof(p, 0), 0) = 1.0;
      R(m.PointDof(p, 1), 1) = 1.0;
      R(m.PointDof(p, 0), 2) = -x.y();
      R(m.PointDof(p, 1), 2) = x.x();
      R(m.PointDof(p, 2), 2) = 1.0;
      continue;
    }
    for (int d = 0; d < 3; ++d) R(m.PointDof(p, d), d) = 1.0;
    const Eigen::Matrix3d u_of_theta = -Skew(x);  // theta x x
    for (int d = 0; d < 3; ++d) {
      for (int a = 0; a < 3; ++a) R(m.PointDof(p, d), 3 + a) = u_of_theta(d, a);
    }
    if (DofsPerNode(layout) == 6) {
      for (int a = 0; a < 3; ++a) R(m.PointDof(p, 3 + a), 3 + a) = 1.0;
    }
  }
  return R;
}

}  // namespace flexstress::fem
