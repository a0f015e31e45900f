// The time coefficients of one body's superposition (METHOD.md §5), a chunk of steps at a time,
// and the products with influence rows: what keeps recover's working memory bounded however
// long the trajectory, and puts its arithmetic into BLAS.
#pragma once

#include <Eigen/Core>

#include "common/influence_file.h"
#include "common/trajectory_file.h"
#include "recover/gemm.h"

namespace flexstress::recover {

/// Working memory for one chunk's products (MiB); the chunk length follows from it and the rows.
inline constexpr double kChunkBudgetMiB = 64.0;
inline constexpr long kMaxChunkSteps = 4096;

/// Steps per chunk for `rows` influence rows and `products` products per chunk, so that the
/// chunk's outputs stay within kChunkBudgetMiB (at least 16 steps, at most kMaxChunkSteps and
/// n_steps).
long ChunkSteps(long rows, int products, long n_steps);

class ChunkedSuperposition {
 public:
  ChunkedSuperposition(const InfluenceData& inf, const BodyTrajectory& body);

  long n_steps() const { return n_steps_; }
  /// Computes the coefficients of steps [first, first + n); the buffers are reused.
  void Load(long first, long n);
  long first() const { return first_; }
  long size() const { return L_.cols(); }

  // Products for the loaded chunk: `out` is (rows x size()), column j is step first() + j.
  /// MAM: S L - s diag(2 zeta / w) ad (METHOD.md §5).
  void Mam(const ConstMatrixRef& case_rows, const ConstMatrixRef& mode_rows, MatrixRef out) const;
  /// MDM: s a.
  void Mdm(const ConstMatrixRef& mode_rows, MatrixRef out) const;
  /// The quasi-static part of MAM: rigid-body inertia, gravity and forces only.
  void QuasiStatic(const ConstMatrixRef& case_rows, MatrixRef out) const;
  /// Per step of the chunk: the largest support reaction of the superposed load, and the largest
  /// applied load (the largest joint force or the net inertia force), METHOD.md §4.
  void Equilibrium(Eigen::Ref<Eigen::VectorXd> max_reaction, Eigen::Ref<Eigen::VectorXd> max_applied) const;

 private:
  const InfluenceData& inf_;
  const BodyTrajectory& body_;
  long n_steps_ = 0;
  int m_ = 0;
  long first_ = 0;
  Eigen::VectorXd damping_per_ad_;  ///< (m) 2 zeta_i / w_i
  Eigen::MatrixXd L_;               ///< (n_cases x n) case coefficients
  Eigen::MatrixXd L_static_;        ///< L_ with the deformation-inertia rows zeroed
  Eigen::MatrixXd damping_;         ///< (m x n) -2 zeta / w ad
  Eigen::MatrixXd a_;               ///< (m x n) modal coordinates
};

}  // namespace flexstress::recover
