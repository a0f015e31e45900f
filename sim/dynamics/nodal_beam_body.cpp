// Nodal-beam body: node rigid bodies, co-rotational elements, exact damping Jacobian.
#include "sim/dynamics/nodal_beam_body.h"

#include <cmath>

#include <Eigen/Geometry>

#include "common/format.h"
#include "sim/dynamics/nodal_beam_shared.h"

namespace flexstress::sim {

NodalBeamBody::NodalBeamBody(const SceneBody* model) : Body(model), n_(model->nodal.n_nodes()) {}

Eigen::VectorXd NodalBeamBody::InitialPositions() const {
  const SceneBody& b = model();
  const double angle = std::atan2(b.rotation(1, 0), b.rotation(0, 0));
  Eigen::VectorXd q(nq());
  for (int i = 0; i < n_; ++i) {
    const Eigen::Vector3d offset = b.rotation * beam().node_xyz_m.row(i).transpose();
    q.segment<3>(3 * i) << (b.position_m + offset).head<2>(), angle;
  }
  return q;
}

Eigen::VectorXd NodalBeamBody::InitialVelocities() const {
  const SceneBody& b = model();
  Eigen::VectorXd v(nv());
  for (int i = 0; i < n_; ++i) {
    const Eigen::Vector3d offset = b.rotation * beam().node_xyz_m.row(i).transpose();
    v.segment<3>(3 * i) << (b.velocity_m_s + b.angular_velocity_rad_s.cross(offset)).head<2>(),
        b.angular_velocity_rad_s.z();
  }
  return v;
}

BodyState NodalBeamBody::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& v) const {
  BodyState s;
  s.q = q;
  s.v = v;
  return s;
}

namespace {
Eigen::Matrix3d Rz(double angle) { return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }
}  // namespace

PointKinematics NodalBeamBody::Point(const BodyState& s, int node) const {
  PointKinematics k;
  k.value << s.q.segment<2>(3 * node), 0.0;
  k.J = Eigen::MatrixXd::Zero(3, nv());
  k.J(0, 3 * node) = 1.0;
  k.J(1, 3 * node + 1) = 1.0;
  k.rate << s.v.segment<2>(3 * node), 0.0;
  return k;
}

PointKinematics NodalBeamBody::Vector(const BodyState& s, int node, const Eigen::Vector3d& e) const {
  // e is fixed in the node's frame, which turns by its angle about z.
  const Eigen::Matrix3d A = Rz(s.q[3 * node + 2]);
  const Eigen::Vector3d omega(0, 0, s.v[3 * node + 2]);
  PointKinematics k;
  k.value = A * e;
  k.J = Eigen::MatrixXd::Zero(3, nv());
  k.J.col(3 * node + 2) = A * Eigen::Vector3d::UnitZ().cross(e);
  k.bias = A * omega.cross(omega.cross(e));
  k.rate = A * omega.cross(e);
  return k;
}

Eigen::Matrix3d NodalBeamBody::LoadFrame(const BodyState& s, int node) const { return Rz(s.q[3 * node + 2]); }

double NodalBeamBody::ConsistentWeight(size_t k, int c) const {
  const NodalBeamModel& nb = beam();
  return (c < 2 ? nb.element_mass_kg[static_cast<long>(k)] : nb.element_rotary_kg_m2[static_cast<long>(k)]) / 6.0;
}

Eigen::MatrixXd NodalBeamBody::MassMatrix(const BodyState& s) const {
  std::vector<Eigen::Triplet<double>> t;
  AddMassTriplets(s, 0, t);
  return DenseFromTriplets(nv(), t);
}

void NodalBeamBody::AddMassTriplets(const BodyState&, int offset, std::vector<Eigen::Triplet<double>>& out) const {
  const NodalBeamModel& nb = beam();
  for (int i = 0; i < n_; ++i) {
    out.emplace_back(offset + 3 * i, offset + 3 * i, nb.node_mass_kg[i]);
    out.emplace_back(offset + 3 * i + 1, offset + 3 * i + 1, nb.node_mass_kg[i]);
    out.emplace_back(offset + 3 * i + 2, offset + 3 * i + 2, nb.node_rotary_kg_m2[i]);
  }
  if (!nb.consistent_mass) return;
  // Velocities interpolated linearly along the element: consistent minus lumped is
  // (m/6) [-1 1; 1 -1] on each translation and (rho I L / 6) [-1 1; 1 -1] on the rotation. It
  // does not change the total mass, so gravity stays the lumped one. (Triplets sum on assembly.)
  for (size_t k = 0; k < nb.elements.size(); ++k) {
    const fem::CorotationalElement& e = nb.elements[k];
    for (int c = 0; c < 3; ++c) {
      const double w = ConsistentWeight(k, c);
      const int a = offset + 3 * e.node_a + c, b = offset + 3 * e.node_b + c;
      out.emplace_back(a, a, -w);
      out.emplace_back(b, b, -w);
      out.emplace_back(a, b, w);
      out.emplace_back(b, a, w);
    }
  }
}

Eigen::VectorXd NodalBeamBody::MassTimes(const BodyState&, const Eigen::VectorXd& a) const {
  const NodalBeamModel& nb = beam();
  Eigen::VectorXd out(nv());
  for (int i = 0; i < n_; ++i) {
    out.segment<2>(3 * i) = nb.node_mass_kg[i] * a.segment<2>(3 * i);
    out[3 * i + 2] = nb.node_rotary_kg_m2[i] * a[3 * i + 2];
  }
  if (!nb.consistent_mass) return out;
  for (size_t k = 0; k < nb.elements.size(); ++k) {
    const fem::CorotationalElement& e = nb.elements[k];
    for (int c = 0; c < 3; ++c) {
      const int ia = 3 * e.node_a + c, ib = 3 * e.node_b + c;
      const double d = ConsistentWeight(k, c) * (a[ib] - a[ia]);
      out[ia] += d;
      out[ib] -= d;
    }
  }
  return out;
}

std::vector<std::pair<int, int>> NodalBeamBody::LocalCouplings() const {
  std::vector<std::pair<int, int>> pairs;
  auto node_block = [&pairs](int a, int b) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) pairs.emplace_back(3 * a + i, 3 * b + j);
    }
  };
  for (int i = 0; i < n_; ++i) node_block(i, i);
  for (const auto& e : beam().elements) {
    node_block(e.node_a, e.node_b);
    node_block(e.node_b, e.node_a);
  }
  return pairs;
}

fem::ElementCoordinates NodalBeamBody::Slice(const fem::CorotationalElement& e, const Eigen::VectorXd& x) const {
  fem::ElementCoordinates out;
  out << x.segment<3>(3 * e.node_a), x.segment<3>(3 * e.node_b);
  return out;
}

Eigen::VectorXd NodalBeamBody::InternalForces(const BodyState& s) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(nv());
  for (const auto& e : beam().elements) {
    const fem::ElementCoordinates fe = fem::ElementForce(e, beam().beta_s, Slice(e, s.q), Slice(e, s.v));
    f.segment<3>(3 * e.node_a) += fe.head<3>();
    f.segment<3>(3 * e.node_b) += fe.tail<3>();
  }
  return f;
}

Eigen::VectorXd NodalBeamBody::Forces(const BodyState& s, const Eigen::Vector3d& g) const {
  Eigen::VectorXd Q = -InternalForces(s);
  for (int i = 0; i < n_; ++i) Q.segment<2>(3 * i) += beam().node_mass_kg[i] * g.head<2>();
  return Q;
}

Eigen::VectorXd NodalBeamBody::NodeLoad(const BodyState&, int node, const Eigen::Vector3d& force,
                                        const Eigen::Vector3d& torque) const {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(nv());
  Q.segment<3>(3 * node) << force.head<2>(), torque.z();
  return Q;
}

Eigen::MatrixXd NodalBeamBody::ForceVelocityJacobian(const BodyState& s, const Eigen::Vector3d&) const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nv(), nv());
  for (const auto& e : beam().elements) {
    const Eigen::Matrix<double, 6, 6> D = fem::ElementDamping(e, beam().beta_s, Slice(e, s.q));
    const int idx[2] = {3 * e.node_a, 3 * e.node_b};
    for (int r = 0; r < 2; ++r) {
      for (int c = 0; c < 2; ++c) J.block<3, 3>(idx[r], idx[c]) += D.block<3, 3>(3 * r, 3 * c);
    }
  }
  return J;
}

std::vector<bool> NodalBeamBody::WholeResidualColumns(const std::vector<int>& joint_nodes,
                                                      const std::vector<int>& load_nodes) const {
  return AttachedNodeColumns(n_, 3, joint_nodes, load_nodes);
}

void NodalBeamBody::AddLocalPositionJacobian(const BodyState& s, const std::vector<bool>& whole,
                                             Eigen::Ref<Eigen::MatrixXd> J) const {
  // An element's force depends on the coordinates of its two nodes only: forward differences
  // element by element, step scaled to the value.
  for (const auto& e : beam().elements) {
    const fem::ElementCoordinates qe = Slice(e, s.q), ve = Slice(e, s.v);
    const fem::ElementCoordinates f0 = fem::ElementForce(e, beam().beta_s, qe, ve);
    const int idx[2] = {3 * e.node_a, 3 * e.node_b};
    for (int k = 0; k < 6; ++k) {
      const int col = idx[k / 3] + k % 3;
      if (whole[static_cast<size_t>(col)]) continue;
      fem::ElementCoordinates q1 = qe;
      const double h = 1.5e-8 * std::max(std::abs(qe[k]), 1.0);
      q1[k] += h;
      const fem::ElementCoordinates df = (fem::ElementForce(e, beam().beta_s, q1, ve) - f0) / (q1[k] - qe[k]);
      for (int side = 0; side < 2; ++side) J.block<3, 1>(idx[side], col) += df.segment<3>(3 * side);
    }
  }
}

std::vector<bool> NodalBeamBody::ErrorTestMask() const {
  // The rotation rates of nodal-beam nodes are fast variables slaved to their elements (rotary
  // inertia rho I L against stiffness 4 EI / L: 3e7 rad/s in the four-bar links). In IDA's error
  // test they cost 8800 error-test failures per simulated second at 60 rpm; left out (like the
  // multipliers) the stress changes by 4e-6 of its range at 1/15 of the time (docs/nodal-beams.md).
  // The rotations themselves stay in the test.
  std::vector<bool> mask(static_cast<size_t>(nv()), true);
  for (int i = 0; i < n_; ++i) mask[static_cast<size_t>(3 * i + 2)] = false;
  return mask;
}

Eigen::MatrixXd NodalBeamBody::AssemblyDirections(const Eigen::VectorXd& q) const {
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(nv(), 3);
  const Eigen::Vector2d p0 = q.head<2>();
  for (int i = 0; i < n_; ++i) {
    const Eigen::Vector2d d = q.segment<2>(3 * i) - p0;
    G(3 * i, 0) = 1.0;
    G(3 * i + 1, 1) = 1.0;
    G.block<3, 1>(3 * i, 2) << -d.y(), d.x(), 1.0;
  }
  return G;
}

void NodalBeamBody::AssemblyStep(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& step) const {
  // A finite rigid motion, applied exactly: the linear one of the directions would stretch the
  // beam by (turn^2 / 2) times its length.
  const Eigen::Vector2d p0 = q.head<2>();
  const Eigen::Rotation2Dd R(step[2]);
  for (int i = 0; i < n_; ++i) {
    auto qi = q.segment<3>(3 * i);
    qi.head<2>() = p0 + step.head<2>() + R * (Eigen::Vector2d(qi.head<2>()) - p0);
    qi[2] += step[2];
  }
}

void NodalBeamBody::Turn(Eigen::Ref<Eigen::VectorXd> q, const Eigen::Vector3d& axis, double angle,
                         const Eigen::Vector3d& point) const {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
  for (int i = 0; i < n_; ++i) {
    const Eigen::Vector3d r(q[3 * i], q[3 * i + 1], 0.0);
    q.segment<2>(3 * i) = (R * (r - point) + point).head<2>();
    q[3 * i + 2] += angle * axis.z();
  }
}

Eigen::Vector3d NodalBeamBody::Energy(const BodyState& s, const Eigen::Vector3d& g) const {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[0] = 0.5 * s.v.dot(MassTimes(s, s.v));
  for (int i = 0; i < n_; ++i) e[1] -= beam().node_mass_kg[i] * g.head<2>().dot(s.q.segment<2>(3 * i));
  for (const auto& el : beam().elements) e[2] += fem::ElementStrainEnergy(el, Slice(el, s.q));
  return e;
}

void NodalBeamBody::StartTrajectory(long n_t, BodyTrajectory& bt) const {
  const NodalBeamModel& nb = beam();
  bt.name = name();
  bt.fingerprint = "";
  NodalBeamStates& st = bt.nodal;
  st.model_hash = nb.model_hash;
  st.node_ids = nb.node_ids;
  st.q.resize(n_t, nq());
  st.v.resize(n_t, nv());
  st.elements = nb.element_table;
  st.element_angles_rad.resize(static_cast<long>(nb.elements.size()), 2);
  st.element_node_a.clear();
  st.element_node_b.clear();
  for (size_t k = 0; k < nb.elements.size(); ++k) {
    const fem::CorotationalElement& e = nb.elements[k];
    st.element_node_a.push_back(nb.node_ids[static_cast<size_t>(e.node_a)]);
    st.element_node_b.push_back(nb.node_ids[static_cast<size_t>(e.node_b)]);
    st.element_angles_rad.row(static_cast<long>(k)) << e.alpha_a, e.alpha_b;
  }
}

void NodalBeamBody::RecordStep(long k, const BodyState& s, const Eigen::VectorXd&, const Eigen::Vector3d&,
                               BodyTrajectory& bt) const {
  bt.nodal.q.row(k) = s.q.transpose();
  bt.nodal.v.row(k) = s.v.transpose();
}

std::string NodalBeamBody::Describe() const {
  const NodalBeamModel& nb = beam();
  return "body '" + name() + "': nodal beam, " + std::to_string(nb.elements.size()) +
         " co-rotational Euler-Bernoulli elements (" + std::to_string(n_) + " nodes), " +
         (nb.consistent_mass ? "consistent" : "lumped") + " mass " + FormatNumber(nb.node_mass_kg.sum()) + " kg, " +
         DampingDescription(nb) +
         ", from " + nb.model_path;
}

}  // namespace flexstress::sim
