// CHOLMOD (SuiteSparse 5, int indices) behind RAII.
#include "fem/cholmod_solver.h"

#include <cholmod.h>

#include <algorithm>
#include <cstdint>
#include <vector>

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

// A CHOLMOD header over compressed-column arrays owned elsewhere (CHOLMOD reads them, never frees
// them): symmetric, lower triangle used (stype -1), sorted and packed; values null for a pattern.
cholmod_sparse LowerView(int n, int* outer, int* inner, double* values) {
  cholmod_sparse v{};
  v.nrow = v.ncol = static_cast<size_t>(n);
  v.nzmax = static_cast<size_t>(outer[n]);
  v.p = outer;
  v.i = inner;
  v.x = values;
  v.stype = -1;
  v.itype = CHOLMOD_INT;
  v.xtype = values ? CHOLMOD_REAL : CHOLMOD_PATTERN;
  v.dtype = CHOLMOD_DOUBLE;
  v.sorted = 1;
  v.packed = 1;
  return v;
}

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

// A fill-reducing ordering from the graph of the nodes rather than of the dofs. The dofs of a
// node have one column pattern; runs of consecutive columns with equal patterns are merged, the
// merged graph (a ninth of the edges for 3 dofs per node) is ordered by METIS and the order
// expanded back. Same fill as METIS on the full graph, a fifth of its time: 0.2 s instead of 1 s
// for a 100k-dof solid (bench/solid_modes.sh). Empty when there is little to merge.
std::vector<int> NodeGraphOrdering(const Eigen::SparseMatrix<double>& A, cholmod_common* c) {
  const int n = static_cast<int>(A.cols());
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  std::vector<int> group_of(static_cast<size_t>(n)), first;  // group of each column, first column of each group
  for (int j = 0; j < n; ++j) {
    const bool same = j > 0 && outer[j + 1] - outer[j] == outer[j] - outer[j - 1] &&
                      std::equal(inner + outer[j], inner + outer[j + 1], inner + outer[j - 1]);
    if (!same) first.push_back(j);
    group_of[static_cast<size_t>(j)] = static_cast<int>(first.size()) - 1;
  }
  const int n_groups = static_cast<int>(first.size());
  if (n < 1000 || n_groups > n / 2) return {};
  // The merged pattern: the groups of each group's first column.
  std::vector<int> g_outer(static_cast<size_t>(n_groups) + 1, 0), g_inner;
  g_inner.reserve(static_cast<size_t>(A.nonZeros() / 4));
  for (int g = 0; g < n_groups; ++g) {
    const int j = first[static_cast<size_t>(g)];
    int last = -1;
    for (int k = outer[j]; k < outer[j + 1]; ++k) {
      const int h = group_of[static_cast<size_t>(inner[k])];  // rows are sorted, so are their groups
      if (h != last) g_inner.push_back(h);
      last = h;
    }
    g_outer[static_cast<size_t>(g) + 1] = static_cast<int>(g_inner.size());
  }
  cholmod_sparse graph = LowerView(n_groups, g_outer.data(), g_inner.data(), nullptr);
  std::vector<int> group_perm(static_cast<size_t>(n_groups));
  if (!cholmod_metis(&graph, nullptr, 0, 0, group_perm.data(), c) || c->status < CHOLMOD_OK) return {};
  std::vector<int> perm;
  perm.reserve(static_cast<size_t>(n));
  for (int g : group_perm) {
    const int end = g + 1 < n_groups ? first[static_cast<size_t>(g) + 1] : n;
    for (int j = first[static_cast<size_t>(g)]; j < end; ++j) perm.push_back(j);
  }
  return perm;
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
  cholmod_sparse view = LowerView(n_, const_cast<int*>(A.outerIndexPtr()), const_cast<int*>(A.innerIndexPtr()),
                                  const_cast<double*>(A.valuePtr()));
  cholmod_common* c = &impl_->common;
  const std::uint64_t hash = PatternHash(A);
  if (!impl_->factor || hash != impl_->pattern_hash) {
    if (impl_->factor) cholmod_free_factor(&impl_->factor, c);
    std::vector<int> perm = NodeGraphOrdering(A, c);
    if (perm.empty()) {
      impl_->factor = cholmod_analyze(&view, c);  // CHOLMOD's own choice (AMD, or METIS if AMD fills much)
    } else {
      const int nmethods = c->nmethods, ordering = c->method[0].ordering;
      c->nmethods = 1;
      c->method[0].ordering = CHOLMOD_GIVEN;
      impl_->factor = cholmod_analyze_p(&view, perm.data(), nullptr, 0, c);
      c->nmethods = nmethods;
      c->method[0].ordering = ordering;
    }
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
