// Stress measures. The principal stresses come from the closed-form symmetric 3x3 eigensolver.
#include "recover/stress_measures.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace flexstress::recover {

double StressMeasureOf(StressMeasure m, const Eigen::Matrix<double, 6, 1>& s) {
  if (static_cast<int>(m) < 6) return s[static_cast<int>(m)];
  const double vm = std::sqrt(0.5 * ((s[0] - s[1]) * (s[0] - s[1]) + (s[1] - s[2]) * (s[1] - s[2]) + (s[2] - s[0]) * (s[2] - s[0])) +
                              3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
  if (m == StressMeasure::kVonMises) return vm;
  Eigen::Matrix3d T;
  T << s[0], s[3], s[5], s[3], s[1], s[4], s[5], s[4], s[2];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(T, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eig.eigenvalues();  // ascending
  switch (m) {
    case StressMeasure::kMaxPrincipal: return p[2];
    case StressMeasure::kMinPrincipal: return p[0];
    case StressMeasure::kTresca: return p[2] - p[0];
    case StressMeasure::kMaxShear: return 0.5 * (p[2] - p[0]);
    case StressMeasure::kSignedVonMises: return std::abs(p[2]) >= std::abs(p[0]) ? vm : -vm;
    default: return vm;
  }
}

Eigen::MatrixXd MeasureHistories(const Eigen::MatrixXd& tensors, const std::vector<StressPoint>& points) {
  Eigen::MatrixXd out(tensors.rows(), static_cast<long>(points.size()));
  for (size_t k = 0; k < points.size(); ++k) {
    const long c = 6 * static_cast<long>(k);
    for (long t = 0; t < tensors.rows(); ++t) {
      out(t, static_cast<long>(k)) = StressMeasureOf(points[k].measure, tensors.block<1, 6>(t, c).transpose());
    }
  }
  return out;
}

}  // namespace flexstress::recover
