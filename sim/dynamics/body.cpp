// Defaults of the body interface and the factory of body kinds.
#include "sim/dynamics/body.h"

#include <algorithm>
#include <cmath>

#include "sim/dynamics/floating_body.h"
#include "sim/dynamics/nodal_beam_body.h"
#include "sim/dynamics/spatial_nodal_beam_body.h"

namespace flexstress::sim {

Eigen::MatrixXd Body::ForceVelocityJacobian(const BodyState& s, const Eigen::Vector3d& gravity) const {
  const Eigen::VectorXd f0 = Forces(s, gravity);
  Eigen::MatrixXd J(nv(), nv());
  for (int k = 0; k < nv(); ++k) {
    Eigen::VectorXd v1 = s.v;
    const double h = 1.5e-8 * std::max(std::abs(s.v[k]), 1.0);
    v1[k] += h;
    BodyState s1 = Evaluate(s.q, v1);
    s1.v_dot = s.v_dot;
    J.col(k) = -(Forces(s1, gravity) - f0) / (v1[k] - s.v[k]);
  }
  return J;
}

Eigen::VectorXd Body::MassTimes(const BodyState& s, const Eigen::VectorXd& a) const { return MassMatrix(s) * a; }

void Body::AddMassTriplets(const BodyState& s, int offset, std::vector<Eigen::Triplet<double>>& out) const {
  const Eigen::MatrixXd M = MassMatrix(s);
  for (int j = 0; j < M.cols(); ++j) {
    for (int i = 0; i < M.rows(); ++i) {
      if (M(i, j) != 0) out.emplace_back(offset + i, offset + j, M(i, j));
    }
  }
}

std::vector<std::pair<int, int>> Body::LocalCouplings() const {
  const int k = std::max(nq(), nv());
  std::vector<std::pair<int, int>> all;
  all.reserve(static_cast<size_t>(k) * static_cast<size_t>(k));
  for (int j = 0; j < k; ++j) {
    for (int i = 0; i < k; ++i) all.emplace_back(i, j);
  }
  return all;
}

std::vector<int> Body::NodeCoordinates(int) const {
  std::vector<int> all(static_cast<size_t>(std::max(nq(), nv())));
  for (size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return all;
}

void Body::Displace(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& dv) const { q += dv; }

std::vector<std::pair<int, int>> Body::KinematicCouplings() const {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < nq(); ++i) {
    if (IdentityKinematics()) {
      pairs.emplace_back(i, i);
      pairs.emplace_back(i, nq() + i);
      continue;
    }
    for (int j = 0; j < nq() + nv(); ++j) pairs.emplace_back(i, j);
  }
  return pairs;
}

Eigen::MatrixXd Body::ForceAccelerationJacobian(const BodyState&, const Eigen::Vector3d&) const { return {}; }

std::vector<bool> Body::WholeResidualColumns(const std::vector<int>&, const std::vector<int>&) const {
  return std::vector<bool>(static_cast<size_t>(nq()), true);
}

void Body::AddLocalPositionJacobian(const BodyState&, const std::vector<bool>&, Eigen::Ref<Eigen::MatrixXd>) const {}

std::vector<bool> Body::ErrorTestMask() const { return std::vector<bool>(static_cast<size_t>(nv()), true); }

std::unique_ptr<const Body> MakeBody(const SceneBody& model, Formulation f) {
  if (model.kind == BodyKind::kNodalBeam) {
    if (f == Formulation::kSpatial) return std::make_unique<SpatialNodalBeamBody>(&model);
    return std::make_unique<NodalBeamBody>(&model);
  }
  return std::make_unique<FloatingBody>(&model, f);
}

}  // namespace flexstress::sim
