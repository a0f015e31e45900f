// The one matrix product of recovery, through BLAS (OpenBLAS's dgemm): influence rows times
// chunks of time coefficients. Called with views into existing matrices so that nothing is
// copied (a solid's nodal influence is the largest array recover touches).
#pragma once

#include <Eigen/Core>

namespace flexstress::recover {

using ConstMatrixRef = Eigen::Ref<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>;
using MatrixRef = Eigen::Ref<Eigen::MatrixXd, 0, Eigen::OuterStride<>>;

/// out = A X (accumulate = false) or out += A X (accumulate = true). Shapes must agree.
void Gemm(const ConstMatrixRef& A, const ConstMatrixRef& X, MatrixRef out, bool accumulate);

/// "openblas <version> <core>" of the linked BLAS, for benchmarks.
const char* BlasDescription();

}  // namespace flexstress::recover
