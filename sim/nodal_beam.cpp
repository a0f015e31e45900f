// Co-rotational planar Euler-Bernoulli element (Crisfield 1991, §7.3): chord frame, local linear
// elasticity, B matrix of the local deformations.
#include "sim/nodal_beam.h"

#include <cmath>

namespace flexstress::sim {

int NodalBeamModel::NodeIndex(std::int64_t id) const {
  for (size_t k = 0; k < node_ids.size(); ++k) {
    if (node_ids[k] == id) return static_cast<int>(k);
  }
  return -1;
}

int NodalBeamModel::ElementIndex(std::int64_t id) const {
  for (size_t k = 0; k < elements.size(); ++k) {
    if (elements[k].id == id) return static_cast<int>(k);
  }
  return -1;
}

double NodalBeamModel::TotalLength() const {
  double L = 0;
  for (const auto& e : elements) L += e.length_m;
  return L;
}

double NodalBeamModel::EulerLoad() const {
  const double L = TotalLength();
  return elements.empty() ? 0.0 : M_PI * M_PI * elements.front().EI_Nm2 / (L * L);
}

ElementDeformation Deform(const NodalElement& e, const Eigen::Matrix<double, 6, 1>& q) {
  const double dx = q[3] - q[0], dy = q[4] - q[1];
  const double l = std::hypot(dx, dy);
  const double c = dx / l, s = dy / l;
  const double chord = std::atan2(dy, dx);
  ElementDeformation d;
  d.stretch_m = l - e.length_m;
  // Node rotations relative to the chord, wrapped: a node may have turned many times.
  d.theta_a = std::remainder(q[2] + e.alpha_a - chord, 2 * M_PI);
  d.theta_b = std::remainder(q[5] + e.alpha_b - chord, 2 * M_PI);
  Eigen::Matrix<double, 1, 6> dchord;
  dchord << s / l, -c / l, 0, -s / l, c / l, 0;
  d.B.row(0) << -c, -s, 0, c, s, 0;
  d.B.row(1) = -dchord;
  d.B(1, 2) += 1.0;
  d.B.row(2) = -dchord;
  d.B(2, 5) += 1.0;
  return d;
}

namespace {
Eigen::Matrix3d LocalStiffness(const NodalElement& e) {
  const double k = e.EI_Nm2 / e.length_m;
  Eigen::Matrix3d K;
  K << e.EA_N / e.length_m, 0, 0, 0, 4 * k, 2 * k, 0, 2 * k, 4 * k;
  return K;
}
}  // namespace

Eigen::Vector3d LocalForces(const NodalElement& e, const ElementDeformation& d) {
  return LocalStiffness(e) * Eigen::Vector3d(d.stretch_m, d.theta_a, d.theta_b);
}

Eigen::Matrix<double, 6, 1> ElementForce(const NodalElement& e, double beta_s, const Eigen::Matrix<double, 6, 1>& q,
                                         const Eigen::Matrix<double, 6, 1>& v) {
  const ElementDeformation d = Deform(e, q);
  const Eigen::Vector3d rate = d.B * v;
  return d.B.transpose() * (LocalForces(e, d) + beta_s * (LocalStiffness(e) * rate));
}

Eigen::Matrix<double, 6, 6> ElementDamping(const NodalElement& e, double beta_s, const Eigen::Matrix<double, 6, 1>& q) {
  const ElementDeformation d = Deform(e, q);
  return beta_s * d.B.transpose() * LocalStiffness(e) * d.B;
}

double ElementStrainEnergy(const NodalElement& e, const Eigen::Matrix<double, 6, 1>& q) {
  const ElementDeformation d = Deform(e, q);
  const Eigen::Vector3d x(d.stretch_m, d.theta_a, d.theta_b);
  return 0.5 * x.dot(LocalStiffness(e) * x);
}

Eigen::Vector2d SectionResultants(const NodalElement& e, const Eigen::Matrix<double, 6, 1>& q, double xi) {
  const ElementDeformation d = Deform(e, q);
  // Local cubic w(s) with w'(0) = theta_a, w'(L) = theta_b: w'' = ((6 xi - 4) theta_a + (6 xi - 2) theta_b) / L.
  const double curvature = ((6 * xi - 4) * d.theta_a + (6 * xi - 2) * d.theta_b) / e.length_m;
  return {e.EA_N * d.stretch_m / e.length_m, e.EI_Nm2 * curvature};
}

}  // namespace flexstress::sim
