// The time loop and trajectory output.
#include "sim/run/simulation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <utility>

#include "common/error.h"
#include "common/format.h"
#include "sim/assembly/initial_assembly.h"
#include "sim/dynamics/multibody_system.h"
#include "sim/run/generalized_alpha.h"
#include "sim/run/output_march.h"

namespace flexstress::sim {
namespace {

std::string Fmt(double v, const char* f = "%.6g") { return FormatNumber(v, f); }

// Where each body's attachments come from: (joint, side) pairs and loads.
struct AttachmentSource {
  int joint = -1, side = 0, load = -1;
};

// IDA's settings for the DAE of `sys` at the consistent state y.
IdaSettings Settings(const MultibodySystem& sys, const TimeSettings& time, const Eigen::VectorXd& y) {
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
  const MultibodyModel& model = sys.model();
  double weight = 0;
  for (const auto& b : model.bodies) {
    const double mass = b.kind == BodyKind::kNodalBeam ? b.nodal.node_mass_kg.sum() : b.inertia.mass_kg;
    weight += mass * std::max(model.gravity_m_s2.norm(), 1.0);
  }
  const double lambda_scale = std::max(nc ? y.segment(sys.nq() + sys.nv(), nc).cwiseAbs().maxCoeff() : 0.0, weight);
  settings.atol_vector = Eigen::VectorXd::Constant(sys.n(), time.atol);
  settings.atol_vector.segment(sys.nq() + sys.nv(), nc).setConstant(std::max(1e-2 * lambda_scale, time.atol));
  settings.atol_vector.tail(nc).setConstant(1e6);
  if (time.error_weights == "scaled") {
    // A mode's velocity gets omega times the atol of its coordinate: an error omega e in the
    // velocity moves the coordinate by e in 1/omega s (the two weigh the same in the mode's
    // energy). With one atol for both, the velocities of the stiff modes are held up to 10^4
    // times tighter than their coordinates, tighter than Newton's iteration can settle them with
    // a matrix of an earlier step once the step is small: IDA stalls at order 1
    // (docs/multibody.md §6, "Error weights"). Not the default: it passes errors of omega^2 atol
    // to the modal accelerations, which MAM's deformation-inertia terms use.
    for (size_t b = 0; b < model.bodies.size(); ++b) {
      const SceneBody& body = model.bodies[b];
      if (body.kind != BodyKind::kModal) continue;
      const int m = body.n_modes();
      const int first = sys.nq() + sys.v_offset(static_cast<int>(b)) + sys.bodies()[b]->nv() - m;
      for (int i = 0; i < m; ++i) settings.atol_vector[first + i] = time.atol * std::max(body.omega_rad_s[i], 1.0);
    }
  }
  settings.max_order = time.max_order;
  settings.automatic_order = time.automatic_order;
  settings.max_step_growth = time.max_step_growth;
  settings.equilibrate = time.equilibrate;
  if (sys.sparse()) sys.JacobianPattern(0.0, y, settings.sparse_column_starts, settings.sparse_rows);
  return settings;
}

// The scene's integrator behind one face: IDA (variable order and step under the tolerances) or
// generalised-alpha (a fixed step). Order changes exist only under IDA.
class Integrator {
 public:
  Integrator(const MultibodySystem& sys, const TimeSettings& time, const IdaSettings& ida_settings,
             IdaIntegrator::Residual residual, IdaIntegrator::Jacobian jacobian)
      : mask_(sys.DifferentialMask()) {
    if (time.integrator == "generalized_alpha") {
      GeneralizedAlphaSettings g;
      g.rho_inf = time.rho_inf;
      g.step_s = time.step_s;
      g.rtol = time.rtol;
      g.atol = ida_settings.atol_vector;
      g.sparse_column_starts = ida_settings.sparse_column_starts;
      g.sparse_rows = ida_settings.sparse_rows;
      auto constraints = [&sys](double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> r) {
        sys.ConstraintResidual(t, y, r);
      };
      alpha_ = std::make_unique<GeneralizedAlphaIntegrator>(sys.n(), sys.nq() + sys.nv(), std::move(residual),
                                                            std::move(jacobian), constraints, g, sys.model().file);
      description_ = "integrator: generalised-alpha, step " + Fmt(time.step_s) + " s, rho_inf " + Fmt(time.rho_inf) +
                     "; linear solver: " + alpha_->linear_solver();
    } else {
      ida_ = std::make_unique<IdaIntegrator>(sys.n(), std::move(residual), std::move(jacobian), ida_settings, sys.model().file);
      description_ = "linear solver: " + ida_->linear_solver();
    }
    description_ += " (" + std::to_string(sys.n()) + " unknowns)";
  }
  bool alpha() const { return alpha_ != nullptr; }
  const std::string& description() const { return description_; }
  void Start(double t, const Eigen::VectorXd& y, const Eigen::VectorXd& yp) {
    if (alpha_) {
      alpha_->Start(t, y, yp);
    } else {
      ida_->Start(t, y, yp, mask_);
    }
  }
  void Advance(double tout, double tstop, Eigen::VectorXd& y, Eigen::VectorXd& yp) {
    if (alpha_) {
      alpha_->Advance(tout, y, yp);
    } else {
      ida_->Advance(tout, tstop, y, yp);
    }
  }
  void Current(double& t, Eigen::VectorXd& y) const {
    if (alpha_) {
      alpha_->Current(t, y);
    } else {
      ida_->Current(t, y);
    }
  }
  IdaStats stats() const { return alpha_ ? alpha_->stats() : ida_->stats(); }
  const std::vector<OrderChange>& order_changes() const { return alpha_ ? no_changes_ : ida_->order_changes(); }
  int order_limit() const { return alpha_ ? 0 : ida_->order_limit(); }

 private:
  std::vector<bool> mask_;
  std::unique_ptr<IdaIntegrator> ida_;
  std::unique_ptr<GeneralizedAlphaIntegrator> alpha_;
  std::vector<OrderChange> no_changes_;
  std::string description_;
};

}  // namespace

MultibodyResult SimulateMultibody(const MultibodyModel& model, Formulation f, const TimeSettings& time,
                                  Progress& progress) {
  const auto t0_wall = std::chrono::steady_clock::now();
  InitialState start = AssembleInitialState(MultibodySystem(model, f), 0.0);
  if (!start.preload.empty()) progress.Line(start.preload);
  MultibodySystem system(model, f, std::move(start.rows));
  if (time.linear_solver != "auto") system.set_sparse(time.linear_solver == "sparse");
  const MultibodySystem& sys = system;
  Eigen::VectorXd y, yp;
  sys.ConsistentState(0.0, start.q, start.v, y, yp);
  MultibodyResult result;
  result.redundant_rows = sys.RedundantRows();
  result.n_coordinates = sys.nv();
  for (const auto& b : sys.bodies()) result.n_deformation += b->n_deformation();
  result.n_independent_rows = sys.n_active_rows();
  progress.Line("mechanism: " + std::to_string(result.n_coordinates - result.n_deformation - result.n_independent_rows) +
                " rigid-body degrees of freedom left by the joints and drivers, " + std::to_string(result.n_deformation) +
                " deformation (modal or nodal-beam); " + std::to_string(result.n_independent_rows) + " independent constraint rows");
  if (!result.redundant_rows.empty()) {
    std::string rows;
    for (const auto& s : result.redundant_rows) rows += "\n  " + s;
    progress.Line(std::to_string(result.redundant_rows.size()) +
                  " constraint rows are redundant at the assembled configuration and were left out (their reactions "
                  "are reported as zero; the others carry the load):" + rows);
  }

  auto residual = [&sys](double t, const Eigen::Ref<const Eigen::VectorXd>& yy, const Eigen::Ref<const Eigen::VectorXd>& yyp,
                         Eigen::Ref<Eigen::VectorXd> r) { sys.Residual(t, yy, yyp, r); };
  auto jacobian = [&sys](double t, double cj, const Eigen::Ref<const Eigen::VectorXd>& yy,
                         const Eigen::Ref<const Eigen::VectorXd>& yyp, Eigen::Ref<Eigen::MatrixXd> J) {
    sys.Jacobian(t, cj, yy, yyp, J);
  };
  Integrator integrator(sys, time, Settings(sys, time, y), residual, jacobian);
  progress.Line(integrator.description());

  const Eigen::VectorXd times = OutputTimes(time.t_end_s, time.output_step_s);
  const long n_out = times.size();
  const std::vector<double> breaks = LoadBreakpoints(model.loads, times[n_out - 1]);

  // Output arrays.
  const size_t nb = model.bodies.size();
  TrajectoryData& tr = result.trajectory;
  bool all_fixed = true;
  for (const auto& b : model.bodies) all_fixed = all_fixed && b.ground_fixed;
  tr.motion = all_fixed ? "fixed" : f == Formulation::kPlanar ? "planar" : "spatial";
  tr.time_s = times;
  tr.position_residual.resize(n_out);
  tr.velocity_residual.resize(n_out);
  tr.energy_J.resize(n_out, 3);
  std::vector<std::vector<AttachmentSource>> sources(nb);
  tr.bodies.resize(nb);
  for (size_t b = 0; b < nb; ++b) {
    BodyTrajectory& bt = tr.bodies[b];
    sys.bodies()[b]->StartTrajectory(n_out, bt);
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
  }

  auto record = [&](long k, double t) {
    const Dynamics d = sys.Solve(t, y);
    tr.position_residual[k] = d.position_residual;
    tr.velocity_residual[k] = d.velocity_residual;
    tr.energy_J.row(k) = sys.Energy(y).transpose();
    for (size_t b = 0; b < nb; ++b) {
      const Body& body = *sys.bodies()[b];
      const BodyState& s = d.states[b];
      BodyTrajectory& bt = tr.bodies[b];
      body.RecordStep(k, s, d.v_dot.segment(sys.v_offset(static_cast<int>(b)), body.nv()), model.gravity_m_s2, bt);
      const Eigen::Matrix3d R = body.OutputFrame(s);
      for (size_t i = 0; i < sources[b].size(); ++i) {
        const AttachmentSource& src = sources[b][i];
        Eigen::Vector3d F, M;
        if (src.joint >= 0) {
          sys.JointReaction(d, src.joint, src.side, t, F, M);
        } else {
          sys.LoadVector(model.loads[static_cast<size_t>(src.load)], s, t, F, M);
        }
        bt.attachments[i].force_N.row(k) = (R.transpose() * F).transpose();
        bt.attachments[i].moment_Nm.row(k) = (R.transpose() * M).transpose();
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
  size_t order_changes_reported = 0;
  auto advance = [&](double tout, double tstop) {
    try {
      integrator.Advance(tout, tstop, y, yp);
      for (; order_changes_reported < integrator.order_changes().size(); ++order_changes_reported) {
        const OrderChange& c = integrator.order_changes()[order_changes_reported];
        const std::string window = " s: " + std::to_string(c.failures) + " error-test failures in the last " +
                                   std::to_string(c.steps) + " steps";
        if (c.growth_to > 0) {
          progress.Line("step growth limited from " + Fmt(c.growth_from) + " to " + Fmt(c.growth_to) + " at t = " + Fmt(c.t_s) +
                        window + " at BDF order " + std::to_string(c.order) +
                        " (an order-1 trap; automatic_order, docs/multibody.md §6)");
        } else {
          progress.Line("BDF order limit lowered from " + std::to_string(c.from) + " to " + std::to_string(c.to) + " at t = " +
                        Fmt(c.t_s) + window + " (automatic_order, docs/multibody.md §6)");
        }
      }
    } catch (const NumericalError& e) {
      double t_fail = 0;
      Eigen::VectorXd y_fail;
      integrator.Current(t_fail, y_fail);
      std::string why = e.what();
      if (y_fail.size() == sys.n() && sys.n_active_rows() > 0) {
        int row = -1;
        const double cond = sys.ConstraintConditioning(t_fail, y_fail, &row);
        why += ". At t = " + Fmt(t_fail, "%.9g") + " s the constraint Jacobian has sigma_min/sigma_max = " +
               Fmt(cond, "%.3g") + " (" + Fmt(start_conditioning, "%.3g") + " at the start), weakest along " +
               (row >= 0 ? sys.constraints().RowLabel(row) : "?");
        if (cond < 1e-2 * start_conditioning) {
          why += ": the mechanism is at or near a singular (toggle, dead-centre) position, where the joints lock or "
                 "the driver cannot move it. Check the link lengths and the driver, or start away from that position.";
        } else if (integrator.alpha()) {
          why += ". Likely cause: a step too large for the scene's fastest motion; try a smaller step_s.";
        } else {
          why += ". Likely cause: a very stiff or very fast scene; try a larger atol, or fewer modes.";
        }
      }
      throw NumericalError(why);
    }
  };

  result.start_conditioning = start_conditioning;
  integrator.Start(0.0, y, yp);
  MarchOutputs(
      times, breaks, advance,
      [&](double tb) {
        const Eigen::VectorXd q = y.head(sys.nq()), v = y.segment(sys.nq(), sys.nv());
        sys.ConsistentState(tb, q, v, y, yp);
        integrator.Start(tb, y, yp);
      },
      [&](long k, double t_out) {
        record(k, t_out);
        progress.Update("t = " + Fmt(t_out) + " s of " + Fmt(times[n_out - 1]) + " s");
      });
  result.stats = integrator.stats();
  result.order_changes = integrator.order_changes();
  result.final_order_limit = integrator.order_limit();
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_wall).count();
  return result;
}

}  // namespace flexstress::sim
