// Model adequacy: deflection, rotation, axial force, modal truncation and the dynamic part.
#include "recover/model_adequacy.h"

#include "recover/chunked_superposition.h"
#include "recover/gemm.h"

#include "common/format.h"

namespace flexstress::recover {
namespace {

double RelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  if (a.size() == 0) return 0.0;
  double worst = 0;
  for (long p = 0; p < a.cols(); ++p) {
    const double range = a.col(p).maxCoeff() - a.col(p).minCoeff();
    if (range > 0) worst = std::max(worst, (a.col(p) - b.col(p)).cwiseAbs().maxCoeff() / range);
  }
  return worst;
}

std::string Percent(double x) { return FormatNumber(100 * x, "%.3g") + " %"; }

}  // namespace

ModelAdequacy AssessModel(const InfluenceData& inf, const BodyTrajectory& body, const AxialIndicator& axial,
                          const Eigen::MatrixXd& mam, const Eigen::MatrixXd& mdm, const Eigen::MatrixXd& quasi_static) {
  ModelAdequacy a;
  a.n_modes = body.n_modes();
  a.stiffened = body.stiffened;
  a.axial_force_ratio = axial.available ? axial.ratio : 0.0;
  const int m = a.n_modes;
  if (m > 0 && inf.mode_shapes.size()) {
    // The elastic displacement of every node at every step, from the modal coordinates.
    const int nd = DofsPerNode(inf.layout), nt = TranslationalDofs(inf.layout);
    // A chunk of steps at a time: (n_dofs x n_t) would dominate the memory of a long run.
    const long n_t = body.a.rows(), n_dofs = inf.mode_shapes.rows();
    const long chunk = ChunkSteps(n_dofs, 1, n_t);
    Eigen::MatrixXd u(n_dofs, chunk);
    for (long t0 = 0; t0 < n_t; t0 += chunk) {
      const long n = std::min(chunk, n_t - t0);
      auto un = u.leftCols(n);
      Gemm(inf.mode_shapes.leftCols(m), body.a.middleRows(t0, n).transpose(), un, false);
      for (long p = 0; p < n_dofs / nd; ++p) {
        a.deflection_ratio = std::max(a.deflection_ratio, un.middleRows(p * nd, nt).colwise().norm().maxCoeff());
        if (nd > nt) a.rotation_rad = std::max(a.rotation_rad, un.middleRows(p * nd + nt, nd - nt).colwise().norm().maxCoeff());
      }
    }
    // The length a deflection is measured against: the beam's, or a solid's largest extent.
    const double L = inf.is_solid() ? (inf.solid.mesh.node_xyz_m.colwise().maxCoeff() - inf.solid.mesh.node_xyz_m.colwise().minCoeff()).norm()
                     : inf.elements.length_m.size() ? inf.elements.length_m.sum()
                                                     : 0.0;
    a.deflection_ratio = L > 0 ? a.deflection_ratio / L : 0.0;
  }
  if (m > 0) a.truncation = RelativeDifference(mam, mdm);
  a.dynamic_part = RelativeDifference(mam, quasi_static);
  if (a.rotation_rad > kSmallRotation_rad) {
    a.recommended = "nodal beam";
    a.reason = "the elastic rotation (" + FormatNumber(a.rotation_rad, "%.3g") + " rad, deflection " +
               Percent(a.deflection_ratio) + " of the length) leaves the small-deformation range of a modal body (" +
               FormatNumber(kSmallRotation_rad, "%.2g") + " rad: the terms it leaves out reach 1 %)";
  } else if (a.axial_force_ratio > kAxialForceLimit) {
    a.recommended = "stiffened modal";
    a.reason = "the axial force reaches " + Percent(a.axial_force_ratio) + " of the Euler load" +
               (a.stiffened ? " and the body is stiffened" : ": set stiffening = \"on\" (or \"auto\")");
  } else if (a.dynamic_part < kDynamicPartLimit) {
    a.recommended = "rigid";
    a.reason = "the elastic dynamics adds " + Percent(a.dynamic_part) + " of the range to the quasi-static stress (QSR)";
  } else {
    a.recommended = "modal";
    a.reason = "MAM with " + std::to_string(m) + " modes; the elastic dynamics is " + Percent(a.dynamic_part) +
               " of the range and MDM differs by " + Percent(a.truncation) + " (the static part of the truncated modes)";
  }
  return a;
}

void AddAdequacySummary(const std::string& body, const ModelAdequacy& a, SummaryRecord& r) {
  const std::string k = "adequacy." + body + ".";
  r.emplace_back(k + "recommended", a.recommended);
  r.emplace_back(k + "axial_force_ratio", FormatNumber(a.axial_force_ratio, "%.4g"));
  r.emplace_back(k + "deflection_ratio", FormatNumber(a.deflection_ratio, "%.4g"));
  r.emplace_back(k + "rotation_rad", FormatNumber(a.rotation_rad, "%.4g"));
  r.emplace_back(k + "truncation", FormatNumber(a.truncation, "%.4g"));
  r.emplace_back(k + "dynamic_part", FormatNumber(a.dynamic_part, "%.4g"));
}

}  // namespace flexstress::recover
