// flexstress-sim: scene -> trajectory.
#include "sim/run/sim_run.h"

#include <cmath>
#include <cstdio>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/format.h"
#include "common/progress.h"
#include "common/toml_table.h"
#include "common/trajectory_csv.h"
#include "common/trajectory_file.h"
#include "sim/dynamics/body.h"
#include "sim/model/scene_model.h"
#include "sim/run/simulation.h"
#include "sim/scene/scene_reader.h"

namespace flexstress::sim {
namespace {

std::string Fmt(double v) { return FormatNumber(v); }

// Warnings about nodal beams, before the run. Under IDA an undamped nodal beam rings at its
// element modes (up to about 1e7 rad/s) from the start for the whole run: IDA follows them, at
// hundreds of times the cost of a damped run, and the stresses carry that ringing
// (docs/nodal-beams.md §2). The generalised-alpha integrator damps those modes numerically
// (rho_inf < 1), so it gets no warning. Printed with -q too: the user should hear it before the run, not after.
void WarnNodalBeams(const Scene& scene) {
  for (const auto& b : scene.multibody.bodies) {
    if (b.kind != BodyKind::kNodalBeam) continue;
    // A planar model pulled into a spatial scene: its out-of-plane bending and torsion rest on
    // assumed section properties.
    if (scene.formulation == Formulation::kSpatial && !b.nodal.spatial_assumption.empty()) {
      std::fprintf(stderr, "flexstress-sim: warning: nodal beam '%s': %s\n", b.name.c_str(), b.nodal.spatial_assumption.c_str());
    }
    if (b.nodal.beta_s > 0 || (scene.time.integrator == "generalized_alpha" && scene.time.rho_inf < 1)) continue;
    std::fprintf(stderr,
                 "flexstress-sim: warning: nodal beam '%s' is undamped: its element modes ring from the start for the "
                 "whole run, which costs hundreds of times a damped run (the four-bar: 500 times a 2 %% run) and "
                 "puts that ringing into the stresses (26 %% of the range at the four-bar's coupler midspan). A "
                 "light damping_ratio removes both: 1e-3 costs 3 times the 2 %% run and moves the stresses by 3.6 %% "
                 "of the range from 1e-5. Or keep it undamped and integrate with [time] integrator = "
                 "\"generalized_alpha\" (step_s = 2.5e-4 s on the four-bar: 1.6 %% of the range from 1e-5, at about "
                 "the cost of the 2 %% run; docs/nodal-beams.md §2)\n",
                 b.name.c_str());
  }
}

void DescribeScene(const Scene& scene, const Progress& progress) {
  const MultibodyModel& m = scene.multibody;
  progress.Line("scene '" + scene.file + "': " + FormulationName(scene.formulation) + " formulation (" +
                scene.formulation_reason + "), t_end = " + Fmt(scene.time.t_end_s) + " s, output every " +
                Fmt(scene.time.output_step_s) + " s, rtol = " + Fmt(scene.time.rtol) + ", atol = " + Fmt(scene.time.atol));
  for (const auto& b : m.bodies) progress.Line(MakeBody(b, scene.formulation)->Describe());
  auto side = [&](const JointSide& s) {
    if (s.body < 0) return std::string("ground");
    return m.bodies[static_cast<size_t>(s.body)].name + " node " + std::to_string(s.node_id);
  };
  for (const auto& j : m.joints) {
    progress.Line(std::string("joint '") + j.name + "': " + JointTypeName(j.type) + " between " + side(j.side[0]) +
                  " and " + side(j.side[1]));
  }
  for (const auto& d : m.drivers) {
    const JointModel& j = m.joints[static_cast<size_t>(d.joint)];
    progress.Line("driver '" + d.name + "' on joint '" + j.name + "': " +
                  d.motion.Describe(j.type == JointType::kRevolute ? "rad" : "m"));
  }
  for (const auto& l : m.loads) {
    progress.Line(std::string(l.torque ? "torque" : "force") + " '" + l.name + "' on body '" +
                  m.bodies[static_cast<size_t>(l.body)].name + "' node " + std::to_string(l.node_id) + " (" +
                  (l.body_frame ? "body" : "inertial") + " frame): " + l.history.Describe());
  }
  progress.Line("gravity = (" + Fmt(m.gravity_m_s2.x()) + ", " + Fmt(m.gravity_m_s2.y()) + ", " +
                Fmt(m.gravity_m_s2.z()) + ") m/s^2");
}

// The axial-force indicator of every modal body that has stiffening data (the same numbers as
// recover's, from the same case coefficients).
std::vector<std::pair<std::string, AxialIndicator>> AxialIndicators(const MultibodyModel& m, const TrajectoryData& tr) {
  std::vector<std::pair<std::string, AxialIndicator>> out;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const SceneBody& body = m.bodies[b];
    if (body.kind != BodyKind::kModal || body.stiffening_data.empty()) continue;
    out.emplace_back(body.name, ModalAxialForceIndicator(body.stiffening_data, tr.bodies[b], tr.time_s));
  }
  return out;
}

// The elastic deflection and rotation of every modal body with modes used.
std::vector<std::pair<std::string, LinearRange>> LinearRanges(const MultibodyModel& m, const TrajectoryData& tr) {
  std::vector<std::pair<std::string, LinearRange>> out;
  for (size_t b = 0; b < m.bodies.size(); ++b) {
    const SceneBody& body = m.bodies[b];
    if (body.kind != BodyKind::kModal || body.n_modes() == 0) continue;
    out.emplace_back(body.name,
                     ElasticLinearRange(body.phi, body.psi, body.node_ids, body.node_xyz_m, tr.bodies[b].a, tr.time_s));
  }
  return out;
}

}  // namespace

SummaryRecord SimSummary::Record() const {
  std::string names;
  for (const auto& s : stiffened) names += (names.empty() ? "" : ",") + s;
  SummaryRecord r = {{"formulation", formulation},
          {"n_bodies", std::to_string(n_bodies)},
          {"n_modes_total", std::to_string(n_modes_total)},
          {"n_output_steps", std::to_string(n_steps_out)},
          {"ida_steps", std::to_string(stats.steps)},
          {"ida_residual_evals", std::to_string(stats.residual_evals)},
          {"ida_jacobian_evals", std::to_string(stats.jacobian_evals)},
          {"ida_error_test_failures", std::to_string(stats.error_test_failures)},
          {"ida_nonlinear_failures", std::to_string(stats.nonlinear_failures)},
          {"rtol", Fmt(rtol)},
          {"atol", Fmt(atol)},
          {"integrator", integrator},
          {"redundant_constraint_rows", std::to_string(redundant_rows)},
          {"max_position_residual", Fmt(max_position_residual)},
          {"max_velocity_residual", Fmt(max_velocity_residual)},
          {"min_constraint_conditioning", Fmt(min_constraint_conditioning)},
          {"stiffened_bodies", names.empty() ? "-" : names},
          {"passes", std::to_string(passes)},
          {"seconds", Fmt(seconds)}};
  r.push_back({"error_weights", error_weights});
  if (integrator == "generalized_alpha") {
    r.push_back({"step_s", Fmt(step_s)});
    r.push_back({"rho_inf", Fmt(rho_inf)});
  }
  for (const auto& [body, ax] : axial) AddAxialSummary(body, ax, r);
  for (const auto& [body, lr] : linear_range) AddLinearRangeSummary(body, lr, r);
  return r;
}

void SimOptions::Validate() const {
  if (scene_path.empty()) throw InputError("--scene: a scene file is required");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  if (rtol && !(*rtol > 0 && std::isfinite(*rtol))) throw InputError("--rtol must be finite and > 0, got " + Fmt(*rtol));
  if (atol && !(*atol > 0 && std::isfinite(*atol))) throw InputError("--atol must be finite and > 0, got " + Fmt(*atol));
  if (rtol && !(*rtol >= kMinRtol && *rtol <= kMaxRtol)) {
    throw InputError("--rtol " + Fmt(*rtol) + " is outside the accepted range [" + Fmt(kMinRtol) + ", " + Fmt(kMaxRtol) + "]");
  }
  if (atol && !(*atol >= kMinAtol && *atol <= kMaxAtol)) {
    throw InputError("--atol " + Fmt(*atol) + " is outside the accepted range [" + Fmt(kMinAtol) + ", " + Fmt(kMaxAtol) +
                     "] (m, rad, modal coordinates in sqrt(kg) m, and their rates)");
  }
  if (csv_path.empty() != csv_body.empty()) throw InputError("--csv needs BODY=PATH");
  if (!formulation.empty() && formulation != "auto" && formulation != "planar" && formulation != "spatial") {
    throw InputError("--formulation: expected auto, planar or spatial, got '" + formulation + "'");
  }
  ParseOverrides(overrides);
  std::vector<std::string> inputs = {scene_path};
  for (const auto& kv : modes_overrides) inputs.push_back(kv.second);
  RequireDistinctOutput(output_path, inputs);
  if (!csv_path.empty()) {
    RequireDistinctOutput(csv_path, inputs);
    try {
      RequireDistinctOutput(csv_path, {output_path});
    } catch (const InputError&) {
      throw InputError("--csv: '" + csv_path + "' is also the trajectory file (-o); give two files");
    }
  }
}

std::string SimOptions::Describe() const {
  std::string s = "scene = " + scene_path + "\n";
  for (const auto& o : overrides) s += "set = " + o + "\n";
  s += "output = " + output_path + "\n";
  for (const auto& [body, path] : modes_overrides) s += "modes." + body + " = " + path + "\n";
  if (rtol) s += "rtol = " + Fmt(*rtol) + "\n";
  if (atol) s += "atol = " + Fmt(*atol) + "\n";
  if (!csv_path.empty()) s += "csv." + csv_body + " = " + csv_path + "\n";
  if (!formulation.empty()) s += "formulation = " + formulation + "\n";
  return s;
}

SimSummary RunSim(const SimOptions& options) {
  options.Validate();
  RemoveStaleOutput(options.output_path);
  if (!options.csv_path.empty()) RemoveStaleOutput(options.csv_path);
  Progress progress(options.quiet, "flexstress-sim");
  Scene scene = LoadScene(options.scene_path, options.modes_overrides, options.formulation,
                          ParseOverrides(options.overrides));
  if (options.rtol) scene.time.rtol = *options.rtol;
  if (options.atol) scene.time.atol = *options.atol;
  DescribeScene(scene, progress);
  WarnNodalBeams(scene);

  MultibodyResult r = SimulateMultibody(scene.multibody, scene.formulation, scene.time, progress);
  int passes = 1;
  std::vector<std::pair<std::string, AxialIndicator>> axial = AxialIndicators(scene.multibody, r.trajectory);
  // stiffening = "auto": the first pass is linear; a body whose axial force exceeds its threshold
  // is switched on, and the run is repeated.
  bool switched = false;
  for (size_t b = 0; b < scene.multibody.bodies.size(); ++b) {
    SceneBody& body = scene.multibody.bodies[b];
    if (body.stiffening_mode != StiffeningMode::kAuto) continue;
    for (const auto& [name, ax] : axial) {
      if (name != body.name || !(ax.ratio > body.stiffening_threshold)) continue;
      progress.Line("body '" + body.name + "': stiffening auto: the axial force reaches " + FormatNumber(100 * ax.ratio, "%.3g") +
                    " % of the Euler load (threshold " + FormatNumber(100 * body.stiffening_threshold, "%.3g") +
                    " %): geometric stiffening switched on, second pass");
      body.stiffened = switched = true;
    }
  }
  if (switched) {
    r = SimulateMultibody(scene.multibody, scene.formulation, scene.time, progress);
    axial = AxialIndicators(scene.multibody, r.trajectory);
    passes = 2;
  }
  const TrajectoryData& tr = r.trajectory;
  SimSummary summary;
  summary.formulation = FormulationName(scene.formulation);
  summary.n_bodies = static_cast<int>(scene.multibody.bodies.size());
  for (const auto& b : scene.multibody.bodies) summary.n_modes_total += b.n_modes();
  summary.n_steps_out = tr.time_s.size();
  summary.stats = r.stats;
  summary.rtol = scene.time.rtol;
  summary.atol = scene.time.atol;
  summary.integrator = scene.time.integrator;
  summary.error_weights = scene.time.error_weights;
  summary.step_s = scene.time.step_s;
  summary.rho_inf = scene.time.rho_inf;
  summary.redundant_rows = static_cast<int>(r.redundant_rows.size());
  summary.max_position_residual = tr.position_residual.maxCoeff();
  summary.max_velocity_residual = tr.velocity_residual.maxCoeff();
  summary.min_constraint_conditioning = r.worst_conditioning;
  for (const auto& b : scene.multibody.bodies) {
    if (b.stiffened) summary.stiffened.push_back(b.name);
  }
  summary.passes = passes;
  summary.axial = axial;
  summary.linear_range = LinearRanges(scene.multibody, tr);
  summary.seconds = r.seconds;
  progress.Done("integrated to t = " + Fmt(tr.time_s[tr.time_s.size() - 1]) + " s: " + std::to_string(r.stats.steps) +
                " steps, " + std::to_string(r.stats.residual_evals) + " residuals, " +
                std::to_string(r.stats.jacobian_evals) + " Jacobians, " + std::to_string(r.stats.error_test_failures) +
                " error-test failures, " + Fmt(r.seconds) + " s; max constraint residual " +
                Fmt(summary.max_position_residual) + " (position), " + Fmt(summary.max_velocity_residual) + " (velocity)");
  if (r.worst_conditioning < 1e-2 * r.start_conditioning) {
    progress.Line("warning: at t = " + Fmt(r.worst_conditioning_time_s) + " s the constraints were nearly singular "
                  "(sigma_min/sigma_max = " + Fmt(r.worst_conditioning) + ", " + Fmt(r.start_conditioning) +
                  " at the start, weakest along " + r.worst_conditioning_row +
                  "): the mechanism passed close to a toggle position; check the reactions there");
  }
  for (const auto& [name, ax] : axial) {
    const SceneBody* body = nullptr;
    for (const auto& b : scene.multibody.bodies) {
      if (b.name == name) body = &b;
    }
    progress.Line("body '" + name + "': axial force up to " + FormatNumber(100 * ax.ratio, "%.3g") + " % of its Euler load (" +
                  FormatNumber(ax.force_N, "%.4g") + " N at t = " + FormatNumber(ax.time_s, "%.4g") + " s), " +
                  (body->stiffened ? "stiffened" : ax.ratio > 0.01 ? "NOT stiffened: the linear model leaves out its "
                                                                     "stiffening or softening (stiffening = \"on\" or \"auto\")"
                                                                   : "linear"));
  }
  for (const auto& [name, lr] : summary.linear_range) {
    progress.Line(DescribeLinearRange(name, lr));
    if (!lr.exceeded()) continue;
    // Printed with -q too: the run is out of its model's range, whatever the user asked to see.
    std::string why;
    if (lr.deflection_exceeded()) why = "deflection above " + FormatNumber(100 * kSmallDeflectionRatio, "%.3g") + " % of the length";
    if (lr.rotation_exceeded()) {
      why += std::string(why.empty() ? "" : " and ") + "rotation above " + FormatNumber(kSmallRotation_rad, "%.3g") + " rad";
    }
    std::fprintf(stderr,
                 "flexstress-sim: warning: %s: %s, outside the small-deformation range of a floating-frame modal "
                 "body; its linear modes leave out the chord shortening and the large-rotation terms, so the trajectory "
                 "and the stresses from it are not reliable (stiffer or slower scene, or type = \"nodal_beam\")\n",
                 DescribeLinearRange(name, lr).c_str(), why.c_str());
  }
  const SummaryRecord record = summary.Record();
  // All outputs or none, the trajectory (the make target) renamed last (file-formats.md §1.7).
  OutputTransaction outputs(options.output_path);
  WriteTrajectoryFile(options.output_path, tr, {"flexstress-sim", options.Describe(), record});
  if (!options.csv_path.empty()) WriteTrajectoryCsv(options.csv_path, tr, options.csv_body);
  outputs.Commit();
  PrintSummary(progress, record);
  progress.Line("wrote " + options.output_path);
  return summary;
}

}  // namespace flexstress::sim
