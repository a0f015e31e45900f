// The multibody DAE: residual, Jacobian, accelerations and multipliers.
#include "sim/dynamics/multibody_system.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "common/error.h"
#include "common/format.h"

namespace flexstress::sim {

RowSelection RowSelection::All(int n_rows) {
  std::vector<int> all(static_cast<size_t>(n_rows));
  for (int r = 0; r < n_rows; ++r) all[static_cast<size_t>(r)] = r;
  return RowSelection(std::move(all), n_rows);
}

RowSelection::RowSelection(std::vector<int> active, int n_rows) : active_(std::move(active)), n_rows_(n_rows) {}

bool RowSelection::IsActive(int row) const { return std::binary_search(active_.begin(), active_.end(), row); }

MultibodySystem::MultibodySystem(const MultibodyModel& model, Formulation f)
    : MultibodySystem(model, f, RowSelection::All(ConstraintSet(model.joints, model.drivers, f).n_rows())) {}

MultibodySystem::MultibodySystem(const MultibodyModel& model, Formulation f, RowSelection rows)
    : model_(model), f_(f), constraints_(model.joints, model.drivers, f), rows_(std::move(rows)) {
  for (const auto& b : model_.bodies) {
    bodies_.push_back(MakeBody(b, f));
    sparse_ = sparse_ || b.kind == BodyKind::kNodalBeam;
  }
  for (const auto& b : bodies_) {
    q_off_.push_back(nq_);
    v_off_.push_back(nv_);
    nq_ += b->nq();
    nv_ += b->nv();
  }
  // The nodes each body is attached at by joints and by loads.
  std::vector<std::vector<int>> joint_nodes(bodies_.size()), load_nodes(bodies_.size());
  for (const auto& j : model_.joints) {
    for (const auto& sd : j.side) {
      if (sd.body >= 0) joint_nodes[static_cast<size_t>(sd.body)].push_back(sd.node);
    }
  }
  for (const auto& l : model_.loads) load_nodes[static_cast<size_t>(l.body)].push_back(l.node);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const std::vector<bool> whole = bodies_[b]->WholeResidualColumns(joint_nodes[b], load_nodes[b]);
    full_difference_.insert(full_difference_.end(), whole.begin(), whole.end());
  }
}

std::vector<bool> MultibodySystem::DifferentialMask() const {
  std::vector<bool> d(static_cast<size_t>(n()), false);
  std::fill(d.begin(), d.begin() + nq_, true);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const std::vector<bool> mask = bodies_[b]->ErrorTestMask();
    std::copy(mask.begin(), mask.end(), d.begin() + nq_ + v_off_[b]);
  }
  return d;
}

std::vector<std::string> MultibodySystem::RedundantRows() const {
  std::vector<std::string> out;
  for (int r = 0; r < constraints_.n_rows(); ++r) {
    if (!rows_.IsActive(r)) out.push_back(constraints_.RowLabel(r));
  }
  return out;
}

Eigen::VectorXd MultibodySystem::InitialPositions() const {
  Eigen::VectorXd q(nq_);
  for (size_t b = 0; b < bodies_.size(); ++b) q.segment(q_off_[b], bodies_[b]->nq()) = bodies_[b]->InitialPositions();
  return q;
}

Eigen::VectorXd MultibodySystem::InitialVelocities() const {
  Eigen::VectorXd v(nv_);
  for (size_t b = 0; b < bodies_.size(); ++b) v.segment(v_off_[b], bodies_[b]->nv()) = bodies_[b]->InitialVelocities();
  return v;
}

std::vector<BodyState> MultibodySystem::States(const Eigen::Ref<const Eigen::VectorXd>& y) const {
  std::vector<BodyState> s;
  s.reserve(bodies_.size());
  for (size_t b = 0; b < bodies_.size(); ++b) {
    s.push_back(bodies_[b]->Evaluate(y.segment(q_off_[b], bodies_[b]->nq()), y.segment(nq_ + v_off_[b], bodies_[b]->nv())));
  }
  return s;
}

std::vector<BodyState> MultibodySystem::States(const Eigen::Ref<const Eigen::VectorXd>& y,
                                               const Eigen::Ref<const Eigen::VectorXd>& yp) const {
  std::vector<BodyState> s = States(y);
  for (size_t b = 0; b < bodies_.size(); ++b) s[b].v_dot = yp.segment(nq_ + v_off_[b], bodies_[b]->nv());
  return s;
}

ConstraintEval MultibodySystem::AllConstraints(const std::vector<BodyState>& s, double t, bool with_c2) const {
  return constraints_.Evaluate(bodies_, s, v_off_, nv_, t, with_c2);
}

ConstraintEval MultibodySystem::Active(const ConstraintEval& all) const {
  if (rows_.n_active() == rows_.n_rows()) return all;
  ConstraintEval e;
  const auto idx = Eigen::Map<const Eigen::VectorXi>(rows_.active().data(), rows_.n_active());
  e.phi = all.phi(idx);
  e.phi_t = all.phi_t(idx);
  e.c2 = all.c2(idx);
  e.C = all.C(idx, Eigen::all);
  return e;
}

Eigen::MatrixXd MultibodySystem::MassMatrix(const std::vector<BodyState>& s, bool effective) const {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(nv_, nv_);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    auto block = M.block(v_off_[b], v_off_[b], bodies_[b]->nv(), bodies_[b]->nv());
    block = bodies_[b]->MassMatrix(s[b]);
    if (!effective) continue;
    const Eigen::MatrixXd dQ = bodies_[b]->ForceAccelerationJacobian(s[b], model_.gravity_m_s2);
    if (dQ.size()) block -= dQ;
  }
  return M;
}

void MultibodySystem::LoadVector(const AppliedLoad& l, const BodyState& s, double t, Eigen::Vector3d& force,
                                 Eigen::Vector3d& torque) const {
  const Body& body = *bodies_[static_cast<size_t>(l.body)];
  const Eigen::Vector3d d = (l.body_frame ? Eigen::Vector3d(body.LoadFrame(s, l.node) * l.direction) : l.direction) *
                            l.history.Value(t);
  force = l.torque ? Eigen::Vector3d::Zero() : d;
  torque = l.torque ? d : Eigen::Vector3d::Zero();
}

Eigen::VectorXd MultibodySystem::Forces(const std::vector<BodyState>& s, double t) const {
  Eigen::VectorXd Q(nv_);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    Q.segment(v_off_[b], bodies_[b]->nv()) = bodies_[b]->Forces(s[b], model_.gravity_m_s2);
  }
  for (const auto& l : model_.loads) {
    Eigen::Vector3d F, M;
    const auto b = static_cast<size_t>(l.body);
    LoadVector(l, s[b], t, F, M);
    Q.segment(v_off_[b], bodies_[b]->nv()) += bodies_[b]->NodeLoad(s[b], l.node, F, M);
  }
  return Q;
}

void MultibodySystem::Residual(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                               const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r) const {
  const int nc = n_active_rows();
  const auto v = y.segment(nq_, nv_);
  const auto lambda = y.segment(nq_ + nv_, nc);
  const auto mu = y.segment(nq_ + nv_ + nc, nc);
  const std::vector<BodyState> s = States(y, yp);
  const ConstraintEval c = Active(AllConstraints(s, t, false));
  const Eigen::VectorXd w = v + c.C.transpose() * mu;  // stabilised velocity
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const int nqb = bodies_[b]->nq();
    r.segment(q_off_[b], nqb) = yp.segment(q_off_[b], nqb) -
                                bodies_[b]->PositionRate(y.segment(q_off_[b], nqb), w.segment(v_off_[b], bodies_[b]->nv()));
  }
  // Forces(s) holds a stiffened body's v'-dependent part, so the plain mass multiplies v' here.
  Eigen::VectorXd inertia(nv_);
  for (size_t b = 0; b < bodies_.size(); ++b) {
    inertia.segment(v_off_[b], bodies_[b]->nv()) = bodies_[b]->MassTimes(s[b], yp.segment(nq_ + v_off_[b], bodies_[b]->nv()));
  }
  r.segment(nq_, nv_) = inertia + c.C.transpose() * lambda - Forces(s, t);
  r.segment(nq_ + nv_, nc) = c.C * v + c.phi_t;
  r.segment(nq_ + nv_ + nc, nc) = c.phi;
}

void MultibodySystem::ConstraintResidual(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                         Eigen::Ref<Eigen::VectorXd> r) const {
  const int nc = n_active_rows();
  const ConstraintEval c = Active(AllConstraints(States(y), t, false));
  r.head(nc) = c.C * y.segment(nq_, nv_) + c.phi_t;
  r.tail(nc) = c.phi;
}

void MultibodySystem::Jacobian(double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& y,
                               const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::MatrixXd> J) const {
  const int N = n(), nc = n_active_rows();
  J.setZero();
  Eigen::VectorXd r0(N), r1(N), yy = y;
  Residual(t, y, yp, r0);
  // Positions that reach joints, loads or the mass matrix: forward differences of the whole
  // residual, step scaled to the value.
  for (int j = 0; j < nq_; ++j) {
    if (!full_difference_[static_cast<size_t>(j)]) continue;
    const double h = 1.5e-8 * std::max(std::abs(y[j]), 1.0);
    yy[j] = y[j] + h;
    Residual(t, yy, yp, r1);
    J.col(j) = (r1 - r0) / (yy[j] - y[j]);
    yy[j] = y[j];
  }
  const std::vector<BodyState> s = States(y, yp);
  const ConstraintEval c = Active(AllConstraints(s, t, false));
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = *bodies_[b];
    const int qo = q_off_[b], vo = v_off_[b];
    // The other positions of the body reach only its own forces.
    const std::vector<bool> whole(full_difference_.begin() + qo, full_difference_.begin() + qo + body.nq());
    body.AddLocalPositionJacobian(s[b], whole, J.block(nq_ + vo, qo, body.nv(), body.nq()));
    if (!body.IdentityKinematics()) {
      // The kinematic rows of those positions: q' - T_q(q) w is linear in q, so one difference is exact.
      const Eigen::VectorXd w = y.segment(nq_ + vo, body.nv()) + c.C.middleCols(vo, body.nv()).transpose() *
                                                                     y.segment(nq_ + nv_ + nc, nc);
      Eigen::VectorXd qb = y.segment(qo, body.nq());
      const Eigen::VectorXd rate0 = body.PositionRate(qb, w);
      for (int j = 0; j < body.nq(); ++j) {
        if (whole[static_cast<size_t>(j)]) continue;
        const double q0 = qb[j];
        qb[j] = q0 + 1.0;
        J.block(qo, qo + j, body.nq(), 1) -= body.PositionRate(qb, w) - rate0;
        qb[j] = q0;
      }
    }
    // Velocities: the kinematic rows (-T_q) and the velocity constraints (C) are linear in v,
    // exact; the body's own forces (quadratic velocity, damping) from the body.
    const auto qb = y.segment(qo, body.nq());
    for (int k = 0; k < body.nv(); ++k) {
      J.block(qo, nq_ + vo + k, body.nq(), 1) = -body.PositionRate(qb, Eigen::VectorXd::Unit(body.nv(), k));
    }
    J.block(nq_ + vo, nq_ + vo, body.nv(), body.nv()) += body.ForceVelocityJacobian(s[b], model_.gravity_m_s2);
    J.block(nq_ + nv_, nq_ + vo, nc, body.nv()) = c.C.middleCols(vo, body.nv());
  }
  // Multipliers and derivatives enter linearly: exact columns.
  J.block(nq_, nq_ + nv_, nv_, nc) = c.C.transpose();
  for (int k = 0; k < nc; ++k) {
    const Eigen::VectorXd w = c.C.row(k).transpose();
    for (size_t b = 0; b < bodies_.size(); ++b) {
      const int nqb = bodies_[b]->nq();
      J.block(q_off_[b], nq_ + nv_ + nc + k, nqb, 1) =
          -bodies_[b]->PositionRate(y.segment(q_off_[b], nqb), w.segment(v_off_[b], bodies_[b]->nv()));
    }
  }
  J.topLeftCorner(nq_, nq_).diagonal().array() += cj;
  J.block(nq_, nq_, nv_, nv_) += cj * MassMatrix(s);
}

Eigen::VectorXd MultibodySystem::SolveKkt(const std::vector<BodyState>& s, const Eigen::MatrixXd& C,
                                          const Eigen::VectorXd& rhs, double t) const {
  const int nc = static_cast<int>(C.rows());
  auto singular = [&] {
    return NumericalError(model_.file + ": at t = " + FormatNumber(t, "%.3g") +
                          " s the equations of motion are singular: a body has no mass or inertia about a direction "
                          "that no joint constrains, or the mechanism is locked, or constraint rows found redundant at the start are "
                          "not redundant here (a spatial model of a planar mechanism assembled at a dead-centre position: "
                          "start it elsewhere or use the planar formulation)");
  };
  if (!sparse_) {
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(nv_ + nc, nv_ + nc);
    K.topLeftCorner(nv_, nv_) = MassMatrix(s);
    K.block(0, nv_, nv_, nc) = C.transpose();
    K.block(nv_, 0, nc, nv_) = C;
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(K);
    if (!lu.isInvertible()) throw singular();
    return lu.solve(rhs);
  }
  std::vector<Eigen::Triplet<double>> k;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const int o = v_off_[b];
    bodies_[b]->AddMassTriplets(s[b], o, k);
    const Eigen::MatrixXd dQ = bodies_[b]->ForceAccelerationJacobian(s[b], model_.gravity_m_s2);
    for (int j = 0; j < dQ.cols(); ++j) {
      for (int i = 0; i < dQ.rows(); ++i) {
        if (dQ(i, j) != 0) k.emplace_back(o + i, o + j, -dQ(i, j));
      }
    }
  }
  for (int j = 0; j < nv_; ++j) {
    for (int i = 0; i < nc; ++i) {
      if (C(i, j) == 0) continue;
      k.emplace_back(nv_ + i, j, C(i, j));
      k.emplace_back(j, nv_ + i, C(i, j));
    }
  }
  Eigen::SparseMatrix<double> K(nv_ + nc, nv_ + nc);
  K.setFromTriplets(k.begin(), k.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(K);
  if (lu.info() != Eigen::Success) throw singular();
  // SparseLU stops only at an exact zero pivot: a near-singular system shows in the residual.
  const Eigen::VectorXd x = lu.solve(rhs);
  if (!x.allFinite() || (K * x - rhs).norm() > 1e-8 * (rhs.norm() + K.cwiseAbs().sum() / K.rows() * x.norm())) throw singular();
  return x;
}

void MultibodySystem::JacobianPattern(double t, const Eigen::VectorXd& y, std::vector<long>& column_starts,
                                      std::vector<long>& rows) const {
  const int N = n(), nc = n_active_rows();
  std::vector<std::vector<long>> cols(static_cast<size_t>(N));
  auto add = [&cols](long r, long c) { cols[static_cast<size_t>(c)].push_back(r); };
  for (size_t b = 0; b < bodies_.size(); ++b) {
    const Body& body = *bodies_[b];
    const long nqb = body.nq(), nvb = body.nv(), qo = q_off_[b], vo = nq_ + v_off_[b];
    for (const auto& [i, j] : body.LocalCouplings()) {
      if (i >= nvb) continue;
      if (j < nqb) add(vo + i, qo + j);
      if (j < nvb) add(vo + i, vo + j);
    }
    // Kinematic rows q' - T_q(q) w: against q and v (and mu, below).
    for (const auto& [i, j] : body.KinematicCouplings()) add(qo + i, j < nqb ? qo + j : vo + (j - nqb));
  }
  // Which coordinates each constraint row reaches: the nonzero columns of C at y and at two states
  // moved off it (an entry may vanish at one configuration, e.g. at a zero angle), each widened to
  // its node's coordinates. The body's local index of a v column is also its q index for bodies
  // with a node structure (planar nodal beams; a spatial one lists its node's q and v indices
  // together); for the others NodeCoordinates is the whole body.
  std::vector<std::vector<bool>> reach(static_cast<size_t>(nc), std::vector<bool>(static_cast<size_t>(nv_), false));
  for (int probe = 0; probe < 3; ++probe) {
    Eigen::VectorXd yy = y;
    if (probe > 0) {
      for (int k = 0; k < nq_ + nv_; ++k) {
        const double u = std::sin(12.9898 * (k + 1) * probe + 78.233 * probe);  // deterministic, in [-1, 1]
        yy[k] += 1e-3 * u * std::max(std::abs(y[k]), 1.0);
      }
    }
    const ConstraintEval c = Active(AllConstraints(States(yy), t, false));
    for (int j = 0; j < nv_; ++j) {
      for (int k = 0; k < nc; ++k) {
        if (c.C(k, j) != 0) reach[static_cast<size_t>(k)][static_cast<size_t>(j)] = true;
      }
    }
  }
  for (int k = 0; k < nc; ++k) {
    std::vector<long> qs, vs;  // global q and v columns of the nodes row k reaches
    for (size_t b = 0; b < bodies_.size(); ++b) {
      const Body& body = *bodies_[b];
      std::vector<bool> taken(static_cast<size_t>(std::max(body.nq(), body.nv())), false);
      for (int j = 0; j < body.nv(); ++j) {
        if (!reach[static_cast<size_t>(k)][static_cast<size_t>(v_off_[b] + j)]) continue;
        for (int i : body.NodeCoordinates(j)) taken[static_cast<size_t>(i)] = true;
      }
      for (int i = 0; i < static_cast<int>(taken.size()); ++i) {
        if (!taken[static_cast<size_t>(i)]) continue;
        if (i < body.nq()) qs.push_back(q_off_[b] + i);
        if (i < body.nv()) vs.push_back(nq_ + v_off_[b] + i);
      }
    }
    const long vel_row = nq_ + nv_ + k, pos_row = nq_ + nv_ + nc + k;
    for (long v : vs) {
      add(vel_row, v);               // C v
      add(v, nq_ + nv_ + k);         // C^T lambda
      for (long q : qs) add(v, q);   // C^T lambda moves with the positions of C
    }
    for (long q : qs) {
      add(vel_row, q);
      add(pos_row, q);
      add(q, nq_ + nv_ + nc + k);    // T_q C^T mu
      for (long q2 : qs) add(q, q2);
    }
  }
  // Applied loads reach their node's rows from the node's coordinates (a load turning with the
  // node): inside LocalCouplings for nodal beams, the whole body for the others.
  for (int d = 0; d < N; ++d) add(d, d);
  column_starts.assign(1, 0);
  rows.clear();
  for (auto& c : cols) {
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    rows.insert(rows.end(), c.begin(), c.end());
    column_starts.push_back(static_cast<long>(rows.size()));
  }
}

Dynamics MultibodySystem::Solve(double t, const Eigen::Ref<const Eigen::VectorXd>& y) const {
  Dynamics d;
  d.states = States(y);
  const ConstraintEval all = AllConstraints(d.states, t, true);
  const ConstraintEval c = Active(all);
  const int nc = n_active_rows();
  const auto v = y.segment(nq_, nv_);
  Eigen::VectorXd rhs(nv_ + nc);
  rhs.head(nv_) = Forces(d.states, t);
  rhs.tail(nc) = -c.c2;
  const Eigen::VectorXd x = SolveKkt(d.states, c.C, rhs, t);
  d.v_dot = x.head(nv_);
  d.lambda = Eigen::VectorXd::Zero(constraints_.n_rows());
  for (int k = 0; k < nc; ++k) d.lambda[rows_.active()[static_cast<size_t>(k)]] = x[nv_ + k];
  d.position_residual = all.phi.size() ? all.phi.cwiseAbs().maxCoeff() : 0.0;
  d.velocity_residual = all.phi.size() ? (all.C * v + all.phi_t).cwiseAbs().maxCoeff() : 0.0;
  return d;
}

void MultibodySystem::ConsistentState(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& v, Eigen::VectorXd& y,
                                      Eigen::VectorXd& yp) const {
  const int nc = n_active_rows();
  y = Eigen::VectorXd::Zero(n());
  y.head(nq_) = q;
  y.segment(nq_, nv_) = v;
  const Dynamics d = Solve(t, y);
  yp = Eigen::VectorXd::Zero(n());
  for (size_t b = 0; b < bodies_.size(); ++b) {
    yp.segment(q_off_[b], bodies_[b]->nq()) =
        bodies_[b]->PositionRate(y.segment(q_off_[b], bodies_[b]->nq()), y.segment(nq_ + v_off_[b], bodies_[b]->nv()));
  }
  yp.segment(nq_, nv_) = d.v_dot;
  for (int k = 0; k < nc; ++k) y[nq_ + nv_ + k] = d.lambda[rows_.active()[static_cast<size_t>(k)]];
}

void MultibodySystem::JointReaction(const Dynamics& d, int joint, int side, double t, Eigen::Vector3d& force,
                                    Eigen::Vector3d& moment) const {
  constraints_.Reaction(bodies_, d.states, joint, side, d.lambda, t, force, moment);
}

Eigen::Vector3d MultibodySystem::Energy(const Eigen::Ref<const Eigen::VectorXd>& y) const {
  const std::vector<BodyState> s = States(y);
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (size_t b = 0; b < bodies_.size(); ++b) e += bodies_[b]->Energy(s[b], model_.gravity_m_s2);
  return e;
}

double MultibodySystem::ConstraintConditioning(double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                                               int* weakest_row) const {
  const ConstraintEval c = Active(AllConstraints(States(y), t, false));
  if (c.C.rows() == 0) return 1.0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(c.C, Eigen::ComputeFullU);
  const auto& sv = svd.singularValues();
  if (weakest_row) {
    const long last = std::min(c.C.rows(), c.C.cols()) - 1;
    Eigen::Index k = 0;
    svd.matrixU().col(last).cwiseAbs().maxCoeff(&k);
    *weakest_row = rows_.active()[static_cast<size_t>(k)];
  }
  const double smax = sv[0];
  const double smin = c.C.rows() > c.C.cols() ? 0.0 : sv[sv.size() - 1];
  return smax > 0 ? smin / smax : 0.0;
}

Eigen::MatrixXd MultibodySystem::AssemblyBasis(const Eigen::VectorXd& q) const {
  std::vector<Eigen::MatrixXd> blocks;
  long k = 0;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    blocks.push_back(bodies_[b]->AssemblyDirections(q.segment(q_off_[b], bodies_[b]->nq())));
    k += blocks.back().cols();
  }
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(nv_, k);
  long col = 0;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    G.block(v_off_[b], col, bodies_[b]->nv(), blocks[b].cols()) = blocks[b];
    col += blocks[b].cols();
  }
  return G;
}

void MultibodySystem::AssemblyStep(Eigen::VectorXd& q, const Eigen::VectorXd& step) const {
  long col = 0;
  for (size_t b = 0; b < bodies_.size(); ++b) {
    auto qb = q.segment(q_off_[b], bodies_[b]->nq());
    const long k = bodies_[b]->AssemblyDirections(qb).cols();
    bodies_[b]->AssemblyStep(qb, step.segment(col, k));
    col += k;
  }
}

}  // namespace flexstress::sim
