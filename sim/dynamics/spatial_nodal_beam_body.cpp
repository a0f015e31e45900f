// Spatial nodal-beam body: node rigid bodies, spatial co-rotational elements.
#include "sim/dynamics/spatial_nodal_beam_body.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "common/format.h"
#include "sim/dynamics/nodal_beam_shared.h"
#include "common/skew.h"

namespace flexstress::sim {

namespace {
Eigen::Quaterniond Quaternion(const Eigen::VectorXd& q, int node) {
  return Eigen::Quaterniond(q[7 * node + 3], q[7 * node + 4], q[7 * node + 5], q[7 * node + 6]);
}
void SetQuaternion(Eigen::Ref<Eigen::VectorXd> q, int node, const Eigen::Quaterniond& p) {
  q.segment<4>(7 * node + 3) << p.w(), p.x(), p.y(), p.z();
}
}  // namespace

SpatialNodalBeamBody::SpatialNodalBeamBody(const SceneBody* model) : Body(model), n_(model->nodal.n_nodes()) {}

Eigen::VectorXd SpatialNodalBeamBody::InitialPositions() const {
  const SceneBody& b = model();
  const Eigen::Quaterniond p(b.rotation);
  Eigen::VectorXd q(nq());
  for (int i = 0; i < n_; ++i) {
    q.segment<3>(7 * i) = b.position_m + b.rotation * beam().node_xyz_m.row(i).transpose();
    SetQuaternion(q, i, p);
  }
  return q;
}

Eigen::VectorXd SpatialNodalBeamBody::InitialVelocities() const {
  const SceneBody& b = model();
  Eigen::VectorXd v(nv());
  for (int i = 0; i < n_; ++i) {
    const Eigen::Vector3d offset = b.rotation * beam().node_xyz_m.row(i).transpose();
    v.segment<3>(6 * i) = b.velocity_m_s + b.angular_velocity_rad_s.cross(offset);
    v.segment<3>(6 * i + 3) = b.rotation.transpose() * b.angular_velocity_rad_s;  // node frame = body frame at rest
  }
  return v;
}

BodyState SpatialNodalBeamBody::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q,
                                         const Eigen::Ref<const Eigen::VectorXd>& v) const {
  BodyState s;
  s.q = q;
  s.v = v;
  return s;
}

Eigen::VectorXd SpatialNodalBeamBody::PositionRate(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                   const Eigen::VectorXd& w) const {
  Eigen::VectorXd qd(nq());
  for (int i = 0; i < n_; ++i) {
    qd.segment<3>(7 * i) = w.segment<3>(6 * i);
    const double p0 = q[7 * i + 3];
    const Eigen::Vector3d e = q.segment<3>(7 * i + 4), om = w.segment<3>(6 * i + 3);
    qd[7 * i + 3] = -0.5 * e.dot(om);
    qd.segment<3>(7 * i + 4) = 0.5 * (p0 * om + e.cross(om));
  }
  return qd;
}

Eigen::Matrix3d SpatialNodalBeamBody::NodeRotation(const Eigen::VectorXd& q, int node) const {
  // Only the quaternion's direction is the rotation: its length drifts harmlessly.
  return Quaternion(q, node).normalized().toRotationMatrix();
}

fem::NodePose SpatialNodalBeamBody::Pose(const Eigen::VectorXd& q, int node) const {
  fem::NodePose p;
  p.x = q.segment<3>(7 * node);
  p.R = NodeRotation(q, node);
  return p;
}

PointKinematics SpatialNodalBeamBody::Point(const BodyState& s, int node) const {
  PointKinematics k;
  k.value = s.q.segment<3>(7 * node);
  k.J = Eigen::MatrixXd::Zero(3, nv());
  k.J.block<3, 3>(0, 6 * node).setIdentity();
  k.rate = s.v.segment<3>(6 * node);
  return k;
}

PointKinematics SpatialNodalBeamBody::Vector(const BodyState& s, int node, const Eigen::Vector3d& e) const {
  const Eigen::Matrix3d A = NodeRotation(s.q, node);
  const Eigen::Vector3d omega = s.v.segment<3>(6 * node + 3);
  PointKinematics k;
  k.value = A * e;
  k.J = Eigen::MatrixXd::Zero(3, nv());
  k.J.block<3, 3>(0, 6 * node + 3) = -A * Skew(e);
  k.bias = A * omega.cross(omega.cross(e));
  k.rate = A * omega.cross(e);
  return k;
}

Eigen::Matrix3d SpatialNodalBeamBody::LoadFrame(const BodyState& s, int node) const { return NodeRotation(s.q, node); }

Eigen::MatrixXd SpatialNodalBeamBody::MassMatrix(const BodyState& s) const {
  std::vector<Eigen::Triplet<double>> t;
  AddMassTriplets(s, 0, t);
  return DenseFromTriplets(nv(), t);
}

void SpatialNodalBeamBody::AddMassTriplets(const BodyState&, int offset, std::vector<Eigen::Triplet<double>>& out) const {
  for (int i = 0; i < n_; ++i) {
    const int o = offset + 6 * i;
    for (int c = 0; c < 3; ++c) out.emplace_back(o + c, o + c, beam().node_mass_kg[i]);
    const Eigen::Matrix3d& J = beam().node_inertia_kg_m2[static_cast<size_t>(i)];
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        if (J(r, c) != 0) out.emplace_back(o + 3 + r, o + 3 + c, J(r, c));
      }
    }
  }
}

Eigen::VectorXd SpatialNodalBeamBody::MassTimes(const BodyState&, const Eigen::VectorXd& a) const {
  Eigen::VectorXd out(nv());
  for (int i = 0; i < n_; ++i) {
    out.segment<3>(6 * i) = beam().node_mass_kg[i] * a.segment<3>(6 * i);
    out.segment<3>(6 * i + 3) = beam().node_inertia_kg_m2[static_cast<size_t>(i)] * a.segment<3>(6 * i + 3);
  }
  return out;
}

void SpatialNodalBeamBody::ElementB(const fem::SpatialCorotationalElement& e, const Eigen::VectorXd& q,
                                    Eigen::Matrix<double, 7, 1>& d, Eigen::Matrix<double, 7, 12>& B) const {
  const fem::NodePose a = Pose(q, e.node_a), b = Pose(q, e.node_b);
  const fem::SpatialDeformation def = fem::Deform(e, a, b);
  d = def.d;
  B = def.B;
  // B is on inertial spins; the velocity coordinates are angular velocities in the node frames.
  B.middleCols<3>(3) = def.B.middleCols<3>(3) * a.R;
  B.middleCols<3>(9) = def.B.middleCols<3>(9) * b.R;
}

Eigen::VectorXd SpatialNodalBeamBody::InternalForces(const BodyState& s) const {
  Eigen::VectorXd f = Eigen::VectorXd::Zero(nv());
  Eigen::Matrix<double, 7, 1> d;
  Eigen::Matrix<double, 7, 12> B;
  for (const auto& e : beam().spatial_elements) {
    ElementB(e, s.q, d, B);
    Eigen::Matrix<double, 12, 1> ve;
    ve << s.v.segment<6>(6 * e.node_a), s.v.segment<6>(6 * e.node_b);
    const Eigen::Matrix<double, 7, 7> K = fem::LocalStiffness(e);
    const Eigen::Matrix<double, 12, 1> fe = B.transpose() * (K * (d + beam().beta_s * (B * ve)));
    f.segment<6>(6 * e.node_a) += fe.head<6>();
    f.segment<6>(6 * e.node_b) += fe.tail<6>();
  }
  return f;
}

Eigen::VectorXd SpatialNodalBeamBody::Forces(const BodyState& s, const Eigen::Vector3d& g) const {
  Eigen::VectorXd Q = -InternalForces(s);
  for (int i = 0; i < n_; ++i) {
    Q.segment<3>(6 * i) += beam().node_mass_kg[i] * g;
    const Eigen::Vector3d om = s.v.segment<3>(6 * i + 3);
    Q.segment<3>(6 * i + 3) -= om.cross(beam().node_inertia_kg_m2[static_cast<size_t>(i)] * om);
  }
  return Q;
}

Eigen::VectorXd SpatialNodalBeamBody::NodeLoad(const BodyState& s, int node, const Eigen::Vector3d& force,
                                               const Eigen::Vector3d& torque) const {
  Eigen::VectorXd Q = Eigen::VectorXd::Zero(nv());
  Q.segment<3>(6 * node) = force;
  Q.segment<3>(6 * node + 3) = NodeRotation(s.q, node).transpose() * torque;
  return Q;
}

Eigen::MatrixXd SpatialNodalBeamBody::ForceVelocityJacobian(const BodyState& s, const Eigen::Vector3d&) const {
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(nv(), nv());
  Eigen::Matrix<double, 7, 1> d;
  Eigen::Matrix<double, 7, 12> B;
  if (beam().beta_s > 0) {
    for (const auto& e : beam().spatial_elements) {
      ElementB(e, s.q, d, B);
      const Eigen::Matrix<double, 12, 12> D = beam().beta_s * B.transpose() * fem::LocalStiffness(e) * B;
      const int idx[2] = {6 * e.node_a, 6 * e.node_b};
      for (int r = 0; r < 2; ++r) {
        for (int c = 0; c < 2; ++c) J.block<6, 6>(idx[r], idx[c]) += D.block<6, 6>(6 * r, 6 * c);
      }
    }
  }
  // d(omega x J omega)/d omega = skew(omega) J - skew(J omega).
  for (int i = 0; i < n_; ++i) {
    const Eigen::Matrix3d& Ji = beam().node_inertia_kg_m2[static_cast<size_t>(i)];
    const Eigen::Vector3d om = s.v.segment<3>(6 * i + 3);
    J.block<3, 3>(6 * i + 3, 6 * i + 3) += Skew(om) * Ji - Skew(Ji * om);
  }
  return J;
}

std::vector<int> SpatialNodalBeamBody::NodeCoordinates(int index) const {
  const int node = index / 6;
  std::vector<int> out;
  for (int c = 0; c < 7; ++c) out.push_back(7 * node + c);
  for (int c = 0; c < 6; ++c) out.push_back(6 * node + c);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::pair<int, int>> SpatialNodalBeamBody::LocalCouplings() const {
  std::vector<std::pair<int, int>> pairs;
  auto node_block = [&](int a, int b) {
    for (int i = 0; i < 6; ++i) {
      for (int j : NodeCoordinates(6 * b)) pairs.emplace_back(6 * a + i, j);
    }
  };
  for (int i = 0; i < n_; ++i) node_block(i, i);
  for (const auto& e : beam().spatial_elements) {
    node_block(e.node_a, e.node_b);
    node_block(e.node_b, e.node_a);
  }
  return pairs;
}

std::vector<std::pair<int, int>> SpatialNodalBeamBody::KinematicCouplings() const {
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n_; ++i) {
    for (int r = 0; r < 3; ++r) pairs.emplace_back(7 * i + r, nq() + 6 * i + r);  // x' = velocity
    for (int r = 3; r < 7; ++r) {
      for (int c = 3; c < 7; ++c) pairs.emplace_back(7 * i + r, 7 * i + c);      // p' = p (x) omega / 2
      for (int c = 3; c < 6; ++c) pairs.emplace_back(7 * i + r, nq() + 6 * i + c);
    }
  }
  return pairs;
}

std::vector<bool> SpatialNodalBeamBody::WholeResidualColumns(const std::vector<int>& joint_nodes,
                                                             const std::vector<int>& load_nodes) const {
  return AttachedNodeColumns(n_, 7, joint_nodes, load_nodes);
}

void SpatialNodalBeamBody::AddLocalPositionJacobian(const BodyState& s, const std::vector<bool>& whole,
                                                    Eigen::Ref<Eigen::MatrixXd> J) const {
  // An element's force depends on the coordinates of its two nodes only: forward differences
  // element by element (the gyroscopic and gravity forces do not depend on q).
  Eigen::VectorXd q = s.q;
  auto element_force = [&](const fem::SpatialCorotationalElement& e) {
    Eigen::Matrix<double, 7, 1> d;
    Eigen::Matrix<double, 7, 12> B;
    ElementB(e, q, d, B);
    Eigen::Matrix<double, 12, 1> ve;
    ve << s.v.segment<6>(6 * e.node_a), s.v.segment<6>(6 * e.node_b);
    return Eigen::Matrix<double, 12, 1>(B.transpose() * (fem::LocalStiffness(e) * (d + beam().beta_s * (B * ve))));
  };
  for (const auto& e : beam().spatial_elements) {
    const Eigen::Matrix<double, 12, 1> f0 = element_force(e);
    const int nodes[2] = {e.node_a, e.node_b};
    for (int side = 0; side < 2; ++side) {
      for (int c = 0; c < 7; ++c) {
        const int col = 7 * nodes[side] + c;
        if (whole[static_cast<size_t>(col)]) continue;
        const double q0 = q[col], h = 1.5e-8 * std::max(std::abs(q0), 1.0);
        q[col] = q0 + h;
        const Eigen::Matrix<double, 12, 1> df = (element_force(e) - f0) / (q[col] - q0);
        q[col] = q0;
        J.block<6, 1>(6 * e.node_a, col) += df.head<6>();  // -dForces/dq
        J.block<6, 1>(6 * e.node_b, col) += df.tail<6>();
      }
    }
  }
}

std::vector<bool> SpatialNodalBeamBody::ErrorTestMask() const {
  std::vector<bool> mask(static_cast<size_t>(nv()), true);
  for (int i = 0; i < n_; ++i) {
    for (int c = 3; c < 6; ++c) mask[static_cast<size_t>(6 * i + c)] = false;
  }
  return mask;
}

Eigen::MatrixXd SpatialNodalBeamBody::AssemblyDirections(const Eigen::VectorXd& q) const {
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(nv(), 6);
  const Eigen::Vector3d p0 = q.head<3>();
  for (int i = 0; i < n_; ++i) {
    G.block<3, 3>(6 * i, 0).setIdentity();
    G.block<3, 3>(6 * i, 3) = -Skew(q.segment<3>(7 * i) - p0);     // omega x (x_i - x_0)
    G.block<3, 3>(6 * i + 3, 3) = NodeRotation(q, i).transpose();  // the inertial spin in the node frame
  }
  return G;
}

void SpatialNodalBeamBody::Displace(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& dv) const {
  for (int i = 0; i < n_; ++i) {
    q.segment<3>(7 * i) += dv.segment<3>(6 * i);
    const Eigen::Vector3d th = dv.segment<3>(6 * i + 3);
    const double angle = th.norm();
    if (angle > 0) SetQuaternion(q, i, (Quaternion(q, i) * Eigen::Quaterniond(Eigen::AngleAxisd(angle, th / angle))).normalized());
  }
}

void SpatialNodalBeamBody::AssemblyStep(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& step) const {
  const Eigen::Vector3d p0 = q.head<3>(), th = step.segment<3>(3);
  const double angle = th.norm();
  const Eigen::Quaterniond turn = angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, th / angle))
                                            : Eigen::Quaterniond::Identity();
  for (int i = 0; i < n_; ++i) {
    q.segment<3>(7 * i) = p0 + step.head<3>() + turn * (Eigen::Vector3d(q.segment<3>(7 * i)) - p0);
    SetQuaternion(q, i, (turn * Quaternion(q, i).normalized()).normalized());
  }
}

void SpatialNodalBeamBody::Turn(Eigen::Ref<Eigen::VectorXd> q, const Eigen::Vector3d& axis, double angle,
                                const Eigen::Vector3d& point) const {
  const Eigen::Quaterniond turn(Eigen::AngleAxisd(angle, axis.normalized()));
  for (int i = 0; i < n_; ++i) {
    q.segment<3>(7 * i) = turn * (Eigen::Vector3d(q.segment<3>(7 * i)) - point) + point;
    SetQuaternion(q, i, (turn * Quaternion(q, i).normalized()).normalized());
  }
}

Eigen::Vector3d SpatialNodalBeamBody::Energy(const BodyState& s, const Eigen::Vector3d& g) const {
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  e[0] = 0.5 * s.v.dot(MassTimes(s, s.v));
  for (int i = 0; i < n_; ++i) e[1] -= beam().node_mass_kg[i] * g.dot(s.q.segment<3>(7 * i));
  for (const auto& el : beam().spatial_elements) {
    e[2] += fem::ElementStrainEnergy(el, Pose(s.q, el.node_a), Pose(s.q, el.node_b));
  }
  return e;
}

void SpatialNodalBeamBody::StartTrajectory(long n_t, BodyTrajectory& bt) const {
  const NodalBeamModel& nb = beam();
  bt.name = name();
  bt.fingerprint = "";
  NodalBeamStates& st = bt.nodal;
  st.spatial = true;
  st.model_hash = nb.model_hash;
  st.node_ids = nb.node_ids;
  st.q.resize(n_t, nq());
  st.v.resize(n_t, nv());
  st.elements = nb.element_table;
  st.element_node_a.clear();
  st.element_node_b.clear();
  st.element_angles_rad.resize(0, 2);
  st.element_axes.resize(static_cast<long>(nb.spatial_elements.size()), 18);
  st.element_GJ_Nm2.resize(static_cast<long>(nb.spatial_elements.size()));
  for (size_t k = 0; k < nb.spatial_elements.size(); ++k) {
    const fem::SpatialCorotationalElement& e = nb.spatial_elements[k];
    st.element_node_a.push_back(nb.node_ids[static_cast<size_t>(e.node_a)]);
    st.element_node_b.push_back(nb.node_ids[static_cast<size_t>(e.node_b)]);
    st.element_GJ_Nm2[static_cast<long>(k)] = e.GJ_Nm2;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        st.element_axes(static_cast<long>(k), 3 * r + c) = e.axes_in_a(r, c);
        st.element_axes(static_cast<long>(k), 9 + 3 * r + c) = e.axes_in_b(r, c);
      }
    }
  }
}

void SpatialNodalBeamBody::RecordStep(long k, const BodyState& s, const Eigen::VectorXd&, const Eigen::Vector3d&,
                                      BodyTrajectory& bt) const {
  Eigen::VectorXd q = s.q;
  for (int i = 0; i < n_; ++i) SetQuaternion(q, i, Quaternion(q, i).normalized());  // stored unit
  bt.nodal.q.row(k) = q.transpose();
  bt.nodal.v.row(k) = s.v.transpose();
}

std::string SpatialNodalBeamBody::Describe() const {
  const NodalBeamModel& nb = beam();
  return "body '" + name() + "': spatial nodal beam, " + std::to_string(nb.spatial_elements.size()) +
         " co-rotational Euler-Bernoulli elements (" + std::to_string(n_) + " nodes, 6 dofs each), lumped mass " +
         FormatNumber(nb.node_mass_kg.sum()) + " kg, " +
         DampingDescription(nb) +
         ", from " + nb.model_path;
}

}  // namespace flexstress::sim
