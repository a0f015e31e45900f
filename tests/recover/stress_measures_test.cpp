// Scalar stress measures against closed forms: uniaxial tension, pure shear, hydrostatic
// pressure and a rotated uniaxial state. Tolerance 1e-8 of the stress: the closed-form 3x3
// eigensolver (Eigen's computeDirect, fast enough for every point and step) is accurate to about
// 4e-9 relative, far below anything a fatigue assessment resolves.
#include "recover/stress_measures.h"

#include <cmath>

#include <gtest/gtest.h>

namespace flexstress::recover {
namespace {

using Voigt = Eigen::Matrix<double, 6, 1>;  // xx, yy, zz, xy, yz, zx

double Of(StressMeasure m, const Voigt& s) { return StressMeasureOf(m, s); }

TEST(StressMeasures, ClosedForms) {
  const double tol = 1.0;  // Pa, 1e-8 of the 100 MPa stresses
  Voigt uniaxial;
  uniaxial << 0, -100e6, 0, 0, 0, 0;  // compression along y
  EXPECT_NEAR(Of(StressMeasure::kSyy, uniaxial), -100e6, 0);
  EXPECT_NEAR(Of(StressMeasure::kVonMises, uniaxial), 100e6, tol);
  EXPECT_NEAR(Of(StressMeasure::kSignedVonMises, uniaxial), -100e6, tol);
  EXPECT_NEAR(Of(StressMeasure::kMaxPrincipal, uniaxial), 0, tol);
  EXPECT_NEAR(Of(StressMeasure::kMinPrincipal, uniaxial), -100e6, tol);
  EXPECT_NEAR(Of(StressMeasure::kTresca, uniaxial), 100e6, tol);
  EXPECT_NEAR(Of(StressMeasure::kMaxShear, uniaxial), 50e6, tol);

  const double tau = 40e6;
  Voigt shear;
  shear << 0, 0, 0, 0, tau, 0;  // pure shear in the yz plane: principal +-tau
  EXPECT_NEAR(Of(StressMeasure::kVonMises, shear), std::sqrt(3.0) * tau, tol);
  EXPECT_NEAR(Of(StressMeasure::kMaxPrincipal, shear), tau, tol);
  EXPECT_NEAR(Of(StressMeasure::kMinPrincipal, shear), -tau, tol);
  EXPECT_NEAR(Of(StressMeasure::kTresca, shear), 2 * tau, tol);
  EXPECT_NEAR(Of(StressMeasure::kMaxShear, shear), tau, tol);

  Voigt pressure;
  pressure << -5e6, -5e6, -5e6, 0, 0, 0;
  EXPECT_NEAR(Of(StressMeasure::kVonMises, pressure), 0, tol);
  EXPECT_NEAR(Of(StressMeasure::kTresca, pressure), 0, tol);

  // 100 MPa tension along (1, 1, 0)/sqrt(2): sigma = 100 n n^T.
  Voigt rotated;
  rotated << 50e6, 50e6, 0, 50e6, 0, 0;
  EXPECT_NEAR(Of(StressMeasure::kMaxPrincipal, rotated), 100e6, tol);
  EXPECT_NEAR(Of(StressMeasure::kVonMises, rotated), 100e6, tol);
  EXPECT_NEAR(Of(StressMeasure::kSignedVonMises, rotated), 100e6, tol);
  EXPECT_NEAR(Of(StressMeasure::kTresca, rotated), 100e6, tol);
}

}  // namespace
}  // namespace flexstress::recover
