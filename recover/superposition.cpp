// Superposition: stress = (G S) L(t) with the damping term of METHOD.md §5, and MDM = (G s) a(t).
#include "recover/superposition.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Cholesky>

#include "common/error.h"
#include "common/load_case.h"
#include "recover/chunked_superposition.h"

namespace flexstress::recover {

void CheckCompatible(const BodyTrajectory& body, const std::string& trajectory_file, const InfluenceData& inf,
                     const std::string& influence_file) {
  if (body.nodal_beam()) {
    throw InputError(trajectory_file + ": body '" + body.name + "' is a nodal beam: its stresses come from its own node "
                     "states (method nodal), not from " + influence_file);
  }
  const int m = body.n_modes();
  if (m > 0 && body.fingerprint != inf.fingerprint) {
    throw InputError("fingerprint mismatch for body '" + body.name + "': " + trajectory_file + " was simulated with modal basis " +
                     body.fingerprint + " but " + influence_file + " was computed from " + inf.fingerprint +
                     " (rerun the stage that used the old modes file)");
  }
  if (m > inf.n_modes()) {
    throw InputError(trajectory_file + ": body '" + body.name + "' uses " + std::to_string(m) + " modes but " +
                     influence_file + " has influence cases for only " + std::to_string(inf.n_modes()));
  }
  // Every force the trajectory applies must have load cases, or it would be dropped silently.
  for (const auto& a : body.attachments) {
    bool has_force = false, has_moment = false;
    for (const auto& c : inf.cases) {
      has_force = has_force || (c.kind == CaseKind::kNodalForce && c.node_id == a.node_id);
      has_moment = has_moment || (c.kind == CaseKind::kNodalMoment && c.node_id == a.node_id);
    }
    if (!has_force && a.force_N.cwiseAbs().maxCoeff() > 0) {
      throw InputError(trajectory_file + ": body '" + body.name + "' attachment '" + a.name + "' applies a force at node " +
                       std::to_string(a.node_id) + ", but " + influence_file +
                       " has no load cases there (add the node to [influence] load_nodes)");
    }
    if (!has_moment && a.moment_Nm.cwiseAbs().maxCoeff() > 0) {
      throw InputError(trajectory_file + ": body '" + body.name + "' attachment '" + a.name + "' applies a moment at node " +
                       std::to_string(a.node_id) + ", but " + influence_file +
                       " has no moment cases there (set [influence] moments = true)");
    }
  }
  // A reduced case set drops terms: the trajectory must not use them.
  auto require_zero = [&](const Eigen::MatrixXd& v, int col, const char* what, double scale) {
    Eigen::Index t = 0;
    const double worst = v.col(col).cwiseAbs().maxCoeff(&t);
    if (worst > 1e-9 * std::max(scale, 1.0)) {
      std::ostringstream out;
      out << trajectory_file << ": body '" << body.name << "': " << what << " reaches " << worst << " (step " << t
          << "), but " << influence_file << " holds the '" << CaseSetName(inf.case_set)
          << "' case set, which has no such term (use case_set = 'general' or 'planar')";
      throw InputError(out.str());
    }
  };
  const double w_scale = body.w.cwiseAbs().maxCoeff(), a_scale = (body.rdd - body.g).cwiseAbs().maxCoeff();
  const Eigen::MatrixXd rdd_g = body.rdd - body.g;
  if (inf.case_set == CaseSet::kPlanar) {
    require_zero(body.w, 0, "w_x", w_scale);
    require_zero(body.w, 1, "w_y", w_scale);
    require_zero(body.wd, 0, "wd_x", w_scale * w_scale);
    require_zero(body.wd, 1, "wd_y", w_scale * w_scale);
    require_zero(rdd_g, 2, "rdd_z - g_z", a_scale);
  } else if (inf.case_set == CaseSet::kFixed) {
    for (int k = 0; k < 3; ++k) {
      require_zero(body.w, k, "w", 1.0);
      require_zero(body.wd, k, "wd", 1.0);
      require_zero(body.rdd, k, "rdd", 1.0);
    }
    bool gravity_cases = false;
    for (const auto& c : inf.cases) gravity_cases = gravity_cases || c.kind == CaseKind::kRigid;
    if (!gravity_cases) {
      for (int k = 0; k < 3; ++k) require_zero(body.g, k, "gravity g", 1.0);
    }
  }
  for (int i = 0; i < m; ++i) {
    const double w = body.omega_rad_s[i];
    if (w != 0.0 && std::abs(w - inf.omega_rad_s[i]) > 1e-9 * inf.omega_rad_s[i]) {
      std::ostringstream out;
      out << trajectory_file << ": body '" << body.name << "' mode " << i + 1 << " has omega = " << w
          << " rad/s, but " << influence_file << " has " << inf.omega_rad_s[i];
      throw InputError(out.str());
    }
  }
}

Eigen::MatrixXd StiffenedMam(const InfluenceData& inf, const std::string& influence_file, const BodyTrajectory& body,
                             const Eigen::MatrixXd& G, const Eigen::VectorXd& time_s) {
  const StiffenedRecovery& s = inf.stiffened;
  if (s.empty()) {
    throw InputError(influence_file + ": body '" + inf.body + "' has no stiffened recovery data (no load case of its "
                     "body model carries axial force, or the file was written before it existed): method mam_kg needs it");
  }
  const int m = body.n_modes();
  const Eigen::MatrixXd L = CaseCoefficients(inf.cases, body);  // (n_cases x n_t)
  const Eigen::MatrixXd S = G * s.resultants;                    // (n_p x n_V)
  const Eigen::VectorXd zeta_w = m > 0 ? Eigen::VectorXd(2.0 * body.damping_ratio.array() * inf.omega_rad_s.head(m).array())
                                       : Eigen::VectorXd();
  Eigen::MatrixXd out(L.cols(), G.rows());
  Eigen::MatrixXd A(s.size(), s.size());
  Eigen::LLT<Eigen::MatrixXd> llt(s.size());
  for (long t = 0; t < L.cols(); ++t) {
    A = s.K;
    for (size_t j = 0; j < s.axial_cases.size(); ++j) A += L(s.axial_cases[j], t) * s.Ks[j];
    Eigen::VectorXd b = s.F * L.col(t);
    // The modal damping force as a quasi-static load (METHOD.md §5), -M Phi 2 zeta w ad.
    if (m > 0) b -= s.D.leftCols(m) * zeta_w.cwiseProduct(body.ad.row(t).transpose());
    llt.compute(A);
    if (llt.info() != Eigen::Success) {
      std::ostringstream msg;
      msg << influence_file << ": body '" << inf.body << "': at t = " << time_s[t]
          << " s the stiffened stiffness K + K_sigma is not positive definite: the axial force buckles the body on its "
             "static supports (a compression beyond the Euler load); the quasi-static recovery has no solution there";
      throw NumericalError(msg.str());
    }
    out.row(t) = (S * llt.solve(b)).transpose();
  }
  return out;
}

BodyStress Superpose(const InfluenceData& inf, const BodyTrajectory& body, const Eigen::MatrixXd& G) {
  return Superpose(inf, body, PointInfluence{G * inf.case_resultants, G * inf.modal_resultants});
}

BodyStress Superpose(const InfluenceData& inf, const BodyTrajectory& body, const PointInfluence& p, long chunk_steps) {
  const long n_t = body.rdd.rows(), rows = p.cases.rows();
  BodyStress out;
  out.mam_Pa.resize(n_t, rows);
  out.mdm_Pa.resize(n_t, rows);
  out.static_Pa.resize(n_t, rows);
  out.residual_per_step.resize(n_t);
  Eigen::VectorXd applied(n_t);
  ChunkedSuperposition chunks(inf, body);
  const long chunk = chunk_steps > 0 ? std::min(chunk_steps, std::max<long>(n_t, 1)) : ChunkSteps(rows, 3, n_t);
  Eigen::MatrixXd block(rows, chunk);  // (rows x steps): reused for each product, then transposed out
  for (long t0 = 0; t0 < n_t; t0 += chunk) {
    const long n = std::min(chunk, n_t - t0);
    chunks.Load(t0, n);
    auto b = block.leftCols(n);
    chunks.Mam(p.cases, p.modes, b);
    out.mam_Pa.middleRows(t0, n) = b.transpose();
    chunks.Mdm(p.modes, b);
    out.mdm_Pa.middleRows(t0, n) = b.transpose();
    chunks.QuasiStatic(p.cases, b);
    out.static_Pa.middleRows(t0, n) = b.transpose();
    chunks.Equilibrium(out.residual_per_step.segment(t0, n), applied.segment(t0, n));
  }
  // Residual against the run's largest applied load: a quiet instant must not look unbalanced.
  const double applied_max = n_t > 0 ? applied.maxCoeff() : 0.0;
  if (applied_max > 0) {
    out.residual_per_step /= applied_max;
  } else {
    out.residual_per_step.setZero();
  }
  out.equilibrium_residual = n_t > 0 ? out.residual_per_step.maxCoeff() : 0.0;
  return out;
}

}  // namespace flexstress::recover
