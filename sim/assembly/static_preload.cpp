// Static preload of nodal beams (see the header).
#include "sim/assembly/static_preload.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "common/error.h"
#include "common/format.h"

namespace flexstress::sim {

std::string StaticPreload(const MultibodySystem& sys, double t, Eigen::VectorXd& q) {
  const MultibodyModel& model = sys.model();
  const int nq = sys.nq(), nv = sys.nv(), nr = sys.n_active_rows();
  // The preloaded beams (index, q offset, v offset) and their dynamics rows. The unknowns are
  // velocity-space increments (a spatial beam's node rotations are quaternions in q), applied
  // by Body::Displace.
  struct Beam {
    int body, qo, vo;
  };
  std::vector<Beam> beams;
  std::vector<int> rows;
  int n_eq = 0;
  std::string names;
  int n_deformation = 0;
  for (size_t b = 0; b < sys.bodies().size(); ++b) {
    const Body& body = *sys.bodies()[b];
    n_deformation += body.n_deformation();
    if (!model.bodies[b].static_preload) continue;
    names += (names.empty() ? "'" : ", '") + body.name() + "'";
    beams.push_back({static_cast<int>(b), sys.q_offset(static_cast<int>(b)), sys.v_offset(static_cast<int>(b))});
    for (int i = 0; i < body.nv(); ++i) rows.push_back(nq + sys.v_offset(static_cast<int>(b)) + i);
    n_eq += body.nv();
  }
  if (beams.empty()) return "";
  // A mechanism free to move has no static equilibrium near its pose: refuse rather than swing it.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(sys.n()), yp = Eigen::VectorXd::Zero(sys.n());
  y.head(nq) = q;
  const ConstraintEval c = sys.AllConstraints(sys.States(y), t, false);
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(c.C);
  qr.setThreshold(1e-8);
  const long free_dofs = nv - n_deformation - qr.rank();
  if (free_dofs > 0) {
    throw InputError(model.file + ": static_preload of " + names + ": the joints and drivers leave the mechanism " +
                     std::to_string(free_dofs) + " rigid-body degree(s) of freedom, so a static equilibrium would move it "
                     "rather than preload it; drive or fix the mechanism, or start undeformed");
  }
  for (int k = 0; k < nr; ++k) rows.push_back(nq + nv + nr + k);  // position constraints
  const int nu = n_eq + nr;  // coordinate increments and multipliers
  // Moves y by dx (nu): each beam's increment by its Displace, the multipliers by addition.
  auto move = [&](const Eigen::VectorXd& dx) {
    int at = 0;
    for (const Beam& bm : beams) {
      const Body& body = *sys.bodies()[static_cast<size_t>(bm.body)];
      Eigen::VectorXd qb = y.segment(bm.qo, body.nq());
      body.Displace(qb, dx.segment(at, body.nv()));
      y.segment(bm.qo, body.nq()) = qb;
      at += body.nv();
    }
    y.segment(nq + nv, nr) += dx.tail(nr);
  };
  Eigen::VectorXd r(sys.n());
  auto equations = [&]() {
    sys.Residual(t, y, yp, r);
    return Eigen::VectorXd(r(Eigen::Map<const Eigen::VectorXi>(rows.data(), static_cast<long>(rows.size()))));
  };
  // Scales of the convergence test: the weight of the beams (or their largest initial force) and
  // the mechanism's size.
  double weight = 0, size = 1e-3;
  for (size_t b = 0; b < sys.bodies().size(); ++b) {
    if (!model.bodies[b].static_preload) continue;
    weight += model.bodies[b].nodal.node_mass_kg.sum() * std::max(model.gravity_m_s2.norm(), 1.0);
  }
  for (const Beam& bm : beams) {
    const Body& body = *sys.bodies()[static_cast<size_t>(bm.body)];
    size = std::max(size, q.segment(bm.qo, body.nq()).cwiseAbs().maxCoeff());
  }
  const Eigen::VectorXd q0 = q;
  Eigen::VectorXd f = equations();
  const double force_scale = std::max(weight, f.head(n_eq).cwiseAbs().maxCoeff());
  // The elastic forces carry round-off of about 1e-16 of the axial stiffness times the element
  // length (2e-8 N on the test's steel cantilever, 6e-9 of its weight): 1e-7 of the force scale
  // is converged, or a Newton step at the round-off of the coordinates.
  double last_step = INFINITY;
  auto converged = [&](const Eigen::VectorXd& e) {
    const bool positions = e.tail(nr).cwiseAbs().maxCoeff() <= 1e-12 * size;
    return positions && (e.head(n_eq).cwiseAbs().maxCoeff() <= 1e-7 * force_scale || last_step <= 1e-14 * size);
  };
  int it = 0;
  for (; it < 40 && !converged(f); ++it) {
    // Forward differences of the equations (exact in the multipliers, which enter linearly).
    Eigen::MatrixXd J(static_cast<long>(rows.size()), nu);
    const Eigen::VectorXd y0 = y;
    for (int j = 0; j < nu; ++j) {
      // Coordinates: a step of 1e-7 of the mechanism's size (every coordinate is at most that).
      const double h = j < n_eq ? 1e-7 * size : 1e-7 * std::max(std::abs(y0[nq + nv + (j - n_eq)]), std::max(force_scale, 1.0));
      move(h * Eigen::VectorXd::Unit(nu, j));
      J.col(j) = (equations() - f) / h;
      y = y0;
    }
    // Minimum-norm step: redundant rows (a planar loop in spatial joints) make J rank-deficient.
    const Eigen::VectorXd dx = J.completeOrthogonalDecomposition().solve(-f);
    move(dx);
    last_step = dx.head(n_eq).cwiseAbs().maxCoeff();
    f = equations();
  }
  if (!converged(f) || !f.allFinite()) {
    throw InputError(model.file + ": static_preload of " + names + ": no static equilibrium found in " + std::to_string(it) +
                     " Newton steps (force residual " + FormatNumber(f.head(n_eq).cwiseAbs().maxCoeff(), "%.3g") + " N of " +
                     FormatNumber(force_scale, "%.3g") + " N): the loads at the start may buckle or collapse the beams");
  }
  q = y.head(nq);
  double moved = 0;
  for (const Beam& bm : beams) {
    const Body& body = *sys.bodies()[static_cast<size_t>(bm.body)];
    moved = std::max(moved, (q - q0).segment(bm.qo, body.nq()).cwiseAbs().maxCoeff());
  }
  return "static preload of " + names + ": " + std::to_string(it) + " Newton steps, largest node coordinate change " +
         FormatNumber(moved, "%.3g") + " (m, rad, or a quaternion component)";
}

}  // namespace flexstress::sim
