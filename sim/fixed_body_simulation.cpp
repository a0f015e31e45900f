// Modal equations of ground-fixed bodies. State y = [a_1..a_M, ad_1..ad_M] over all bodies.
#include "sim/fixed_body_simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/error.h"
#include "sim/output_march.h"

namespace flexstress::sim {
namespace {

struct ModalSystem {
  Eigen::VectorXd omega, zeta;       // (M)
  Eigen::MatrixXd participation;     // (M x n_loads): phi_i(node) . direction
  Eigen::VectorXd gravity_force;     // (M): sum_p m_p phi_i(p) . g, constant
  const Scene* scene;

  Eigen::VectorXd Force(double t) const {
    Eigen::VectorXd f(static_cast<long>(scene->loads.size()));
    for (size_t l = 0; l < scene->loads.size(); ++l) f[static_cast<long>(l)] = scene->loads[l].history.Value(t);
    return participation * f + gravity_force;
  }
  // add from the equations of motion: consistent with a, ad at every output time.
  Eigen::VectorXd Acceleration(double t, const Eigen::VectorXd& a, const Eigen::VectorXd& ad) const {
    return Force(t) - (2.0 * zeta.cwiseProduct(omega)).cwiseProduct(ad) - omega.cwiseAbs2().cwiseProduct(a);
  }
};

}  // namespace

SimulationResult SimulateFixedBodies(const Scene& scene, Progress& progress) {
  const auto t0_wall = std::chrono::steady_clock::now();
  ModalSystem sys;
  sys.scene = &scene;
  std::vector<int> offset;
  int M = 0;
  for (const auto& b : scene.bodies) {
    offset.push_back(M);
    M += b.n_modes;
  }
  sys.omega.resize(M);
  sys.zeta.resize(M);
  sys.participation = Eigen::MatrixXd::Zero(M, static_cast<long>(scene.loads.size()));
  for (size_t k = 0; k < scene.bodies.size(); ++k) {
    const auto& b = scene.bodies[k];
    sys.omega.segment(offset[k], b.n_modes) = b.modes.omega_rad_s.head(b.n_modes);
    sys.zeta.segment(offset[k], b.n_modes) = b.damping_ratio;
  }
  // Gravity is a body force on the lumped masses; the influence 'fixed' set with gravity = true
  // carries the same load quasi-statically, so MAM and MDM see one and the same load.
  sys.gravity_force = Eigen::VectorXd::Zero(M);
  for (size_t k = 0; k < scene.bodies.size(); ++k) {
    const auto& b = scene.bodies[k];
    for (int i = 0; i < b.n_modes; ++i) {
      for (int p = 0; p < b.modes.n_nodes(); ++p) {
        sys.gravity_force[offset[k] + i] += b.modes.node_mass_kg[p] * b.modes.Translation(i, p).dot(scene.gravity_m_s2);
      }
    }
  }
  for (size_t l = 0; l < scene.loads.size(); ++l) {
    const SceneLoad& load = scene.loads[l];
    const SceneBody& b = scene.bodies[static_cast<size_t>(load.body)];
    for (int i = 0; i < b.n_modes; ++i) {
      sys.participation(offset[static_cast<size_t>(load.body)] + i, static_cast<long>(l)) =
          b.modes.Translation(i, load.node_index).dot(load.direction);
    }
  }

  auto residual = [&sys, M](double t, const Eigen::Ref<const Eigen::VectorXd>& y,
                            const Eigen::Ref<const Eigen::VectorXd>& yp, Eigen::Ref<Eigen::VectorXd> r) {
    r.head(M) = yp.head(M) - y.tail(M);
    r.tail(M) = yp.tail(M) + (2.0 * sys.zeta.cwiseProduct(sys.omega)).cwiseProduct(y.tail(M)) +
                sys.omega.cwiseAbs2().cwiseProduct(y.head(M)) - sys.Force(t);
  };
  auto jacobian = [&sys, M](double, double cj, const Eigen::Ref<const Eigen::VectorXd>&,
                            const Eigen::Ref<const Eigen::VectorXd>&, Eigen::Ref<Eigen::MatrixXd> J) {
    J.setZero();
    for (int i = 0; i < M; ++i) {
      J(i, i) = cj;
      J(i, M + i) = -1.0;
      J(M + i, i) = sys.omega[i] * sys.omega[i];
      J(M + i, M + i) = cj + 2.0 * sys.zeta[i] * sys.omega[i];
    }
  };
  IdaSettings settings;
  settings.rtol = scene.time.rtol;
  settings.atol = scene.time.atol;
  if (M == 0) throw InputError(scene.file + ": no body uses any mode (modes_used = 0): nothing to integrate");
  IdaIntegrator ida(2 * M, residual, jacobian, settings, scene.file);

  const Eigen::VectorXd times = OutputTimes(scene.time.t_end_s, scene.time.output_step_s);
  const long n_out = times.size();
  const std::vector<double> breaks = LoadBreakpoints(scene.loads, times[n_out - 1]);

  Eigen::MatrixXd A(n_out, M), AD(n_out, M), ADD(n_out, M);
  Eigen::VectorXd y = Eigen::VectorXd::Zero(2 * M), yp(2 * M);
  auto start = [&](double t) {
    // Restart from the current state with the (right-continuous) load at t.
    yp.head(M) = y.tail(M);
    yp.tail(M) = sys.Acceleration(t, y.head(M), y.tail(M));
    ida.Start(t, y, yp, std::vector<bool>(static_cast<size_t>(2 * M), true));
  };
  start(0.0);
  MarchOutputs(
      times, breaks, [&](double tout, double tstop) { ida.Advance(tout, tstop, y, yp); }, start,
      [&](long k, double t_out) {
        A.row(k) = y.head(M).transpose();
        AD.row(k) = y.tail(M).transpose();
        ADD.row(k) = sys.Acceleration(t_out, y.head(M), y.tail(M)).transpose();
        char buf[96];
        std::snprintf(buf, sizeof buf, "t = %.6g s of %.6g s", t_out, times[n_out - 1]);
        progress.Update(buf);
      });

  SimulationResult result;
  result.trajectory.motion = "fixed";
  result.trajectory.time_s = times;
  for (size_t k = 0; k < scene.bodies.size(); ++k) {
    const auto& b = scene.bodies[k];
    BodyTrajectory bt;
    bt.name = b.name;
    bt.fingerprint = b.modes.fingerprint;
    bt.rdd = Eigen::MatrixXd::Zero(n_out, 3);
    bt.w = Eigen::MatrixXd::Zero(n_out, 3);
    bt.wd = Eigen::MatrixXd::Zero(n_out, 3);
    bt.g = scene.gravity_m_s2.transpose().replicate(n_out, 1);
    bt.a = A.middleCols(offset[k], b.n_modes);
    bt.ad = AD.middleCols(offset[k], b.n_modes);
    bt.add = ADD.middleCols(offset[k], b.n_modes);
    bt.damping_ratio = b.damping_ratio;
    bt.omega_rad_s = b.modes.omega_rad_s.head(b.n_modes);
    for (const auto& l : scene.loads) {
      if (l.body != static_cast<int>(k)) continue;
      Attachment at;
      at.name = l.name;
      at.node_id = l.node_id;
      at.force_N.resize(n_out, 3);
      for (long t = 0; t < n_out; ++t) at.force_N.row(t) = l.history.Value(times[t]) * l.direction.transpose();
      at.moment_Nm = Eigen::MatrixXd::Zero(n_out, 3);
      bt.attachments.push_back(std::move(at));
    }
    result.trajectory.bodies.push_back(std::move(bt));
  }
  result.stats = ida.stats();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_wall).count();
  return result;
}

}  // namespace flexstress::sim
