// Multibody time loop and trajectory output.
#include "sim/multibody_simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/format.h"
#include "common/error.h"
#include "sim/output_march.h"

namespace flexstress::sim {
namespace {

std::string Fmt(double v, const char* f = "%.6g") { return FormatNumber(v, f); }

// Where each body's attachments come from: (joint, side) pairs and loads.
struct AttachmentSource {
  int joint = -1, side = 0, load = -1;
};

}  // namespace

MultibodyResult SimulateMultibody(const MultibodyModel& model, Formulation f, const TimeSettings& time,
                                  Progress& progress, const std::vector<NodalStressPoint>& points) {
  const auto t0_wall = std::chrono::steady_clock::now();
  MultibodySystem sys(model, f);
  Eigen::VectorXd y, yp;
  sys.InitialConditions(0.0, y, yp);
  MultibodyResult result;
  result.redundant_rows = sys.RedundantRows();
  result.n_coordinates = sys.nv();
  for (const auto& b : sys.bodies()) result.n_modal += b.n_modes();
  // A nodal beam's node coordinates beyond its rigid motion are its deformation: count them with
  // the modal ones.
  for (const auto& nb : model.beams) result.n_modal += 3 * nb.n_nodes() - 3;
  result.n_independent_rows = sys.n_active_rows();
  progress.Line("mechanism: " + std::to_string(result.n_coordinates - result.n_modal - result.n_independent_rows) +
                " rigid-body degrees of freedom left by the joints and drivers, " + std::to_string(result.n_modal) +
                " deformation (modal or nodal-beam); " + std::to_string(result.n_independent_rows) + " independent constraint rows");
  if (!result.redundant_rows.empty()) {
    std::string rows;
    for (const auto& s : result.redundant_rows) rows += "\n  " + s;
    progress.Line(std::to_string(result.redundant_rows.size()) +
                  " constraint rows are redundant at the assembled configuration and were left out (their reactions "
                  "are reported as zero; the others carry the load):" + rows);
  }

  IdaSettings settings;
  settings.rtol = time.rtol;
  settings.atol = time.atol;
  settings.suppress_algebraic = true;
  // The multipliers are index-2 variables: left out of the error test. In the Newton convergence
  // test their corrections scale with 1/h: a tight absolute tolerance stalls the step size near
  // zero at the start, a very loose one lets unconverged multipliers pollute the velocities and
  // costs bursts of error-test failures at tight rtol (measured, docs/multibody.md). 1e-2 of the
  // force scale (the initial reactions, or the weights when those are zero) sits well inside the
  // window that works. mu, zero on the exact solution, has the same 1/h scaling and is left out of
  // the Newton test (a huge tolerance); the position constraints it enforces are still solved.
  const int nc = sys.n_active_rows();
  double weight = 0;
  for (const auto& b : model.bodies) weight += b.inertia.mass_kg * std::max(model.gravity_m_s2.norm(), 1.0);
  const double lambda_scale = std::max(nc ? y.segment(sys.nq() + sys.nv(), nc).cwiseAbs().maxCoeff() : 0.0, weight);
  settings.atol_vector = Eigen::VectorXd::Constant(sys.n(), time.atol);
  settings.atol_vector.segment(sys.nq() + sys.nv(), nc).setConstant(std::max(1e-2 * lambda_scale, time.atol));
  settings.atol_vector.tail(nc).setConstant(1e6);
  settings.max_order = time.max_order;
  auto residual = [&sys](double t, const Eigen::Ref<const Eigen::VectorXd>& yy, const Eigen::Ref<const Eigen::VectorXd>& yyp,
                         Eigen::Ref<Eigen::VectorXd> r) { sys.Residual(t, yy, yyp, r); };
  auto jacobian = [&sys](double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& yy,
                         const Eigen::Ref<const Eigen::VectorXd>& yyp, Eigen::Ref<Eigen::MatrixXd> J) {
    sys.Jacobian(t, cj, yy, yyp, J);
  };
  IdaIntegrator ida(sys.n(), residual, jacobian, settings, model.file);
  const std::vector<bool> mask = sys.DifferentialMask();

  const Eigen::VectorXd times = OutputTimes(time.t_end_s, time.output_step_s);
  const long n_out = times.size();
  const std::vector<double> breaks = LoadBreakpoints(model.loads, times[n_out - 1]);

  // Output arrays.
  const size_t nb = model.bodies.size();
  std::vector<int> traj_index(nb, -1);   // nodes of nodal beams have no trajectory
  TrajectoryData& tr = result.trajectory;
  tr.motion = f == Formulation::kPlanar ? "planar" : "spatial";
  tr.time_s = times;
  tr.position_residual.resize(n_out);
  tr.velocity_residual.resize(n_out);
  tr.energy_J.resize(n_out, 3);
  std::vector<std::vector<AttachmentSource>> sources(nb);
  for (size_t b = 0; b < nb; ++b) {
    const BodyModel& bm = model.bodies[b];
    if (bm.nodal_beam >= 0) continue;
    traj_index[b] = static_cast<int>(tr.bodies.size());
    const int m = bm.n_modes();
    BodyTrajectory bt;
    bt.name = bm.name;
    bt.fingerprint = bm.flexible ? bm.fingerprint : "";
    for (Eigen::MatrixXd* M : {&bt.rdd, &bt.w, &bt.wd, &bt.g, &bt.position_m}) M->resize(n_out, 3);
    bt.orientation.resize(n_out, 4);
    for (Eigen::MatrixXd* M : {&bt.a, &bt.ad, &bt.add}) M->resize(n_out, m);
    bt.damping_ratio = bm.damping_ratio.head(m);
    bt.omega_rad_s = bm.omega_rad_s.head(m);
    for (int j = 0; j < static_cast<int>(model.joints.size()); ++j) {
      for (int s = 0; s < 2; ++s) {
        const JointSide& js = model.joints[static_cast<size_t>(j)].side[static_cast<size_t>(s)];
        if (js.body != static_cast<int>(b)) continue;
        sources[b].push_back({j, s, -1});
        Attachment at;
        at.name = model.joints[static_cast<size_t>(j)].name;
        at.node_id = js.node_id;
        bt.attachments.push_back(at);
      }
    }
    for (int l = 0; l < static_cast<int>(model.loads.size()); ++l) {
      if (model.loads[static_cast<size_t>(l)].body != static_cast<int>(b)) continue;
      sources[b].push_back({-1, 0, l});
      Attachment at;
      at.name = model.loads[static_cast<size_t>(l)].name;
      at.node_id = model.loads[static_cast<size_t>(l)].node_id;
      bt.attachments.push_back(at);
    }
    for (auto& at : bt.attachments) {
      at.force_N.resize(n_out, 3);
      at.moment_Nm.resize(n_out, 3);
    }
    tr.bodies.push_back(std::move(bt));
  }

  StressData& st = result.nodal_stress;
  if (!points.empty()) {
    st.time_s = times;
    st.methods = {"nodal"};
    st.sxx_Pa = {Eigen::MatrixXd(n_out, static_cast<long>(points.size()))};
    for (const auto& p : points) {
      st.points.push_back(p.name);
      st.point_bodies.push_back(model.beams[static_cast<size_t>(p.beam)].name);
    }
  }
  result.axial_peaks.resize(model.beams.size());
  for (const auto& beam : model.beams) result.beam_node_states.emplace_back(n_out, 3 * beam.n_nodes());
  auto record_beams = [&](long k, double t) {
    auto coords = [&](const NodalBeamModel& beam, const NodalElement& e) { return sys.ElementSlice(beam, e, y, 0, false); };
    for (size_t p = 0; p < points.size(); ++p) {
      const NodalBeamModel& beam = model.beams[static_cast<size_t>(points[p].beam)];
      const NodalElement& e = beam.elements[static_cast<size_t>(points[p].element)];
      const Eigen::Vector2d nm = SectionResultants(e, coords(beam, e), points[p].xi);
      st.sxx_Pa[0](k, static_cast<long>(p)) = nm[0] / beam.A_m2 - nm[1] * points[p].y_m / beam.Iz_m4;
    }
    for (size_t b = 0; b < model.beams.size(); ++b) {
      const NodalBeamModel& beam = model.beams[b];
      for (int i = 0; i < beam.n_nodes(); ++i) {
        result.beam_node_states[b].block<1, 3>(k, 3 * i) = y.segment<3>(sys.q_offset(beam.first_body + i)).transpose();
      }
      for (const auto& e : beam.elements) {
        const double N = SectionResultants(e, coords(beam, e), 0.5)[0];
        if (std::abs(N) > std::abs(result.axial_peaks[b].force_N)) result.axial_peaks[b] = {N, t, e.id};
      }
    }
  };
  auto record = [&](long k, double t) {
    const Dynamics d = sys.Solve(t, y);
    tr.position_residual[k] = d.position_residual;
    tr.velocity_residual[k] = d.velocity_residual;
    tr.energy_J.row(k) = sys.Energy(y).transpose();
    record_beams(k, t);
    for (size_t b = 0; b < nb; ++b) {
      if (traj_index[b] < 0) continue;
      const FloatingBody& body = sys.bodies()[b];
      const BodyState& s = d.states[b];
      const Eigen::VectorXd nu_dot = s.T * d.v_dot.segment(sys.v_offset(static_cast<int>(b)), body.nv());
      BodyTrajectory& bt = tr.bodies[static_cast<size_t>(traj_index[b])];
      const int m = body.n_modes();
      bt.rdd.row(k) = nu_dot.head<3>().transpose();
      bt.wd.row(k) = nu_dot.segment<3>(3).transpose();
      bt.w.row(k) = s.omega.transpose();
      bt.g.row(k) = (s.A.transpose() * model.gravity_m_s2).transpose();
      bt.a.row(k) = s.a.transpose();
      bt.ad.row(k) = s.ad.transpose();
      bt.add.row(k) = nu_dot.tail(m).transpose();
      bt.position_m.row(k) = s.r.transpose();
      bt.orientation.row(k) = body.Orientation(s).transpose();
      for (size_t i = 0; i < sources[b].size(); ++i) {
        const AttachmentSource& src = sources[b][i];
        Eigen::Vector3d F, M;
        if (src.joint >= 0) {
          sys.JointReaction(d, src.joint, src.side, t, F, M);
        } else {
          sys.LoadVector(model.loads[static_cast<size_t>(src.load)], s, t, F, M);
        }
        bt.attachments[i].force_N.row(k) = (s.A.transpose() * F).transpose();
        bt.attachments[i].moment_Nm.row(k) = (s.A.transpose() * M).transpose();
      }
    }
    int row = -1;
    const double cond = sys.n_active_rows() ? sys.ConstraintConditioning(t, y, &row) : 1.0;
    if (cond < result.worst_conditioning) {
      result.worst_conditioning = cond;
      result.worst_conditioning_time_s = t;
      result.worst_conditioning_row = row >= 0 ? sys.constraints().RowLabel(row) : "";
    }
  };
  // A failure of the integrator is explained from the state it reached; the constraint
  // conditioning is judged against the start, since a sound mechanism may have sigma_min/sigma_max
  // of only 1e-2 by its proportions.
  const double start_conditioning = sys.n_active_rows() ? sys.ConstraintConditioning(0.0, y, nullptr) : 1.0;
  auto advance = [&](double tout, double tstop) {
    try {
      ida.Advance(tout, tstop, y, yp);
    } catch (const NumericalError& e) {
      double t_fail = 0;
      Eigen::VectorXd y_fail;
      ida.Current(t_fail, y_fail);
      std::string why = e.what();
      if (y_fail.size() == sys.n()) {
        int row = -1;
        const double cond = sys.ConstraintConditioning(t_fail, y_fail, &row);
        why += ". At t = " + Fmt(t_fail, "%.9g") + " s the constraint Jacobian has sigma_min/sigma_max = " +
               Fmt(cond, "%.3g") + " (" + Fmt(start_conditioning, "%.3g") + " at the start), weakest along " + (row >= 0 ? sys.constraints().RowLabel(row) : "?");
        if (cond < 1e-2 * start_conditioning) {
          why += ": the mechanism is at or near a singular (toggle, dead-centre) position, where the joints lock or "
                 "the driver cannot move it. Check the link lengths and the driver, or start away from that position.";
        } else {
          why += ". Likely cause: a very stiff or very fast scene; try a larger atol, or fewer modes.";
        }
      }
      throw NumericalError(why);
    }
  };

  result.start_conditioning = start_conditioning;
  ida.Start(0.0, y, yp, mask);
  MarchOutputs(
      times, breaks, advance,
      [&](double tb) {
        sys.Reinitialise(tb, y, yp);
        ida.Start(tb, y, yp, mask);
      },
      [&](long k, double t_out) {
        record(k, t_out);
        progress.Update("t = " + Fmt(t_out) + " s of " + Fmt(times[n_out - 1]) + " s");
      });
  result.stats = ida.stats();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_wall).count();
  return result;
}

}  // namespace flexstress::sim
