// CHOLMOD (SuiteSparse 5, int indices) behind RAII.
#include "fem/cholmod_solver.h"

#include <cholmod.h>

#include <cstdint>

#include "common/error.h"

namespace flexstress::fem {

struct CholmodSolver::Impl {
  cholmod_common common;
  cholmod_factor* factor = nullptr;
  std::uint64_t pattern_hash = 0;  // of the analysed pattern (n, nonzeros, column pointers, rows)
  // Solve's workspaces, kept between calls of the same shape (the Lanczos iterations).
  cholmod_dense* x = nullptr;
  cholmod_dense* y = nullptr;
  cholmod_dense* e = nullptr;
  Impl() {
    cholmod_start(&common);
    common.print = 0;
    common.error_handler = nullptr;  // we check status ourselves
  }
  ~Impl() {
    if (factor) cholmod_free_factor(&factor, &common);
    for (cholmod_dense** d : {&x, &y, &e}) {
      if (*d) cholmod_free_dense(d, &common);
    }
    cholmod_finish(&common);
  }
};

namespace {

// FNV-1a over the pattern: a changed pattern (another support set) needs a new analysis.
std::uint64_t PatternHash(const Eigen::SparseMatrix<double>& A) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  mix(static_cast<std::uint64_t>(A.rows()));
  mix(static_cast<std::uint64_t>(A.nonZeros()));
  for (long k = 0; k <= A.outerSize(); ++k) mix(static_cast<std::uint64_t>(A.outerIndexPtr()[k]));
  for (long k = 0; k < A.nonZeros(); ++k) mix(static_cast<std::uint64_t>(A.innerIndexPtr()[k]));
  return h;
}

}  // namespace

CholmodSolver::CholmodSolver(std::string what) : impl_(std::make_unique<Impl>()), what_(std::move(what)) {}
CholmodSolver::~CholmodSolver() = default;

void CholmodSolver::Factorize(const Eigen::SparseMatrix<double>& A_in) {
  if (A_in.rows() != A_in.cols()) throw NumericalError(what_ + ": matrix is not square");
  n_ = static_cast<int>(A_in.rows());
  if (n_ == 0) throw NumericalError(what_ + ": no free degrees of freedom (everything is supported)");
  Eigen::SparseMatrix<double> compressed;
  if (!A_in.isCompressed()) {
    compressed = A_in;
    compressed.makeCompressed();
  }
  const Eigen::SparseMatrix<double>& A = A_in.isCompressed() ? A_in : compressed;
  // CHOLMOD reads A in place: stype -1 uses the lower triangle and ignores the upper (no copy).
  cholmod_sparse view{};
  view.nrow = view.ncol = static_cast<size_t>(n_);
  view.nzmax = static_cast<size_t>(A.nonZeros());
  view.p = const_cast<int*>(A.outerIndexPtr());
  view.i = const_cast<int*>(A.innerIndexPtr());
  view.x = const_cast<double*>(A.valuePtr());
  view.stype = -1;
  view.itype = CHOLMOD_INT;
  view.xtype = CHOLMOD_REAL;
  view.dtype = CHOLMOD_DOUBLE;
  view.sorted = 1;
  view.packed = 1;
  cholmod_common* c = &impl_->common;
  const std::uint64_t hash = PatternHash(A);
  if (!impl_->factor || hash != impl_->pattern_hash) {
    if (impl_->factor) cholmod_free_factor(&impl_->factor, c);
    impl_->factor = cholmod_analyze(&view, c);
    if (!impl_->factor || c->status < CHOLMOD_OK) {
      throw NumericalError(what_ + ": CHOLMOD analysis failed (status " + std::to_string(c->status) + ")");
    }
    impl_->pattern_hash = hash;
  }
  const int ok = cholmod_factorize(&view, impl_->factor, c);
  if (!ok || c->status == CHOLMOD_NOT_POSDEF || impl_->factor->minor < static_cast<size_t>(n_)) {
    throw NumericalError(what_ + ": matrix is not positive definite (fails at free dof " +
                         std::to_string(impl_->factor->minor) +
                         "): the body is a mechanism or a support is missing; a static analysis needs a "
                         "statically determinate or redundant support (pin + roller for a planar beam)");
  }
  if (c->status < CHOLMOD_OK) {
    throw NumericalError(what_ + ": CHOLMOD factorisation failed (status " + std::to_string(c->status) + ")");
  }
}

double CholmodSolver::factor_nonzeros() const { return impl_->common.lnz; }

Eigen::MatrixXd CholmodSolver::Solve(const Eigen::Ref<const Eigen::MatrixXd>& B) const {
  if (!impl_->factor) throw NumericalError(what_ + ": Solve before Factorize");
  if (B.rows() != n_) {
    throw NumericalError(what_ + ": right-hand side has " + std::to_string(B.rows()) + " rows, expected " +
                         std::to_string(n_));
  }
  if (B.cols() == 0) return Eigen::MatrixXd(n_, 0);
  cholmod_common* c = &impl_->common;
  // CHOLMOD reads B in place (it does not write it) and solves into workspaces it keeps.
  cholmod_dense b{};
  b.nrow = static_cast<size_t>(n_);
  b.ncol = static_cast<size_t>(B.cols());
  b.d = static_cast<size_t>(B.cols() > 1 ? B.outerStride() : n_);
  b.nzmax = b.d * b.ncol;
  b.x = const_cast<double*>(B.data());
  b.xtype = CHOLMOD_REAL;
  b.dtype = CHOLMOD_DOUBLE;
  if (!cholmod_solve2(CHOLMOD_A, impl_->factor, &b, nullptr, &impl_->x, nullptr, &impl_->y, &impl_->e, c) ||
      c->status < CHOLMOD_OK) {
    throw NumericalError(what_ + ": CHOLMOD solve failed");
  }
  Eigen::MatrixXd X = Eigen::Map<Eigen::MatrixXd>(static_cast<double*>(impl_->x->x), n_, B.cols());
  if (B.cols() > 1) {
    // A large block's workspaces are freed at once rather than held for the solver's life.
    for (cholmod_dense** d : {&impl_->x, &impl_->y, &impl_->e}) {
      if (*d) cholmod_free_dense(d, c);
    }
  }
  return X;
}

}  // namespace flexstress::fem
