// cblas_dgemm on column-major Eigen views.
#include "recover/gemm.h"

#include <cblas.h>

#include <algorithm>
#include <limits>
#include <string>

#include "common/error.h"

namespace flexstress::recover {

void Gemm(const ConstMatrixRef& A, const ConstMatrixRef& X, MatrixRef out, bool accumulate) {
  if (A.cols() != X.rows() || out.rows() != A.rows() || out.cols() != X.cols()) {
    throw NumericalError("recover: matrix product with mismatched shapes (" + std::to_string(A.rows()) + "x" +
                         std::to_string(A.cols()) + " times " + std::to_string(X.rows()) + "x" + std::to_string(X.cols()) +
                         " into " + std::to_string(out.rows()) + "x" + std::to_string(out.cols()) + ")");
  }
  if (out.size() == 0) return;
  for (Eigen::Index d : {A.rows(), A.cols(), X.cols(), A.outerStride(), X.outerStride(), out.outerStride()}) {
    if (d > std::numeric_limits<int>::max()) {
      throw NumericalError("recover: a matrix dimension of " + std::to_string(d) + " exceeds what BLAS takes (2^31 - 1)");
    }
  }
  if (A.cols() == 0) {
    if (!accumulate) out.setZero();
    return;
  }
  // BLAS wants leading dimensions >= 1 even for empty views.
  cblas_dgemm(CblasColMajor, CblasNoTrans, CblasNoTrans, static_cast<int>(A.rows()), static_cast<int>(X.cols()),
              static_cast<int>(A.cols()), 1.0, A.data(), static_cast<int>(std::max<Eigen::Index>(1, A.outerStride())),
              X.data(), static_cast<int>(std::max<Eigen::Index>(1, X.outerStride())), accumulate ? 1.0 : 0.0, out.data(),
              static_cast<int>(std::max<Eigen::Index>(1, out.outerStride())));
}

const char* BlasDescription() {
  static const std::string d = std::string(openblas_get_config()) + " core " + openblas_get_corename();
  return d.c_str();
}

}  // namespace flexstress::recover
