// The generalised-alpha integrator (see the header for the scheme).
#include "sim/run/generalized_alpha.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "common/error.h"
#include "common/format.h"
#include "sim/run/power_of_two.h"

namespace flexstress::sim {

struct GeneralizedAlphaIntegrator::Impl {
  int n = 0, ns = 0;
  IdaIntegrator::Residual residual;
  IdaIntegrator::Jacobian jacobian;
  EndRows end_rows;
  GeneralizedAlphaSettings settings;
  std::string what;
  double alpha_m = 0, alpha_f = 0, gamma = 0;

  double t = 0;
  Eigen::VectorXd y, yp;  // the last step's state and the scheme's derivative (zero beyond ns)
  IdaStats stats;

  // The iteration matrix at the step it was formed for, equilibrated (powers of 2) and factored.
  Eigen::MatrixXd J;
  Eigen::VectorXd row_scale, column_scale;
  bool sparse = false, factored = false;
  double factored_h = 0;
  Eigen::PartialPivLU<Eigen::MatrixXd> dense_lu;
  Eigen::SparseMatrix<double> scaled_sparse;
  Eigen::SparseLU<Eigen::SparseMatrix<double>, Eigen::COLAMDOrdering<int>> sparse_lu;
  bool analysed = false;
  Eigen::VectorXd yp_previous;
  double h_previous = 0;
  bool have_previous = false;

  // Work vectors, kept for the run.
  Eigen::VectorXd z, z_predicted, yp_next, y_alpha, yp_alpha, r, r_end, delta;

  // z -> y'_{n+1} and the alpha-point state.
  void Stage(double h) {
    const auto y0 = y.head(ns);
    const auto yp0 = yp.head(ns);
    yp_next = yp;
    yp_next.head(ns) = (z.head(ns) - y0 - h * (1 - gamma) * yp0) / (gamma * h);
    y_alpha = z;
    y_alpha.head(ns) = y0 + alpha_f * (z.head(ns) - y0);
    yp_alpha = yp_next;
    yp_alpha.head(ns) = yp0 + alpha_m * (yp_next.head(ns) - yp0);
  }

  // z -> the step's residual (rows [0, ns) at the alpha point, the rest at the step's end).
  bool Residual(double h) {
    Stage(h);
    residual(t + alpha_f * h, y_alpha, yp_alpha, r);
    ++stats.residual_evals;
    if (ns < n) {
      if (end_rows) {
        end_rows(t + h, z, r.tail(n - ns));  // the constraints only: no forces (not counted)
      } else {
        residual(t + h, z, yp_next, r_end);
        ++stats.residual_evals;
        r.tail(n - ns) = r_end.tail(n - ns);
      }
    }
    return r.allFinite();
  }

  // The iteration matrix dR/dz at the current z (after Residual set the alpha-point state).
  bool Factor(double h) {
    factored = false;  // the scales and the LU are overwritten below, valid only on success
    const double cj = alpha_m / (alpha_f * gamma * h);
    jacobian(t + alpha_f * h, cj, y_alpha, yp_alpha, J);
    ++stats.jacobian_evals;
    // Rows [0, ns) see z's first ns entries through y_alpha (factor alpha_f) and y'_alpha
    // (alpha_m / (gamma h) = alpha_f cj); the multipliers enter as z itself. The constraint rows
    // are taken at the alpha point too, a difference of O(h) that Newton's iteration absorbs.
    J.topLeftCorner(ns, ns) *= alpha_f;
    if (!J.allFinite()) return false;
    for (int i = 0; i < n; ++i) {
      const double largest = J.row(i).cwiseAbs().maxCoeff();
      if (!(largest > 0)) return false;
      row_scale[i] = InversePowerOfTwo(largest);
    }
    for (int j = 0; j < n; ++j) {
      const double largest = (row_scale.cwiseProduct(J.col(j).cwiseAbs())).maxCoeff();
      if (!(largest > 0)) return false;
      column_scale[j] = InversePowerOfTwo(largest);
    }
    if (sparse) {
      for (int c = 0; c < n; ++c) {
        for (Eigen::SparseMatrix<double>::InnerIterator it(scaled_sparse, c); it; ++it) {
          it.valueRef() = row_scale[it.row()] * J(it.row(), c) * column_scale[c];
        }
      }
      if (!analysed) {
        sparse_lu.analyzePattern(scaled_sparse);
        analysed = true;
      }
      sparse_lu.factorize(scaled_sparse);
      if (sparse_lu.info() != Eigen::Success) return false;
    } else {
      dense_lu.compute(row_scale.asDiagonal() * J * column_scale.asDiagonal());
      if (!(dense_lu.matrixLU().diagonal().array() != 0).all()) return false;
    }
    factored = true;
    factored_h = h;
    return true;
  }

  void Solve() {
    const Eigen::VectorXd b = -row_scale.cwiseProduct(r);
    const Eigen::VectorXd x = sparse ? Eigen::VectorXd(sparse_lu.solve(b)) : Eigen::VectorXd(dense_lu.solve(b));
    delta = column_scale.cwiseProduct(x);
  }

  double Norm(const Eigen::VectorXd& v, const Eigen::VectorXd& at) const {
    const Eigen::ArrayXd w = settings.rtol * at.array().abs() + settings.atol.array();
    return std::sqrt((v.array() / w).square().mean());
  }

  // Newton's iteration from the predictor; false when it does not converge. `formed` tells
  // whether it formed a new matrix (then a retry with a fresh one would repeat it).
  bool Newton(double h, bool fresh, bool& formed) {
    formed = false;
    z = z_predicted;
    if (!Residual(h)) return false;
    if (fresh || !factored || std::abs(factored_h - h) > 1e-9 * h) {
      formed = true;
      if (!Factor(h)) return false;
    }
    double previous = 0;
    for (int it = 0; it < settings.max_newton_iterations; ++it) {
      Solve();
      z += delta;
      const double norm = Norm(delta, z);
      if (!std::isfinite(norm)) return false;
      // Converged when the correction, or the one still to come at the observed rate, is small.
      const double rate = it > 0 ? norm / previous : 0.0;
      if (it > 0 && rate > 0.9) return false;
      if (norm <= settings.newton_tolerance || (it > 0 && rate / (1 - rate) * norm <= settings.newton_tolerance)) {
        Stage(h);  // y'_{n+1} of the converged z
        // A slow iteration means the matrix has aged: form a new one at the next step. (The
        // nodal four-bar: a fresh matrix converges in 2 iterations, one a step old in 5 to 7, as
        // the stiff elements rotate. Refreshing after 4 or more iterations was the cheapest on
        // it and on the 8-mode modal four-bar; after 3 or more cost the 8-mode one 1.4 to 1.9
        // times as much, refreshing every step the nodal one 1.5 times.)
        if (it >= 3) factored = false;
        return true;
      }
      previous = norm;
      if (!Residual(h)) return false;
    }
    return false;
  }

  // One step of h from (t, y, yp); on success the state moves to t + h.
  bool Step(double h) {
    // Predictor: y' extrapolated linearly from the last two steps (second order; the constant y'
    // of the first step after a start is first order), which saves Newton iterations.
    // With r = h / h_previous: y'_{n+1} ~ y'_n + r (y'_n - y'_{n-1}).
    z_predicted = y;
    if (have_previous) {
      const double r = h / h_previous;
      z_predicted.head(ns) += h * ((1 + gamma * r) * yp.head(ns) - gamma * r * yp_previous.head(ns));
    } else {
      z_predicted.head(ns) += h * yp.head(ns);
    }
    bool formed = false;
    bool ok = Newton(h, false, formed);
    if (!ok) {
      ++stats.nonlinear_failures;
      if (formed) return false;  // the matrix was fresh already: halve instead
      ok = Newton(h, true, formed);  // a fresh matrix at the predictor
      if (!ok) ++stats.nonlinear_failures;
    }
    if (!ok) return false;
    y = z;
    yp_previous = yp;
    h_previous = h;
    have_previous = true;
    yp.head(ns) = yp_next.head(ns);
    t += h;
    ++stats.steps;
    return true;
  }

  // A step of h, or two of h / 2 (recursively) when Newton fails.
  void StepOrHalve(double h, int depth) {
    if (Step(h)) return;
    if (depth >= settings.max_halvings) {
      throw NumericalError(what + ": the generalised-alpha step failed at t = " + FormatNumber(t, "%.9g") +
                           " s: Newton's iteration does not converge even at step " + FormatNumber(h, "%.3g") +
                           " s (the step_s given was " + FormatNumber(settings.step_s, "%.3g") +
                           " s); the scene is near a singular position or the step is far too large");
    }
    StepOrHalve(h / 2, depth + 1);
    StepOrHalve(h / 2, depth + 1);
  }
};

GeneralizedAlphaIntegrator::GeneralizedAlphaIntegrator(int n, int n_state, IdaIntegrator::Residual residual,
                                                       IdaIntegrator::Jacobian jacobian, EndRows end_rows,
                                                       const GeneralizedAlphaSettings& settings, std::string what)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (!(settings.rho_inf >= 0 && settings.rho_inf <= 1)) {
    throw InputError(what + ": rho_inf = " + FormatNumber(settings.rho_inf) + " is outside [0, 1]");
  }
  if (!(settings.step_s > 0)) throw InputError(what + ": the generalised-alpha step must be positive");
  if (settings.atol.size() != n) throw InputError(what + ": generalised-alpha needs an absolute tolerance per unknown");
  m.n = n;
  m.ns = n_state;
  m.residual = std::move(residual);
  m.jacobian = std::move(jacobian);
  m.end_rows = std::move(end_rows);
  m.settings = settings;
  m.what = std::move(what);
  const double rho = settings.rho_inf;
  m.alpha_m = (3 - rho) / (2 * (1 + rho));
  m.alpha_f = 1 / (1 + rho);
  m.gamma = 0.5 + m.alpha_m - m.alpha_f;
  m.J = Eigen::MatrixXd::Zero(n, n);
  m.row_scale = Eigen::VectorXd::Ones(n);
  m.column_scale = Eigen::VectorXd::Ones(n);
  m.r = m.r_end = Eigen::VectorXd::Zero(n);
  m.sparse = !settings.sparse_column_starts.empty();
  if (m.sparse) {
    std::vector<Eigen::Triplet<double>> entries;
    entries.reserve(settings.sparse_rows.size());
    for (int c = 0; c < n; ++c) {
      for (long k = settings.sparse_column_starts[static_cast<size_t>(c)];
           k < settings.sparse_column_starts[static_cast<size_t>(c) + 1]; ++k) {
        entries.emplace_back(static_cast<int>(settings.sparse_rows[static_cast<size_t>(k)]), c, 1.0);
      }
    }
    m.scaled_sparse.resize(n, n);
    m.scaled_sparse.setFromTriplets(entries.begin(), entries.end());
    m.scaled_sparse.makeCompressed();
  }
}

GeneralizedAlphaIntegrator::~GeneralizedAlphaIntegrator() = default;

void GeneralizedAlphaIntegrator::Start(double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0) {
  Impl& m = *impl_;
  m.t = t0;
  m.y = y0;
  m.yp = Eigen::VectorXd::Zero(m.n);
  m.yp.head(m.ns) = yp0.head(m.ns);
  m.factored = false;
  m.have_previous = false;
}

void GeneralizedAlphaIntegrator::Advance(double tout, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  Impl& m = *impl_;
  const double span = tout - m.t;
  // A span of rounding size (an output an ulp past a breakpoint) is no step: one of 1e-17 s
  // would leave z = y_n in rounding and set y' to -rho_inf y'_n.
  if (span > 1e-9 * m.settings.step_s) {
    const double steps = std::max(1.0, std::ceil(span / m.settings.step_s - 1e-9));
    const double h = span / steps;
    for (long k = 0; k < static_cast<long>(steps); ++k) m.StepOrHalve(h, 0);
    m.t = tout;  // no drift of the step sum
  }
  y = m.y;
  yp = m.yp;
}

void GeneralizedAlphaIntegrator::Current(double& t, Eigen::VectorXd& y) const {
  t = impl_->t;
  y = impl_->y;
}

IdaStats GeneralizedAlphaIntegrator::stats() const { return impl_->stats; }

std::string GeneralizedAlphaIntegrator::linear_solver() const {
  return impl_->sparse ? "equilibrated sparse LU, " + std::to_string(impl_->scaled_sparse.nonZeros()) + " entries"
                       : "equilibrated dense LU";
}

double GeneralizedAlphaIntegrator::alpha_m() const { return impl_->alpha_m; }
double GeneralizedAlphaIntegrator::alpha_f() const { return impl_->alpha_f; }
double GeneralizedAlphaIntegrator::gamma() const { return impl_->gamma; }

}  // namespace flexstress::sim
