// The multibody DAE: residual, Jacobian, consistent initial conditions, accelerations.
#include "sim/multibody_system.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include "common/format.h"
#include "common/error.h"

namespace flexstress::sim {
namespace {
std::string Sci(double v) { return FormatNumber(v, "%.3g"); }
}  // namespace

MultibodySystem::MultibodySystem(const MultibodyModel& model, Formulation f)
    : model_(model), f_(f), constraints_(model.joints, model.drivers, f) {
  for (const auto& b : model_.bodies) bodies_.emplace_back(&b, f);
  for (const auto& b : bodies_) {
    q_off_.push_back(nq_);
    v_off_.push_back(nv_);
    nq_ += b.nq();
    nv_ += b.nv();
  }
  active_.resize(static_cast<size_t>(constraints_.n_rows()));
  for (int r = 0; r < constraints_.n_rows(); ++r) active_[static_cast<size_t>(r)] = r;
  std::vector<bool> attached(bodies_.size(), false);
  for (const auto& j : model_.joints) {
    for (const auto& sd : j.side) {
      if (sd.body >= 0) attached[static_cast<size_t>(sd.body)] = true;
    }
  }
  for (const auto& l : model_.loads) attached[static_cast<size_t>(l.body)] = true;
  full_difference_.assign(static_cast<size_t>(nq_), true);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    if (model_.bodies[b].nodal_beam < 0 || attached[b]) continue;
    for (int k = 0; k < bodies_[b].nq(); ++k) full_difference_[static_cast<size_t>(q_off_[b] + k)] = false;
  }
}

Eigen::Matrix<double, 6, 1> MultibodySystem::ElementSlice(const NodalBeamModel& nb, const NodalElement& e,
                                                          const Eigen::Ref<const Eigen::VectorXd>& x, int base,
                                                          bool velocity) const {
  const auto& off = velocity ? v_off_ : q_off_;
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = x.segment<3>(base + off[static_cast<size_t>(nb.first_body + e.node_a)]);
  out.tail<3>() = x.segment<3>(base + off[static_cast<size_t>(nb.first_body + e.node_b)]);
  return out;
}

void MultibodySystem::AddBeamForces(const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dyn) const {
  for (const auto& nb : model_.beams) {
    for (const auto& e : nb.elements) {
      const Eigen::Matrix<double, 6, 1> f =
          ElementForce(e, nb.beta_s, ElementSlice(nb, e, y, 0, false), ElementSlice(nb, e, y, nq_, true));
      dyn.segment<3>(v_off_[static_cast<size_t>(nb.first_body + e.node_a)]) += f.head<3>();
      dyn.segment<3>(v_off_[static_cast<size_t>(nb.first_body + e.node_b)]) += f.tail<3>();
    }
  }
}

void MultibodySystem::AddBeamMass(Eigen::MatrixXd& M) const {
  // Velocities interpolated linearly along the element: consistent minus lumped is
  // (m/6) [-1 1; 1 -1] on each translation and (rho I L / 6) [-1 1; 1 -1] on the rotation. It
  // does not change the total mass, so gravity stays the lumped one.
  for (const auto& nb : model_.beams) {
    if (!nb.consistent_mass) continue;
    for (const auto& e : nb.elements) {
      const int a = v_off_[static_cast<size_t>(nb.first_body + e.node_a)];
      const int b = v_off_[static_cast<size_t>(nb.first_body + e.node_b)];
      for (int k = 0; k < 3; ++k) {
        const double w = (k < 2 ? e.mass_kg : e.rotary_kg_m2) / 6.0;
        M(a + k, a + k) -= w;
        M(b + k, b + k) -= w;
        M(a + k, b + k) += w;
        M(b + k, a + k) += w;
      }
    }
  }
}

std::vector<int> MultibodySystem::BodiesMovingWith(int b) const {
  const int beam = model_.bodies[static_cast<size_t>(b)].nodal_beam;
  if (beam < 0) return {b};
  const NodalBeamModel& nb = model_.beams[static_cast<size_t>(beam)];
  std::vector<int> out;
  for (int i = 0; i < nb.n_nodes(); ++i) out.push_back(nb.first_body + i);
  return out;
}

std::vector<bool> MultibodySystem::DifferentialMask() const {
  std::vector<bool> d(static_cast<size_t>(n()), false);
  std::fill(d.begin(), d.begin() + nq_ + nv_, true);
  // The rotation rates of nodal-beam nodes are fast variables slaved to their elements (rotary
  // inertia rho I L against stiffness 4 EI / L: 3e7 rad/s in the four-bar links). In IDA's error
  // test they cost 8800 error-test failures per simulated second at 60 rpm; left out (like the
  // multipliers) the stress changes by 4e-6 of its range at 1/15 of the time (docs/nodal-beams.md).
  // The rotations themselves stay in the test.
  for (size_t b = 0; b < bodies_.size(); ++b) {
    if (model_.bodies[b].nodal_beam >= 0) d[static_cast<size_t>(nq_ + v_off_[b] + 2)] = false;
  }
  return d;
}

std::vector<std::string> MultibodySystem::RedundantRows() const {
  std::vector<std::string> out;
  for (int r = 0; r < constraints_.n_rows(); ++r) {
    if (!std::binary_search(active_.begin(), active_.end(), r)) out.push_back(constraints_.RowLabel(r));
  }
  return out;
}

std::vector<BodyState> MultibodySystem::States(const Eigen::Ref<const Eigen::VectorXd>& y) const {
  std::vector<BodyState> s;
  s.reserve(bodies_.size());
  for (size_t b = 0; b < bodies_.size(); ++b) {
    s.push_back(bodies_[b].Evaluate(y.segment(q_off_[b], bodies_[b].nq()), y.segment(nq_ + v_off_[b], bodies_[b].nv())));
  }
  return s;
}

ConstraintEval MultibodySystem::Constraints(const std::vector<BodyState>& s, double t, bool with_c2) const {
  return constraints_.Evaluate(bodies_, s, v_off_, nv_, t, with_c2);
}

ConstraintEval MultibodySystem::Active(const ConstraintEval& all) const {
  if (static_cast<int>(active_.size()) == constraints_.n_rows()) return all;
  ConstraintEval e;
  const auto idx = Eigen::Map<const Eigen::VectorXi>(active_.data(), static_cast<long>(active_.size()));
  e.phi = all.phi(idx);
  e.phi_t = all.phi_t(idx);
  e.c2 = all.c2(idx);
  e.C = all.C(idx, Eigen::all);
  return e;
}

Eigen::MatrixXd MultibodySystem::MassMatrix(const std::vector<BodyState>& s) const {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nv_, nv_);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    M.block(v_off_[b], v_off_[b], bodies_[b].nv(), bodies_[b].nv()) = bodies_[b].MassMatrix(s[b]);
  }
  AddBeamMass(M);
  return M;
}

void MultibodySystem::LoadVector(const AppliedLoad& l, const BodyState& s, double t, Eigen::Vector3d& force,
                                 Eigen::Vector3d& torque) const {
  const Eigen::Vector3d d = (l.body_frame ? Eigen::Vector3d(s.A * l.direction) : l.direction) * l.history.Value(t);
  force = l.torque ? Eigen::Vector3d::Zero() : d;
  torque = l.torque ? d : Eigen::Vector3d::Zero();
}

Eigen::VectorXd MultibodySystem::Forces(const std::vector<BodyState>& s, double t) const {
  Eigen::VectorXd Q(nv_);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    Q.segment(v_off_[b], bodies_[b].nv()) = bodies_[b].Forces(s[b], model_.gravity_m_s2);
  }
  for (const auto& l : model_.loads) {
    Eigen::Vector3d F, M;
    const auto b = static_cast<size_t>(l.body);
    LoadVector(l, s[b], t, F, M);
    Q.segment(v_off_[b], bodies_[b].nv()) += bodies_[b].NodeLoad(s[b], l.node, F, M);
  }
  return Q;
}

void MultibodySystem::Residual(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                               const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r) const {
  const int nc = n_active_rows();
  const auto v = y.segment(nq_, nv_);
  const auto lambda = y.segment(nq_ + nv_, nc);
  const auto mu = y.segment(nq_ + nv_ + nc, nc);
  const std::vector<BodyState> s = States(y);
  const ConstraintEval c = Active(Constraints(s, t, false));
  const Eigen::VectorXd w = v + c.C.transpose() * mu;  // stabilised velocity
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const int nqb = bodies_[b].nq();
    r.segment(q_off_[b], nqb) =
        yp.segment(q_off_[b], nqb) - bodies_[b].PositionRate(y.segment(q_off_[b], nqb), w.segment(v_off_[b], bodies_[b].nv()));
  }
  r.segment(nq_, nv_) = MassMatrix(s) * yp.segment(nq_, nv_) + c.C.transpose() * lambda - Forces(s, t);
  AddBeamForces(y, r.segment(nq_, nv_));
  r.segment(nq_ + nv_, nc) = c.C * v + c.phi_t;
  r.segment(nq_ + nv_ + nc, nc) = c.phi;
}

void MultibodySystem::Jacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                               const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::MatrixXd> J) const {
  const int N = n(), nc = n_active_rows();
  J.setZero();
  Eigen::VectorXd r0(N), r1(N), yy = y;
  Residual(t, y, yp, r0);
  // Positions enter nonlinearly everywhere: forward differences of the whole residual, step
  // scaled to the value.
  for (int j = 0; j < nq_; ++j) {
    if (!full_difference_[static_cast<size_t>(j)]) continue;
    const double h = 1.5e-8 * std::max(std::abs(y[j]), 1.0);
    yy[j] = y[j] + h;
    Residual(t, yy, yp, r1);
    J.col(j) = (r1 - r0) / (yy[j] - y[j]);
    yy[j] = y[j];
  }
  const std::vector<BodyState> s = States(y);
  const ConstraintEval c = Active(Constraints(s, t, false));
  // Velocities: the kinematic rows (-T_q) and the velocity constraints (C) are linear in v, exact;
  // only the body's own forces (quadratic velocity, damping) need differences, body by body.
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const FloatingBody& body = bodies_[b];
    const auto qb = y.segment(q_off_[b], body.nq());
    const Eigen::VectorXd vb = y.segment(nq_ + v_off_[b], body.nv());
    const Eigen::VectorXd f0 = body.Forces(s[b], model_.gravity_m_s2);
    for (int k = 0; k < body.nv(); ++k) {
      const int col = nq_ + v_off_[b] + k;
      J.block(q_off_[b], col, body.nq(), 1) = -body.PositionRate(qb, Eigen::VectorXd::Unit(body.nv(), k));
      Eigen::VectorXd v1 = vb;
      const double h = 1.5e-8 * std::max(std::abs(vb[k]), 1.0);
      v1[k] += h;
      const Eigen::VectorXd f1 = body.Forces(body.Evaluate(qb, v1), model_.gravity_m_s2);
      J.block(nq_ + v_off_[b], col, body.nv(), 1) = -(f1 - f0) / (v1[k] - vb[k]);
      J.block(nq_ + nv_, col, nc, 1) = c.C.col(v_off_[b] + k);
    }
  }
  // Multipliers and derivatives enter linearly: exact columns.
  J.block(nq_, nq_ + nv_, nv_, nc) = c.C.transpose();
  for (int k = 0; k < nc; ++k) {
    const Eigen::VectorXd w = c.C.row(k).transpose();
    for (size_t b = 0; b < bodies_.size(); ++b) {
      const int nqb = bodies_[b].nq();
      J.block(q_off_[b], nq_ + nv_ + nc + k, nqb, 1) =
          -bodies_[b].PositionRate(y.segment(q_off_[b], nqb), w.segment(v_off_[b], bodies_[b].nv()));
    }
  }
  // Nodal-beam elements: their forces depend on the coordinates of their two nodes only, so the
  // columns left out above get element-local differences, and the damping term is exact in v.
  for (const auto& nb : model_.beams) {
    for (const auto& e : nb.elements) {
      const Eigen::Matrix<double, 6, 1> qe = ElementSlice(nb, e, y, 0, false), ve = ElementSlice(nb, e, y, nq_, true);
      const std::array<int, 2> body = {nb.first_body + e.node_a, nb.first_body + e.node_b};
      const Eigen::Matrix<double, 6, 1> f0 = ElementForce(e, nb.beta_s, qe, ve);
      const Eigen::Matrix<double, 6, 6> D = ElementDamping(e, nb.beta_s, qe);
      for (int k = 0; k < 6; ++k) {
        const int qcol = q_off_[static_cast<size_t>(body[static_cast<size_t>(k / 3)])] + k % 3;
        const int vcol = nq_ + v_off_[static_cast<size_t>(body[static_cast<size_t>(k / 3)])] + k % 3;
        for (int side = 0; side < 2; ++side) {
          J.block<3, 1>(nq_ + v_off_[static_cast<size_t>(body[static_cast<size_t>(side)])], vcol) += D.block<3, 1>(3 * side, k);
        }
        if (full_difference_[static_cast<size_t>(qcol)]) continue;
        Eigen::Matrix<double, 6, 1> q1 = qe;
        const double h = 1.5e-8 * std::max(std::abs(qe[k]), 1.0);
        q1[k] += h;
        const Eigen::Matrix<double, 6, 1> df = (ElementForce(e, nb.beta_s, q1, ve) - f0) / (q1[k] - qe[k]);
        for (int side = 0; side < 2; ++side) {
          J.block<3, 1>(nq_ + v_off_[static_cast<size_t>(body[static_cast<size_t>(side)])], qcol) += df.segment<3>(3 * side);
        }
      }
    }
  }
  J.topLeftCorner(nq_, nq_).diagonal().array() += cj;
  J.block(nq_, nq_, nv_, nv_) += cj * MassMatrix(s);
}

Dynamics MultibodySystem::Solve(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const {
  Dynamics d;
  d.states = States(y);
  const ConstraintEval all = Constraints(d.states, t, true);
  const ConstraintEval c = Active(all);
  const int nc = n_active_rows();
  const auto v = y.segment(nq_, nv_);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv_ + nc, nv_ + nc);
  K.topLeftCorner(nv_, nv_) = MassMatrix(d.states);
  K.block(0, nv_, nv_, nc) = c.C.transpose();
  K.block(nv_, 0, nc, nv_) = c.C;
  Eigen::VectorXd rhs(nv_ + nc);
  rhs.head(nv_) = Forces(d.states, t);
  {
    Eigen::VectorXd internal = Eigen::VectorXd::Zero(nv_);
    AddBeamForces(y, internal);
    rhs.head(nv_) -= internal;
  }
  rhs.tail(nc) = -c.c2;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
  if (!lu.isInvertible()) {
    throw NumericalError(model_.file + ": at t = " + Sci(t) +
                         " s the equations of motion are singular: a body has no mass or inertia about a direction "
                         "that no joint constrains, or the mechanism is locked, or constraint rows found redundant at the start are "
                         "not redundant here (a spatial model of a planar mechanism assembled at a dead-centre position: "
                         "start it elsewhere or use the planar formulation)");
  }
  const Eigen::VectorXd x = lu.solve(rhs);
  d.v_dot = x.head(nv_);
  d.lambda = Eigen::VectorXd::Zero(constraints_.n_rows());
  for (int k = 0; k < nc; ++k) d.lambda[active_[static_cast<size_t>(k)]] = x[nv_ + k];
  d.position_residual = all.phi.size() ? all.phi.cwiseAbs().maxCoeff() : 0.0;
  d.velocity_residual = all.phi.size() ? (all.C * v + all.phi_t).cwiseAbs().maxCoeff() : 0.0;
  return d;
}

void MultibodySystem::JointReaction(const Dynamics& d, int joint, int side, double t, Eigen::Vector3d& force,
                                    Eigen::Vector3d& moment) const {
  constraints_.Reaction(bodies_, d.states, joint, side, d.lambda, t, force, moment);
}

Eigen::Vector3d MultibodySystem::Energy(const Eigen::Ref<const Eigen::VectorXd>& y) const {
  const std::vector<BodyState> s = States(y);
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (size_t b = 0; b < bodies_.size(); ++b) {
    e[0] += bodies_[b].KineticEnergy(s[b]);
    e[1] += bodies_[b].GravityPotential(s[b], model_.gravity_m_s2);
    e[2] += bodies_[b].StrainEnergy(s[b]);
  }
  for (const auto& nb : model_.beams) {
    for (const auto& el : nb.elements) e[2] += ElementStrainEnergy(el, ElementSlice(nb, el, y, 0, false));
  }
  if (!model_.beams.empty()) {
    Eigen::MatrixXd dM = Eigen::MatrixXd::Zero(nv_, nv_);
    AddBeamMass(dM);
    const auto v = y.segment(nq_, nv_);
    e[0] += 0.5 * v.dot(dM * v);
  }
  return e;
}

double MultibodySystem::ConstraintConditioning(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                               int* weakest_row) const {
  const ConstraintEval c = Active(Constraints(States(y), t, false));
  if (c.C.rows() == 0) return 1.0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(c.C, Eigen::ComputeFullU);
  const auto& sv = svd.singularValues();
  if (weakest_row) {
    const long last = std::min(c.C.rows(), c.C.cols()) - 1;
    Eigen::Index k = 0;
    svd.matrixU().col(last).cwiseAbs().maxCoeff(&k);
    *weakest_row = active_[static_cast<size_t>(k)];
  }
  const double smax = sv[0];
  const double smin = c.C.rows() > c.C.cols() ? 0.0 : sv[sv.size() - 1];
  return smax > 0 ? smin / smax : 0.0;
}

Eigen::MatrixXd MultibodySystem::AssemblyBasis(const Eigen::VectorXd& q) const {
  std::vector<Eigen::VectorXd> cols;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    if (model_.bodies[b].nodal_beam >= 0) continue;
    for (int k = 0; k < bodies_[b].nv() - bodies_[b].n_modes(); ++k) cols.push_back(Eigen::VectorXd::Unit(nv_, v_off_[b] + k));
  }
  // A nodal beam (planar) moves as a whole: translations, and a turn about its first node.
  for (const auto& nb : model_.beams) {
    const Eigen::Vector2d p0 = q.segment<2>(q_off_[static_cast<size_t>(nb.first_body)]);
    Eigen::VectorXd tx = Eigen::VectorXd::Zero(nv_), ty = tx, turn = tx;
    for (int i = 0; i < nb.n_nodes(); ++i) {
      const auto b = static_cast<size_t>(nb.first_body + i);
      const Eigen::Vector2d d = q.segment<2>(q_off_[b]) - p0;
      tx[v_off_[b]] = 1.0;
      ty[v_off_[b] + 1] = 1.0;
      turn.segment<3>(v_off_[b]) << -d.y(), d.x(), 1.0;
    }
    cols.insert(cols.end(), {tx, ty, turn});
  }
  Eigen::MatrixXd G(nv_, static_cast<long>(cols.size()));
  for (size_t k = 0; k < cols.size(); ++k) G.col(static_cast<long>(k)) = cols[k];
  return G;
}

void MultibodySystem::AlignDrivenBodies(double t, Eigen::VectorXd& q) const {
  // Turn the body on side 1 (or, if that is ground, side 0) of each driven revolute joint about
  // the joint so that the guess already has the driver's initial angle (the user gives the crank
  // angle once, in the driver).
  for (const auto& d : constraints_.drivers()) {
    const JointModel& j = constraints_.joints()[static_cast<size_t>(d.joint)];
    if (j.type != JointType::kRevolute) continue;
    const bool turn_side1 = j.side[1].body >= 0;
    const int b = turn_side1 ? j.side[1].body : j.side[0].body;
    if (b < 0) continue;
    Eigen::VectorXd qv = Eigen::VectorXd::Zero(nq_ + nv_);
    qv.head(nq_) = q;
    const std::vector<BodyState> s = States(qv);
    Eigen::Vector3d axis, point;
    double turn = std::remainder(d.motion.Value(t) - constraints_.RelativeAngle(bodies_, s, d.joint, &axis, &point),
                                 2 * M_PI);
    if (!turn_side1) turn = -turn;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(turn, axis).toRotationMatrix();
    for (const int moving : BodiesMovingWith(b)) {
      const BodyState& st = s[static_cast<size_t>(moving)];
      const auto& body = bodies_[static_cast<size_t>(moving)];
      Eigen::VectorXd dx = Eigen::VectorXd::Zero(body.nv());
      dx.head<3>() = R * (st.r - point) + point - st.r;
      if (body.formulation() == Formulation::kPlanar) {
        dx[2] = turn * axis.z();
      } else {
        dx.segment<3>(3) = st.A.transpose() * axis * turn;
      }
      body.Displace(q.segment(q_off_[static_cast<size_t>(moving)], body.nq()), dx);
    }
  }
}

void MultibodySystem::CheckAssembly(double t, const Eigen::VectorXd& q) const {
  Eigen::VectorXd qv = Eigen::VectorXd::Zero(nq_ + nv_);
  qv.head(nq_) = q;
  const std::vector<BodyState> s = States(qv);
  // sin(angle - f) = 0 has a second root half a turn away: refuse it rather than run the
  // mechanism from the wrong position.
  for (const auto& d : constraints_.drivers()) {
    const JointModel& j = constraints_.joints()[static_cast<size_t>(d.joint)];
    if (j.type != JointType::kRevolute) continue;
    const double err = std::remainder(constraints_.RelativeAngle(bodies_, s, d.joint) - d.motion.Value(t), 2 * M_PI);
    if (std::abs(err) > 1e-6) {
      throw InputError(model_.file + ": driver '" + d.name + "': the assembly closed the loop with joint '" + j.name +
                       "' turned " + Sci(err * 180 / M_PI) + " deg away from the driver's initial angle; give the "
                       "bodies initial angles (angle_deg) closer to the intended position");
    }
  }
  // The orientation rows (x0 . y1 = 0, z0 . x1 = z0 . y1 = 0) also hold with a frame turned over.
  for (int j = 0; j < static_cast<int>(constraints_.joints().size()); ++j) {
    const JointModel& jm = constraints_.joints()[static_cast<size_t>(j)];
    const Eigen::Vector2d al = constraints_.FrameAlignment(bodies_, s, j);
    const bool holds_x = jm.type == JointType::kFixed || jm.type == JointType::kPrismatic;
    const bool holds_z = f_ == Formulation::kSpatial && jm.type != JointType::kSpherical;
    if ((holds_x && al[0] < 0) || (holds_z && al[1] < 0)) {
      throw InputError(model_.file + ": joint '" + jm.name + "': the assembly closed it with its two joint frames " +
                       (holds_x && al[0] < 0 ? "pointing opposite ways (ref1 against ref2)" : "with opposite axes") +
                       "; check axis1/ref1 and axis2/ref2, or the bodies' initial angles");
    }
  }
}

void MultibodySystem::Assemble(double t, Eigen::VectorXd& q) const {
  // The assembly moves the bodies rigidly (modal coordinates stay 0, nodal beams undeformed).
  double scale = 1.0;
  for (const auto& b : model_.bodies) {
    if (b.node_xyz_m.size()) scale = std::max(scale, b.node_xyz_m.cwiseAbs().maxCoeff());
  }
  const double tol = 1e-12 * scale;
  Eigen::VectorXd y = Eigen::VectorXd::Zero(nq_ + nv_);
  ConstraintEval c;
  for (int it = 0; it < 60; ++it) {
    y.head(nq_) = q;
    c = Constraints(States(y), t, false);
    if (c.phi.size() == 0 || c.phi.cwiseAbs().maxCoeff() < tol) return;
    const Eigen::MatrixXd G = AssemblyBasis(q);
    const Eigen::VectorXd dx_r = (c.C * G).completeOrthogonalDecomposition().solve(-c.phi);
    const Eigen::VectorXd dx = G * dx_r;
    for (size_t b = 0; b < bodies_.size(); ++b) {
      if (model_.bodies[b].nodal_beam >= 0) continue;
      bodies_[b].Displace(q.segment(q_off_[b], bodies_[b].nq()), dx.segment(v_off_[b], bodies_[b].nv()));
    }
    // A nodal beam's step is a finite rigid motion, applied exactly: the linear one of G would
    // stretch the beam by (turn^2 / 2) times its length.
    for (size_t k = 0; k < model_.beams.size(); ++k) {
      const NodalBeamModel& nb = model_.beams[k];
      const Eigen::Vector3d step = dx_r.segment<3>(dx_r.size() - 3 * static_cast<long>(model_.beams.size() - k));
      const Eigen::Vector2d p0 = q.segment<2>(q_off_[static_cast<size_t>(nb.first_body)]);
      const Eigen::Rotation2Dd R(step[2]);
      for (int i = 0; i < nb.n_nodes(); ++i) {
        auto qi = q.segment<3>(q_off_[static_cast<size_t>(nb.first_body + i)]);
        qi.head<2>() = p0 + step.head<2>() + R * (Eigen::Vector2d(qi.head<2>()) - p0);
        qi[2] += step[2];
      }
    }
  }
  Eigen::Index worst = 0;
  const double res = c.phi.cwiseAbs().maxCoeff(&worst);
  throw InputError(model_.file + ": the initial configuration cannot be assembled: after 60 Newton corrections of "
                   "the given body positions, " + constraints_.RowLabel(static_cast<int>(worst)) + " is still off by " +
                   Sci(res) + " (m or rad). Check the link lengths, the joint nodes and the initial positions and "
                   "angles of the bodies.");
}

void MultibodySystem::InitialConditions(double t, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
  Eigen::VectorXd q(nq_), v(nv_);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    q.segment(q_off_[b], bodies_[b].nq()) = bodies_[b].InitialPositions();
    v.segment(v_off_[b], bodies_[b].nv()) = bodies_[b].InitialVelocities();
  }
  active_.clear();
  for (int r = 0; r < constraints_.n_rows(); ++r) active_.push_back(r);
  AlignDrivenBodies(t, q);
  Assemble(t, q);
  CheckAssembly(t, q);
  // Independent rows at the assembled configuration: column-pivoted QR of C^T.
  Eigen::VectorXd qv(nq_ + nv_);
  qv << q, v;
  const ConstraintEval all = Constraints(States(qv), t, false);
  if (all.C.rows() > 0) {
    Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(all.C.transpose());
    // Relative to the largest pivot. Mode shapes from a 3D eigensolve carry round-off of ~1e-12 of
    // their largest entry in components that are zero in exact arithmetic (measured: y rotations
    // of 1e-10 against z rotations of 180); at 1e-10 that noise made a redundant row look
    // independent and the equations singular.
    qr.setThreshold(1e-8);
    const long rank = qr.rank();
    active_.clear();
    for (long k = 0; k < rank; ++k) active_.push_back(qr.colsPermutation().indices()[k]);
    std::sort(active_.begin(), active_.end());
    // A driver's row found dependent means its motion is already fixed by other joints: the driver
    // would be ignored (or fight a joint), not a harmless redundancy.
    for (int r = 0; r < constraints_.n_rows(); ++r) {
      if (std::binary_search(active_.begin(), active_.end(), r)) continue;
      if (constraints_.IsDriverRow(r) || all.phi_t[r] != 0.0) {
        throw InputError(model_.file + ": " + constraints_.RowLabel(r) +
                         " is not independent of the other joints: the joints already fix the motion it prescribes "
                         "(remove the driver or a joint)");
      }
    }
  }
  // Velocities: minimum-norm correction of the guessed rigid-body velocities onto
  // C v + phi_t = 0. Modal velocities stay zero: a correction there would start a high
  // (e.g. axial) mode ringing at the first step.
  const ConstraintEval c = Active(all);
  if (c.C.rows() > 0) {
    const Eigen::MatrixXd G = AssemblyBasis(q);
    v += G * (c.C * G).completeOrthogonalDecomposition().solve(-(c.C * v + c.phi_t));
    // A row that only modal velocities can meet (rare): correct those too, rather than start IDA
    // from an inconsistent state.
    const Eigen::VectorXd rest = c.C * v + c.phi_t;
    if (rest.cwiseAbs().maxCoeff() > 1e-12 * std::max(1.0, v.cwiseAbs().maxCoeff())) {
      v += c.C.completeOrthogonalDecomposition().solve(-rest);
    }
  }
  y = Eigen::VectorXd::Zero(n());
  y.head(nq_) = q;
  y.segment(nq_, nv_) = v;
  Reinitialise(t, y, yp);
}

void MultibodySystem::Reinitialise(double t, Eigen::VectorXd& y, Eigen::VectorXd& yp) const {
  const int nc = n_active_rows();
  const Dynamics d = Solve(t, y);
  yp = Eigen::VectorXd::Zero(n());
  for (size_t b = 0; b < bodies_.size(); ++b) {
    yp.segment(q_off_[b], bodies_[b].nq()) =
        bodies_[b].PositionRate(y.segment(q_off_[b], bodies_[b].nq()), y.segment(nq_ + v_off_[b], bodies_[b].nv()));
  }
  yp.segment(nq_, nv_) = d.v_dot;
  for (int k = 0; k < nc; ++k) y[nq_ + nv_ + k] = d.lambda[active_[static_cast<size_t>(k)]];
  y.segment(nq_ + nv_ + nc, nc).setZero();
}

}  // namespace flexstress::sim
