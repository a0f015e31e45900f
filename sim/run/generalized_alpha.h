// The first-order generalised-alpha scheme (Jansen, Whiting and Hulbert 2000) for the DAE of a
// scene, with a fixed step: second-order accurate, unconditionally stable, and with a chosen
// spectral radius rho_inf at infinite frequency. Modes resolved by the step (h omega << 1) keep
// their amplitude to O((h omega)^3) per step; modes far above it (the element-scale modes of a
// nodal beam, 1e7 rad/s) are damped by the factor rho_inf per step. That is what an undamped
// nodal beam needs: IDA's error test insists on following such modes, and costs 1000 times a
// damped run (docs/nodal-beams.md §2; docs/multibody.md §6, "The generalised-alpha integrator").
//
// One step from (t_n, y_n, y'_n) to t_n + h solves for z = y_{n+1}:
//   y'_{n+1} = (z - y_n - h (1 - gamma) y'_n) / (gamma h)          (first n_state entries)
//   rows [0, n_state):   F(t_n + alpha_f h, y_n + alpha_f (z - y_n), y'_n + alpha_m (y'_{n+1} - y'_n)) = 0
//   rows [n_state, n):   F(t_{n+1}, z, y'_{n+1}) = 0
// with alpha_m = (3 - rho_inf) / (2 (1 + rho_inf)), alpha_f = 1 / (1 + rho_inf),
// gamma = 1/2 + alpha_m - alpha_f. The entries [n_state, n) of y are algebraic (multipliers):
// they enter the first rows as z itself, and the rows [n_state, n) are the constraints, met at
// every step to Newton's tolerance (as in Arnold and Bruls 2007 for the second-order form).
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sim/run/ida_integrator.h"

namespace flexstress::sim {

struct GeneralizedAlphaSettings {
  double rho_inf = 0.8;      ///< spectral radius at infinite frequency, in [0, 1]
  double step_s = 0;         ///< the largest step; each output interval is split into equal steps
  /// Newton's convergence test: the weighted RMS norm of the last correction, with weights
  /// 1 / (rtol |y_i| + atol_i), below newton_tolerance.
  double rtol = 1e-8;
  Eigen::VectorXd atol;      ///< (n)
  double newton_tolerance = 0.1;
  int max_newton_iterations = 8;
  /// Halvings of the step allowed when Newton fails at a fresh Jacobian (then NumericalError).
  int max_halvings = 12;
  /// The iteration matrix's pattern, compressed by columns (as IdaSettings): a sparse LU on it.
  std::vector<long> sparse_column_starts, sparse_rows;
};

class GeneralizedAlphaIntegrator {
 public:
  /// Rows [n_state, n) of F at (t, y), written into r (size n - n_state).
  using EndRows = std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> r)>;
  /// `n_state`: the entries of y with a derivative (and the rows evaluated at the alpha point).
  /// `end_rows`: the rows [n_state, n) alone (they must not depend on y'); empty: taken from a
  /// second evaluation of the whole residual.
  GeneralizedAlphaIntegrator(int n, int n_state, IdaIntegrator::Residual residual, IdaIntegrator::Jacobian jacobian,
                             EndRows end_rows, const GeneralizedAlphaSettings& settings, std::string what);
  ~GeneralizedAlphaIntegrator();
  GeneralizedAlphaIntegrator(const GeneralizedAlphaIntegrator&) = delete;
  GeneralizedAlphaIntegrator& operator=(const GeneralizedAlphaIntegrator&) = delete;

  /// Starts (or restarts after a discontinuity) at t0 with consistent y0 and its derivative yp0.
  void Start(double t0, const Eigen::VectorXd& y0, const Eigen::VectorXd& yp0);
  /// Steps to tout exactly, in equal steps of at most step_s; returns y and the scheme's y'.
  /// @throws NumericalError naming the time when Newton fails at the smallest step allowed.
  void Advance(double tout, Eigen::VectorXd& y, Eigen::VectorXd& yp);
  /// Time and state of the last completed step.
  void Current(double& t, Eigen::VectorXd& y) const;

  /// steps, residual and Jacobian evaluations; nonlinear_failures: Newton failures (each
  /// followed by a fresh Jacobian or a halved step). No error test: error_test_failures = 0.
  IdaStats stats() const;
  /// "dense LU" or "sparse LU, N entries" (both equilibrated).
  std::string linear_solver() const;

  double alpha_m() const;
  double alpha_f() const;
  double gamma() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace flexstress::sim
