// flexstress-sim: scene -> trajectory.
#include "sim/sim_run.h"

#include <cmath>
#include <cstdio>

#include "common/format.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/progress.h"
#include "common/stress_file.h"
#include "common/stress_points.h"
#include "common/trajectory_csv.h"
#include "common/trajectory_file.h"
#include "sim/fixed_body_simulation.h"
#include "sim/multibody_simulation.h"
#include "sim/scene.h"

namespace flexstress::sim {
namespace {
std::string Fmt(double v) { return FormatNumber(v); }

// Summary attributes every simulation writes: kind, sizes, IDA's counters, tolerances, time.
std::vector<std::pair<std::string, std::string>> RunSummary(const Scene& scene, const SimSummary& s) {
  return {{"kind", scene.kind},
          {"n_bodies", std::to_string(s.n_bodies)},
          {"n_output_steps", std::to_string(s.n_steps_out)},
          {"ida_steps", std::to_string(s.stats.steps)},
          {"ida_residual_evals", std::to_string(s.stats.residual_evals)},
          {"ida_jacobian_evals", std::to_string(s.stats.jacobian_evals)},
          {"ida_error_test_failures", std::to_string(s.stats.error_test_failures)},
          {"ida_nonlinear_failures", std::to_string(s.stats.nonlinear_failures)},
          {"rtol", Fmt(scene.time.rtol)},
          {"atol", Fmt(scene.time.atol)},
          {"seconds", Fmt(s.seconds)}};
}

std::string BodyName(const MultibodyModel& m, int body) {
  const BodyModel& b = m.bodies[static_cast<size_t>(body)];
  return b.nodal_beam >= 0 ? m.beams[static_cast<size_t>(b.nodal_beam)].name : b.name;
}

// Stress points on nodal beams, resolved; points on other bodies are left to flexstress-recover.
std::vector<NodalStressPoint> NodalPoints(const std::string& path, const MultibodyModel& m, const Progress& progress) {
  std::vector<NodalStressPoint> out;
  for (const StressPoint& p : LoadStressPoints(path)) {
    int beam = -1;
    for (size_t k = 0; k < m.beams.size(); ++k) {
      if (m.beams[k].name == p.body) beam = static_cast<int>(k);
    }
    if (beam < 0) {
      bool known = false;
      for (const auto& b : m.bodies) known = known || (b.nodal_beam < 0 && b.name == p.body);
      if (!known) throw InputError(AtLocation(path, p.line, "point '" + p.name + "': the scene has no body '" + p.body + "'"));
      progress.Line("point '" + p.name + "' is on body '" + p.body + "', not a nodal beam: left to flexstress-recover");
      continue;
    }
    const NodalBeamModel& nb = m.beams[static_cast<size_t>(beam)];
    NodalStressPoint q;
    q.name = p.name;
    q.beam = beam;
    q.element = nb.ElementIndex(p.element_id);
    if (q.element < 0) {
      throw InputError(AtLocation(path, p.line, "point '" + p.name + "': nodal beam '" + p.body + "' has no element " +
                                                    std::to_string(p.element_id) + " (see " + nb.model_path + ")"));
    }
    if (p.fibre == "+z" || p.fibre == "-z" || (p.explicit_offset && p.z_m != 0.0)) {
      throw InputError(AtLocation(path, p.line, "point '" + p.name + "': a planar nodal beam bends in its x-y plane only; "
                                                    "give fibre = \"top\" or \"bottom\", or y_m"));
    }
    q.xi = p.xi;
    q.y_m = p.explicit_offset ? p.y_m : p.fibre == "top" ? nb.y_extreme_m : -nb.y_extreme_m;
    out.push_back(q);
  }
  if (out.empty()) throw InputError(path + ": no point lies on a nodal beam of the scene (sim evaluates only those)");
  return out;
}

void DescribeMultibody(const Scene& scene, const Progress& progress) {
  const MultibodyModel& m = scene.multibody;
  const bool planar = scene.formulation == Formulation::kPlanar;
  progress.Line("scene '" + scene.file + "': multibody, " + (planar ? "planar" : "spatial") + " formulation (" +
                scene.formulation_reason + "), t_end = " + Fmt(scene.time.t_end_s) + " s, output every " +
                Fmt(scene.time.output_step_s) + " s, rtol = " + Fmt(scene.time.rtol) + ", atol = " + Fmt(scene.time.atol));
  for (const auto& nb : m.beams) {
    progress.Line("body '" + nb.name + "': nodal beam, " + std::to_string(nb.elements.size()) +
                  " co-rotational Euler-Bernoulli elements (" + std::to_string(nb.n_nodes()) + " nodes), " +
                  (nb.consistent_mass ? "consistent" : "lumped") + " mass " + Fmt(nb.node_mass_kg.sum()) + " kg, " +
                  (nb.beta_s > 0 ? "stiffness-proportional damping beta = " + Fmt(nb.beta_s) + " s (ratio " +
                                       Fmt(nb.damping_ratio) + " at " + Fmt(nb.omega1_rad_s / (2 * M_PI)) +
                                       " Hz, growing with frequency)"
                                 : std::string("undamped")) +
                  ", from " + nb.model_path);
  }
  for (const auto& b : m.bodies) {
    if (b.nodal_beam >= 0) continue;
    std::string line = "body '" + b.name + "': ";
    if (b.flexible) {
      std::string freqs;
      for (int i = 0; i < b.n_modes(); ++i) freqs += (i ? ", " : "") + Fmt(b.omega_rad_s[i] / (2 * M_PI));
      line += "flexible, " + std::to_string(b.n_modes()) + " modes (f [Hz] = " + (freqs.empty() ? "-" : freqs) +
              "), damping ratio " + (b.n_modes() ? Fmt(b.damping_ratio.maxCoeff()) : "-") + ", from " + b.modes_path;
    } else {
      line += "rigid" + (b.modes_path.empty() ? std::string() : ", masses from " + b.modes_path);
    }
    line += ", mass " + Fmt(b.inertia.mass_kg) + " kg";
    progress.Line(line);
  }
  auto side = [&](const JointSide& s) {
    if (s.body < 0) return std::string("ground");
    const BodyModel& b = m.bodies[static_cast<size_t>(s.body)];
    return (b.nodal_beam >= 0 ? m.beams[static_cast<size_t>(b.nodal_beam)].name : b.name) + " node " + std::to_string(s.node_id);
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
                  BodyName(m, l.body) + "' node " + std::to_string(l.node_id) + " (" +
                  (l.body_frame ? "body" : "inertial") + " frame): " + l.history.Describe());
  }
  progress.Line("gravity = (" + Fmt(m.gravity_m_s2.x()) + ", " + Fmt(m.gravity_m_s2.y()) + ", " +
                Fmt(m.gravity_m_s2.z()) + ") m/s^2");
}

}  // namespace

static SimSummary RunMultibody(const SimOptions& options, const Scene& scene, Progress& progress) {
  DescribeMultibody(scene, progress);
  std::vector<NodalStressPoint> points;
  if (!options.points_path.empty()) points = NodalPoints(options.points_path, scene.multibody, progress);
  const MultibodyResult r = SimulateMultibody(scene.multibody, scene.formulation, scene.time, progress, points);
  SimSummary summary;
  summary.n_bodies = static_cast<int>(scene.multibody.bodies.size());
  for (const auto& b : scene.multibody.bodies) summary.n_modes_total += b.n_modes();
  summary.n_steps_out = r.trajectory.time_s.size();
  summary.stats = r.stats;
  summary.seconds = r.seconds;
  const TrajectoryData& tr = r.trajectory;
  progress.Done("integrated to t = " + Fmt(tr.time_s[tr.time_s.size() - 1]) + " s: " + std::to_string(r.stats.steps) +
                " steps, " + std::to_string(r.stats.residual_evals) + " residuals, " +
                std::to_string(r.stats.jacobian_evals) + " Jacobians, " + std::to_string(r.stats.error_test_failures) +
                " error-test failures, " + Fmt(r.seconds) + " s; max constraint residual " +
                Fmt(tr.position_residual.maxCoeff()) + " (position), " + Fmt(tr.velocity_residual.maxCoeff()) + " (velocity)");
  if (r.worst_conditioning < 1e-2 * r.start_conditioning) {
    progress.Line("warning: at t = " + Fmt(r.worst_conditioning_time_s) + " s the constraints were nearly singular "
                  "(sigma_min/sigma_max = " + Fmt(r.worst_conditioning) + ", " + Fmt(r.start_conditioning) + " at the start, weakest along " + r.worst_conditioning_row +
                  "): the mechanism passed close to a toggle position; check the reactions there");
  }
  Provenance p{"flexstress-sim", options.Describe(), RunSummary(scene, summary)};
  p.summary.insert(p.summary.end(),
               {{"formulation", scene.formulation == Formulation::kPlanar ? "planar" : "spatial"},
                {"redundant_constraint_rows", std::to_string(r.redundant_rows.size())},
                {"max_position_residual", Fmt(tr.position_residual.maxCoeff())},
                {"max_velocity_residual", Fmt(tr.velocity_residual.maxCoeff())},
                {"min_constraint_conditioning", Fmt(r.worst_conditioning)}});
  // Axial force of each nodal beam against its Euler load: the same indicator recover gives for
  // modal bodies, here from the geometrically exact model itself.
  for (size_t k = 0; k < scene.multibody.beams.size(); ++k) {
    const NodalBeamModel& nb = scene.multibody.beams[k];
    const AxialForcePeak& a = r.axial_peaks[k];
    const double ratio = std::abs(a.force_N) / nb.EulerLoad();
    progress.Line("nodal beam '" + nb.name + "': largest axial force " + Fmt(a.force_N) + " N (" +
                  (a.force_N >= 0 ? "tension" : "compression") + ") at t = " + Fmt(a.time_s) + " s in element " +
                  std::to_string(a.element_id) + ", " + FormatNumber(100 * ratio, "%.3g") +
                  " % of its pinned-pinned Euler load " + Fmt(nb.EulerLoad()) + " N");
    p.summary.push_back({"axial_force_ratio." + nb.name, FormatNumber(ratio, "%.10g")});
    p.summary.push_back({"axial_force_N." + nb.name, FormatNumber(a.force_N, "%.10g")});
    p.summary.push_back({"axial_force_time_s." + nb.name, FormatNumber(a.time_s, "%.10g")});
  }
  if (!points.empty()) {
    WriteStressFile(options.stress_path, r.nodal_stress, p);
    if (!options.stress_csv_path.empty()) WriteStressCsv(options.stress_csv_path, r.nodal_stress);
    progress.Line("wrote " + options.stress_path + " (method nodal, " + std::to_string(points.size()) + " points)");
  }
  WriteTrajectoryFile(options.output_path, tr, p);
  if (!options.csv_path.empty()) WriteTrajectoryCsv(options.csv_path, tr, options.csv_body);
  progress.Line("wrote " + options.output_path);
  return summary;
}

void SimOptions::Validate() const {
  if (scene_path.empty()) throw InputError("--scene: a scene file is required");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  if (rtol < 0 || atol < 0 || !std::isfinite(rtol) || !std::isfinite(atol)) {
    throw InputError("--rtol/--atol must be > 0");
  }
  if (csv_path.empty() != csv_body.empty()) throw InputError("--csv needs BODY=PATH");
  if (points_path.empty() != stress_path.empty()) throw InputError("--points and --stress go together");
  if (!stress_csv_path.empty() && stress_path.empty()) throw InputError("--stress-csv needs --points and --stress");
  if (!formulation.empty() && formulation != "auto" && formulation != "planar" && formulation != "spatial") {
    throw InputError("--formulation: expected auto, planar or spatial, got '" + formulation + "'");
  }
  std::vector<std::string> inputs = {scene_path};
  for (const auto& kv : modes_overrides) inputs.push_back(kv.second);
  RequireDistinctOutput(output_path, inputs);
  if (!csv_path.empty()) RequireDistinctOutput(csv_path, inputs);
  if (!points_path.empty()) inputs.push_back(points_path);
  for (const auto* out : {&stress_path, &stress_csv_path}) {
    if (!out->empty()) RequireDistinctOutput(*out, inputs);
  }
}

std::string SimOptions::Describe() const {
  std::string s = "scene = " + scene_path + "\noutput = " + output_path + "\n";
  for (const auto& [body, path] : modes_overrides) s += "modes." + body + " = " + path + "\n";
  if (rtol > 0) s += "rtol = " + Fmt(rtol) + "\n";
  if (atol > 0) s += "atol = " + Fmt(atol) + "\n";
  if (!csv_path.empty()) s += "csv." + csv_body + " = " + csv_path + "\n";
  if (!formulation.empty()) s += "formulation = " + formulation + "\n";
  if (!points_path.empty()) s += "points = " + points_path + "\nstress = " + stress_path + "\n";
  if (!stress_csv_path.empty()) s += "stress_csv = " + stress_csv_path + "\n";
  return s;
}

SimSummary RunSim(const SimOptions& options) {
  options.Validate();
  RemoveStaleOutput(options.output_path);
  for (const auto* out : {&options.csv_path, &options.stress_path, &options.stress_csv_path}) {
    if (!out->empty()) RemoveStaleOutput(*out);
  }
  Progress progress(options.quiet, "flexstress-sim");
  Scene scene = LoadScene(options.scene_path, options.modes_overrides, options.formulation);
  if (options.rtol > 0) scene.time.rtol = options.rtol;
  if (options.atol > 0) scene.time.atol = options.atol;

  if (scene.kind == "multibody") return RunMultibody(options, scene, progress);
  // What was modelled, before any work.
  progress.Line("scene '" + scene.file + "': " + scene.kind + ", t_end = " + Fmt(scene.time.t_end_s) +
                " s, output every " + Fmt(scene.time.output_step_s) + " s, rtol = " + Fmt(scene.time.rtol) +
                ", atol = " + Fmt(scene.time.atol));
  SimSummary summary;
  for (const auto& b : scene.bodies) {
    std::string freqs;
    for (int i = 0; i < b.n_modes; ++i) freqs += (i ? ", " : "") + Fmt(b.modes.omega_rad_s[i] / (2 * M_PI));
    progress.Line("body '" + b.name + "': flexible, ground-fixed, " + std::to_string(b.n_modes) + " of " +
                  std::to_string(b.modes.n_modes()) + " modes (f [Hz] = " + freqs + "), damping ratio " +
                  (b.n_modes ? Fmt(b.damping_ratio.maxCoeff()) : "-"));
    summary.n_modes_total += b.n_modes;
  }
  for (const auto& l : scene.loads) {
    progress.Line("load '" + l.name + "' on body '" + scene.bodies[static_cast<size_t>(l.body)].name + "' node " +
                  std::to_string(l.node_id) + ": " + l.history.Describe());
  }
  const SimulationResult r = SimulateFixedBodies(scene, progress);
  summary.n_bodies = static_cast<int>(scene.bodies.size());
  summary.n_steps_out = r.trajectory.time_s.size();
  summary.stats = r.stats;
  summary.seconds = r.seconds;
  progress.Done("integrated to t = " + Fmt(r.trajectory.time_s[r.trajectory.time_s.size() - 1]) + " s: " +
                std::to_string(r.stats.steps) + " steps, " + std::to_string(r.stats.residual_evals) +
                " residuals, " + std::to_string(r.stats.jacobian_evals) + " Jacobians, " +
                std::to_string(r.stats.error_test_failures) + " error-test failures, " + Fmt(r.seconds) + " s");
  const Provenance p{"flexstress-sim", options.Describe(), RunSummary(scene, summary)};
  WriteTrajectoryFile(options.output_path, r.trajectory, p);
  if (!options.csv_path.empty()) WriteTrajectoryCsv(options.csv_path, r.trajectory, options.csv_body);
  progress.Line("wrote " + options.output_path);
  return summary;
}

}  // namespace flexstress::sim
