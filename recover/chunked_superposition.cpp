// Chunked superposition.
#include "recover/chunked_superposition.h"

#include <algorithm>

#include "common/load_case.h"

namespace flexstress::recover {

long ChunkSteps(long rows, int products, long n_steps) {
  const double bytes_per_step = 8.0 * static_cast<double>(std::max<long>(rows, 1)) * std::max(products, 1);
  const long by_budget = static_cast<long>(kChunkBudgetMiB * 1024 * 1024 / bytes_per_step);
  // At most kMaxChunkSteps: the chunk's coefficients (cases + modes per step) must stay small too,
  // and dgemm is as fast on 4096 columns as on a million.
  return std::max<long>(1, std::min({n_steps, kMaxChunkSteps, std::max<long>(16, by_budget)}));
}

ChunkedSuperposition::ChunkedSuperposition(const InfluenceData& inf, const BodyTrajectory& body)
    : inf_(inf), body_(body), n_steps_(body.rdd.rows()), m_(body.n_modes()) {
  damping_per_ad_ = m_ > 0 ? Eigen::VectorXd(2.0 * body.damping_ratio.array() / inf.omega_rad_s.head(m_).array())
                           : Eigen::VectorXd();
}

void ChunkedSuperposition::Load(long first, long n) {
  first_ = first;
  CaseCoefficients(inf_.cases, body_, first, n, L_);
  L_static_ = L_;
  for (size_t c = 0; c < inf_.cases.size(); ++c) {
    const CaseKind k = inf_.cases[c].kind;
    if (k != CaseKind::kRigid && k != CaseKind::kNodalForce && k != CaseKind::kNodalMoment) {
      L_static_.row(static_cast<long>(c)).setZero();
    }
  }
  a_ = body_.a.middleRows(first, n).transpose();
  damping_ = -(damping_per_ad_.asDiagonal() * body_.ad.middleRows(first, n).transpose());
}

void ChunkedSuperposition::Mam(const ConstMatrixRef& case_rows, const ConstMatrixRef& mode_rows, MatrixRef out) const {
  Gemm(case_rows, L_, out, false);
  if (m_ > 0) Gemm(mode_rows.leftCols(m_), damping_, out, true);
}

void ChunkedSuperposition::Mdm(const ConstMatrixRef& mode_rows, MatrixRef out) const {
  if (m_ == 0) {
    out.setZero();
    return;
  }
  Gemm(mode_rows.leftCols(m_), a_, out, false);
}

void ChunkedSuperposition::QuasiStatic(const ConstMatrixRef& case_rows, MatrixRef out) const {
  Gemm(case_rows, L_static_, out, false);
}

void ChunkedSuperposition::Equilibrium(Eigen::Ref<Eigen::VectorXd> max_reaction,
                                       Eigen::Ref<Eigen::VectorXd> max_applied) const {
  const long n = L_.cols();
  max_reaction.setZero();
  max_applied.setZero();
  if (inf_.case_reactions.rows() > 0) {
    const Eigen::MatrixXd R = inf_.case_reactions * L_;
    max_reaction = R.cwiseAbs().colwise().maxCoeff().transpose();
  }
  Eigen::MatrixXd inertia_net = Eigen::MatrixXd::Zero(3, n);
  for (size_t c = 0; c < inf_.cases.size(); ++c) {
    const auto kind = inf_.cases[c].kind;
    const long ci = static_cast<long>(c);
    if (kind == CaseKind::kNodalForce || kind == CaseKind::kNodalMoment) {
      max_applied = max_applied.cwiseMax(L_.row(ci).cwiseAbs().transpose());
    } else {
      inertia_net += inf_.case_net_force.col(ci) * L_.row(ci);
    }
  }
  max_applied = max_applied.cwiseMax(inertia_net.colwise().norm().transpose());
}

}  // namespace flexstress::recover
