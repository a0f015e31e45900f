// Floating-frame kinematics and generalised forces of one body.
#include "sim/floating_body.h"

#include <cmath>

#include <Eigen/Geometry>

namespace flexstress::sim {

int BodyModel::NodeIndex(std::int64_t id) const {
  for (size_t k = 0; k < node_ids.size(); ++k) {
    if (node_ids[k] == id) return static_cast<int>(k);
  }
  return -1;
}

FloatingBody::FloatingBody(const BodyModel* model, Formulation f) : model_(model), f_(f), m_(model->n_modes()) {}

Eigen::VectorXd FloatingBody::InitialPositions() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(nq());
  const Eigen::Matrix3d& R = model_->rotation;
  if (f_ == Formulation::kPlanar) {
    q.head<2>() = model_->position_m.head<2>();
    q[2] = std::atan2(R(1, 0), R(0, 0));
  } else {
    q.head<3>() = model_->position_m;
    const Eigen::Quaterniond p(R);
    q.segment<4>(3) << p.w(), p.x(), p.y(), p.z();
  }
  return q;
}

Eigen::VectorXd FloatingBody::InitialVelocities() const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(nv());
  if (f_ == Formulation::kPlanar) {
    v.head<2>() = model_->velocity_m_s.head<2>();
    v[2] = model_->angular_velocity_rad_s.z();
  } else {
    v.head<3>() = model_->velocity_m_s;
    v.segment<3>(3) = model_->rotation.transpose() * model_->angular_velocity_rad_s;  // body frame
  }
  return v;
}

BodyState FloatingBody::Evaluate(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& v) const {
  BodyState s;
  s.T = Eigen::MatrixXd::Zero(6 + m_, nv());
  if (f_ == Formulation::kPlanar) {
    const double c = std::cos(q[2]), sn = std::sin(q[2]);
    s.r = {q[0], q[1], 0.0};
    s.A << c, -sn, 0, sn, c, 0, 0, 0, 1;
    s.omega = {0.0, 0.0, v[2]};
    s.T.block<2, 2>(0, 0) = s.A.topLeftCorner<2, 2>().transpose();
    s.T(5, 2) = 1.0;
    s.a = q.tail(m_);
  } else {
    s.r = q.head<3>();
    // Only the direction of p matters: its length is not constrained and may drift harmlessly.
    s.A = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
    s.omega = v.segment<3>(3);
    s.T.block<3, 3>(0, 0) = s.A.transpose();
    s.T.block<3, 3>(3, 3).setIdentity();
    s.a = q.tail(m_);
  }
  s.T.bottomRightCorner(m_, m_).setIdentity();
  s.ad = v.tail(m_);
  s.nu = s.T * v;
  return s;
}

Eigen::VectorXd FloatingBody::PositionRate(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::VectorXd& w) const {
  if (f_ == Formulation::kPlanar) return w;
  Eigen::VectorXd qd(nq());
  qd.head<3>() = w.head<3>();
  // p' = 1/2 p (x) (0, omega_body)
  const double p0 = q[3];
  const Eigen::Vector3d e = q.segment<3>(4), om = w.segment<3>(3);
  qd[3] = -0.5 * e.dot(om);
  qd.segment<3>(4) = 0.5 * (p0 * om + e.cross(om));
  qd.tail(m_) = w.tail(m_);
  return qd;
}

void FloatingBody::Displace(Eigen::Ref<Eigen::VectorXd> q, const Eigen::VectorXd& dx) const {
  if (f_ == Formulation::kPlanar) {
    q += dx;
    return;
  }
  q.head<3>() += dx.head<3>();
  const Eigen::Vector3d th = dx.segment<3>(3);
  const double angle = th.norm();
  Eigen::Quaterniond p(q[3], q[4], q[5], q[6]);
  if (angle > 0) p = p * Eigen::Quaterniond(Eigen::AngleAxisd(angle, th / angle));
  p.normalize();
  q.segment<4>(3) << p.w(), p.x(), p.y(), p.z();
  q.tail(m_) += dx.tail(m_);
}

PointKinematics FloatingBody::Point(const BodyState& s, int node) const {
  const Eigen::Vector3d s0 = model_->node_xyz_m.row(node).transpose();
  const Eigen::MatrixXd phi = Phi(node);
  const Eigen::Vector3d u = s0 + phi * s.a;
  Eigen::MatrixXd L(3, 6 + m_);
  L << Eigen::Matrix3d::Identity(), -Skew(u), phi;
  PointKinematics k;
  k.value = s.r + s.A * u;
  k.J = s.A * L * s.T;
  const Eigen::Vector3d phi_ad = phi * s.ad;
  k.bias = s.A * (s.omega.cross(s.omega.cross(u)) + 2 * s.omega.cross(phi_ad));
  k.rate = s.A * (L * s.nu);
  return k;
}

PointKinematics FloatingBody::Vector(const BodyState& s, int node, const Eigen::Vector3d& e) const {
  const Eigen::MatrixXd psi = Psi(node);
  const Eigen::Vector3d psi_a = psi * s.a, psi_ad = psi * s.ad;
  const Eigen::Vector3d e_hat = e + psi_a.cross(e);
  Eigen::MatrixXd L(3, 6 + m_);
  L << Eigen::Matrix3d::Zero(), -Skew(e_hat), -Skew(e) * psi;
  PointKinematics k;
  k.value = s.A * e_hat;
  k.J = s.A * L * s.T;
  k.bias = s.A * (s.omega.cross(s.omega.cross(e_hat)) + 2 * s.omega.cross(psi_ad.cross(e)));
  k.rate = s.A * (L * s.nu);
  return k;
}

Eigen::MatrixXd FloatingBody::MassMatrix(const BodyState& s) const {
  return s.T.transpose() * model_->inertia.MassMatrix(s.a) * s.T;
}

Eigen::VectorXd FloatingBody::Forces(const BodyState& s, const Eigen::Vector3d& gravity_inertial) const {
  const InertiaInvariants& in = model_->inertia;
  Eigen::VectorXd Q = s.T.transpose() * (in.Gravity(s.A.transpose() * gravity_inertial, s.a) -
                                         in.QuadraticVelocity(s.omega, s.a, s.ad));
  const Eigen::VectorXd& w = model_->omega_rad_s;
  Q.tail(m_) -= w.head(m_).cwiseAbs2().cwiseProduct(s.a) +
                (2.0 * model_->damping_ratio.head(m_).cwiseProduct(w.head(m_))).cwiseProduct(s.ad);
  return Q;
}

Eigen::VectorXd FloatingBody::NodeLoad(const BodyState& s, int node, const Eigen::Vector3d& force,
                                       const Eigen::Vector3d& torque) const {
  const Eigen::Vector3d F = s.A.transpose() * force, M = s.A.transpose() * torque;
  const Eigen::MatrixXd phi = Phi(node);
  const Eigen::Vector3d u = model_->node_xyz_m.row(node).transpose() + phi * s.a;
  Eigen::VectorXd Qb(6 + m_);
  Qb.head<3>() = F;
  Qb.segment<3>(3) = u.cross(F) + M;
  Qb.tail(m_) = phi.transpose() * F + Psi(node).transpose() * M;
  return s.T.transpose() * Qb;
}

double FloatingBody::KineticEnergy(const BodyState& s) const { return model_->inertia.KineticEnergy(s.nu, s.a); }

double FloatingBody::GravityPotential(const BodyState& s, const Eigen::Vector3d& g) const {
  const InertiaInvariants& in = model_->inertia;
  return -g.dot(in.mass_kg * s.r + s.A * in.FirstMoment(s.a));
}

double FloatingBody::StrainEnergy(const BodyState& s) const {
  return 0.5 * model_->omega_rad_s.head(m_).cwiseAbs2().dot(s.a.cwiseAbs2());
}

Eigen::Vector4d FloatingBody::Orientation(const BodyState& s) const {
  const Eigen::Quaterniond p(s.A);
  return {p.w(), p.x(), p.y(), p.z()};
}

}  // namespace flexstress::sim
