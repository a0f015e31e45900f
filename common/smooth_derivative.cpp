// Time derivatives of sampled signals by local least-squares quintics (non-uniform grids).
#include "common/smooth_derivative.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/QR>

#include "common/error.h"
#include "common/format.h"

namespace flexstress {
namespace {

constexpr long kWindow = 7;  // samples per local fit
constexpr long kDegree = 5;  // degree of the local polynomial

void CheckInput(const Eigen::VectorXd& t, const Eigen::MatrixXd& values) {
  const long n = t.size();
  if (values.rows() != n) {
    throw InputError("time derivative: expected " + std::to_string(n) + " rows (one per time step), got " +
                     std::to_string(values.rows()));
  }
  if (n < 3) {
    throw InputError("time derivative: needs at least 3 time steps (a fit exact for quadratics), got " +
                     std::to_string(n));
  }
  for (long k = 0; k < n; ++k) {
    if (!std::isfinite(t[k])) throw InputError("time derivative: time at step " + std::to_string(k) + " is not finite");
    if (k > 0 && !(t[k] > t[k - 1])) {
      throw InputError("time derivative: time_s must increase strictly, but step " + std::to_string(k) + " (t = " +
                       FormatNumber(t[k], "%.17g") + " s) is not after step " + std::to_string(k - 1) + " (t = " +
                       FormatNumber(t[k - 1], "%.17g") + " s)");
    }
  }
  for (long c = 0; c < values.cols(); ++c) {
    for (long k = 0; k < n; ++k) {
      if (!std::isfinite(values(k, c))) {
        throw InputError("time derivative: value at step " + std::to_string(k) + ", column " + std::to_string(c) +
                         " is not finite");
      }
    }
  }
}

// order 1 or 2: the derivative of that order of the local fit at each sample.
Eigen::MatrixXd LocalFitDerivative(const Eigen::VectorXd& t, const Eigen::MatrixXd& values, int order) {
  CheckInput(t, values);
  const long n = t.size();
  const long w = std::min(kWindow, n);
  const long p = std::min(kDegree, w - 1);
  Eigen::MatrixXd out(n, values.cols());
  Eigen::MatrixXd vandermonde(w, p + 1);
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(w, w);
  for (long k = 0; k < n; ++k) {
    const long lo = std::clamp(k - kWindow / 2, 0L, n - w);
    // Scaled abscissae u = (t - t_k) / mean step keep the Vandermonde matrix well conditioned
    // whatever the time unit and step.
    const double scale = (t[lo + w - 1] - t[lo]) / static_cast<double>(w - 1);
    for (long j = 0; j < w; ++j) {
      const double u = (t[lo + j] - t[k]) / scale;
      double power = 1.0;
      for (long q = 0; q <= p; ++q, power *= u) vandermonde(j, q) = power;
    }
    // Rows of the pseudo-inverse map the window's samples to the polynomial's coefficients.
    const Eigen::MatrixXd pinv = vandermonde.colPivHouseholderQr().solve(identity);  // (p+1 x w)
    const Eigen::RowVectorXd weights =
        order == 1 ? Eigen::RowVectorXd(pinv.row(1) / scale) : Eigen::RowVectorXd(2.0 * pinv.row(2) / (scale * scale));
    out.row(k) = weights * values.middleRows(lo, w);
  }
  return out;
}

}  // namespace

Eigen::MatrixXd DerivativeInTime(const Eigen::VectorXd& time_s, const Eigen::MatrixXd& values) {
  return LocalFitDerivative(time_s, values, 1);
}

double DerivativeErrorBound(int order, double samples_per_period) {
  constexpr double kPi = 3.14159265358979323846;
  const double x = 2.0 * kPi / samples_per_period;
  return order == 1 ? std::pow(x, 5) : 2.0 * std::pow(x, 4);
}

Eigen::MatrixXd SecondDerivativeInTime(const Eigen::VectorXd& time_s, const Eigen::MatrixXd& values) {
  return LocalFitDerivative(time_s, values, 2);
}

}  // namespace flexstress
