// Time derivatives of sampled signals on a non-uniform time grid (for external trajectories
// that give the modal coordinates a but not their rates ad, add, or w but not wd).
#pragma once

#include <Eigen/Core>

namespace flexstress {

/// What DerivativeInTime and SecondDerivativeInTime do, for warnings (no trailing period).
inline constexpr const char* kDerivativeScheme =
    "local least-squares quintic over 7 neighbouring samples, docs/file-formats.md §6.5";

/// First time derivative of each column of `values` (n_t x n_signals), sampled at `time_s` (n_t, s,
/// strictly increasing, any spacing). At sample k the derivative is that of the least-squares
/// polynomial of degree 5 through the 7 samples k-3..k+3 (the window is shifted at the ends to stay
/// inside the grid; with fewer than 7 samples all of them and degree n_t - 1). Exact for
/// polynomials of degree <= 5 (so for quadratics). The error for a sine sampled at N points per
/// period is O(N^-5) (O(N^-6) at the inner samples of a uniform grid); measured figures in
/// docs/file-formats.md §6.5. Each sample uses its own window: no recursion, no global fit, so
/// an error stays local. Data noise e becomes at most 2 e / h at the inner samples and 12 e / h
/// at the three first and last ones (one-sided windows; uniform grid).
/// Returns (n_t x n_signals), the unit of `values` per second.
/// @throws InputError if values.rows() != time_s.size() ("expected N rows ..., got M"), if
///   n_t < 3, if time_s does not increase strictly (naming the step and both times), or if
///   time_s or values hold a non-finite number (naming the step and column).
Eigen::MatrixXd DerivativeInTime(const Eigen::VectorXd& time_s, const Eigen::MatrixXd& values);

/// Second time derivative, by the same fits (twice the quadratic coefficient of each local
/// quintic). Exact for polynomials of degree <= 5; the error for a sine is O(N^-4) (figures in
/// docs/file-formats.md §6.5). Data noise e becomes at most 2 e / h^2 inside and 30 e / h^2 at
/// the ends. Same shapes and @throws as DerivativeInTime.
Eigen::MatrixXd SecondDerivativeInTime(const Eigen::VectorXd& time_s, const Eigen::MatrixXd& values);

/// Bound on the relative error of DerivativeInTime (order 1) or SecondDerivativeInTime (order 2)
/// for a sine sampled at `samples_per_period` points per period with the grid's largest step:
/// (2 pi / N)^5 for order 1 and 2 (2 pi / N)^4 for order 2, relative to the amplitude of the
/// derivative. Fitted above the errors measured on uniform and jittered grids for N from 7 to
/// 1000 (docs/file-formats.md §6.5); rounding adds about 1e-16 (N / 2 pi)^order.
double DerivativeErrorBound(int order, double samples_per_period);

}  // namespace flexstress
