// Scalar measures of stress tensors (docs/input-formats.md, [[points]] component): the Voigt
// components and von Mises, signed von Mises, principal, Tresca and maximum shear stresses.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "common/stress_points.h"

namespace flexstress::recover {

/// The measure of one stress (Voigt xx, yy, zz, xy, yz, zx; Pa).
double StressMeasureOf(StressMeasure m, const Eigen::Matrix<double, 6, 1>& s);

/// Histories of the points' measures (n_t x n_p) from tensor histories (n_t x 6 n_p; columns
/// 6 p + component).
Eigen::MatrixXd MeasureHistories(const Eigen::MatrixXd& tensors, const std::vector<StressPoint>& points);

}  // namespace flexstress::recover
