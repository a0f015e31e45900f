// flexstress-recover: superposition at stress points.
#include "recover/recover_run.h"

#include <chrono>
#include <cstdio>
#include <map>

#include "common/format.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/influence_file.h"
#include "common/progress.h"
#include "common/stress_file.h"
#include "common/trajectory_csv.h"
#include "common/trajectory_file.h"
#include "common/stress_points.h"
#include "recover/superposition.h"

namespace flexstress::recover {
namespace {

std::string Fmt(double v) { return FormatNumber(v, "%.4g"); }

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

void RecoverOptions::Validate() const {
  if (trajectory_path.empty()) throw InputError("--trajectory: a trajectory file is required");
  if (influence_paths.empty()) throw InputError("--influence: at least one influence file is required");
  if (points_path.empty()) throw InputError("--points: a stress-point file is required");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  if (methods.empty()) throw InputError("--methods: at least one of mam, mdm");
  for (const auto& m : methods) {
    if (m != "mam" && m != "mdm") throw InputError("--methods: unknown method '" + m + "' (expected mam, mdm)");
  }
  std::vector<std::string> inputs = influence_paths;
  inputs.push_back(trajectory_path);
  inputs.push_back(points_path);
  RequireDistinctOutput(output_path, inputs);
  if (!csv_path.empty()) RequireDistinctOutput(csv_path, inputs);
}

std::string RecoverOptions::Describe() const {
  std::string s = "trajectory = " + trajectory_path + "\n";
  for (const auto& p : influence_paths) s += "influence = " + p + "\n";
  s += "points = " + points_path + "\noutput = " + output_path + "\n";
  if (!csv_path.empty()) s += "csv = " + csv_path + "\n";
  s += "methods =";
  for (const auto& m : methods) s += " " + m;
  return s + "\n";
}

RecoverSummary RunRecover(const RecoverOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.Validate();
  RemoveStaleOutput(options.output_path);
  if (!options.csv_path.empty()) RemoveStaleOutput(options.csv_path);
  Progress progress(options.quiet, "flexstress-recover");

  const bool csv_in = EndsWith(options.trajectory_path, ".csv");
  const TrajectoryData traj =
      csv_in ? ReadTrajectoryCsv(options.trajectory_path) : ReadTrajectoryFile(options.trajectory_path);
  std::vector<StressPoint> points = LoadStressPoints(options.points_path);
  std::map<std::string, std::pair<InfluenceData, std::string>> influences;
  for (const auto& path : options.influence_paths) {
    InfluenceData inf = ReadInfluenceFile(path);
    const std::string body = inf.body;
    if (influences.count(body)) throw InputError(path + ": a second influence file for body '" + body + "'");
    influences.emplace(body, std::pair{std::move(inf), path});
  }

  StressData out;
  out.time_s = traj.time_s;
  const long n_t = traj.time_s.size();
  const long n_p = static_cast<long>(points.size());
  // A rigid trajectory (no modes) makes MAM the QSR method and MDM meaningless.
  bool any_modes = false;
  for (const auto& p : points) any_modes = any_modes || traj.Body(p.body, options.trajectory_path).n_modes() > 0;
  for (const auto& m : options.methods) {
    if (m == "mam") out.methods.push_back(any_modes ? "mam" : "qsr");
    if (m == "mdm" && any_modes) out.methods.push_back("mdm");
  }
  for (size_t k = 0; k < out.methods.size(); ++k) out.sxx_Pa.push_back(Eigen::MatrixXd::Zero(n_t, n_p));
  for (const auto& p : points) {
    out.points.push_back(p.name);
    out.point_bodies.push_back(p.body);
  }

  RecoverSummary summary;
  std::map<std::string, std::vector<long>> points_of_body;
  for (long k = 0; k < n_p; ++k) points_of_body[points[static_cast<size_t>(k)].body].push_back(k);
  for (const auto& [body_name, idx] : points_of_body) {
    auto it = influences.find(body_name);
    if (it == influences.end()) {
      throw InputError(AtLocation(options.points_path, points[static_cast<size_t>(idx[0])].line,
                                  "point '" + points[static_cast<size_t>(idx[0])].name + "' is on body '" + body_name +
                                      "', but no --influence file is for that body"));
    }
    const InfluenceData& inf = it->second.first;
    const BodyTrajectory& body = traj.Body(body_name, options.trajectory_path);
    CheckCompatible(body, options.trajectory_path, inf, it->second.second);
    std::vector<StressPoint> body_points;
    for (long k : idx) body_points.push_back(points[static_cast<size_t>(k)]);
    const Eigen::MatrixXd G = PointWeights(inf, body_points, options.points_path);
    const BodyStress s = Superpose(inf, body, G);
    for (size_t m = 0; m < out.methods.size(); ++m) {
      const Eigen::MatrixXd& src = out.methods[m] == "mdm" ? s.mdm_Pa : s.mam_Pa;
      for (size_t j = 0; j < idx.size(); ++j) out.sxx_Pa[m].col(idx[j]) = src.col(static_cast<long>(j));
    }
    summary.residuals.push_back({body_name, s.equilibrium_residual, inf.supports_are_real});
    progress.Line("body '" + body_name + "': " + std::to_string(idx.size()) + " points, " +
                  std::to_string(inf.cases.size()) + " cases (" + inf.case_set + " set), " +
                  std::to_string(body.n_modes()) + " modes, " +
                  (inf.supports_are_real ? "support reaction ratio " : "equilibrium residual ") +
                  Fmt(s.equilibrium_residual) + (inf.supports_are_real ? " (real ground supports)" : ""));
    {
      const AxialIndicator ax = AxialForceIndicator(inf, body, traj.time_s);
      summary.axial.emplace_back(body_name, ax);
      if (!ax.available) {
        progress.Line("body '" + body_name + "': no element lengths in " + it->second.second +
                      " (an older file): axial-force indicator skipped");
      } else if (ax.ratio > 0.01) {
        // Printed even with -q: it says the linear model may be off, not how the run went.
        std::fprintf(stderr, "flexstress-recover: warning: body '%s': the axial force reaches %.3g %% of its Euler load "
                     "(%s %.4g N at t = %.6g s; pi^2 E I / L^2 = %.4g N as a pinned-pinned column of length %.4g m). "
                     "A linear floating-frame model leaves out the change of bending stiffness this causes "
                     "(%s); a geometrically nonlinear model shows how much it matters.\n",
                     body_name.c_str(), 100 * ax.ratio, ax.force_N < 0 ? "compression" : "tension",
                     std::abs(ax.force_N), ax.time_s, ax.euler_load_N, inf.element_length_m.sum(),
                     ax.force_N < 0 ? "softer in compression" : "stiffer in tension");
      } else {
        progress.Line("body '" + body_name + "': axial force at most " + Fmt(100 * ax.ratio) + " % of its Euler load");
      }
    }
  }
  summary.n_points = static_cast<int>(n_p);
  summary.n_steps = n_t;
  summary.methods = out.methods;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  Provenance p{"flexstress-recover", options.Describe(),
               {{"n_points", std::to_string(n_p)}, {"n_steps", std::to_string(n_t)}, {"seconds", Fmt(summary.seconds)}}};
  for (const auto& r : summary.residuals) p.summary.emplace_back("equilibrium_residual." + r.body, Fmt(r.equilibrium_residual));
  auto precise = [](double v) { return FormatNumber(v, "%.10g"); };
  for (const auto& [b, ax] : summary.axial) {
    if (!ax.available) continue;
    p.summary.emplace_back("axial_force_ratio." + b, precise(ax.ratio));
    p.summary.emplace_back("axial_force_ratio_time_s." + b, precise(ax.time_s));
    p.summary.emplace_back("axial_force_N." + b, precise(ax.force_N));
    p.summary.emplace_back("euler_load_N." + b, precise(ax.euler_load_N));
  }
  WriteStressFile(options.output_path, out, p);
  if (!options.csv_path.empty()) WriteStressCsv(options.csv_path, out);
  std::string methods;
  for (const auto& m : out.methods) methods += (methods.empty() ? "" : ", ") + m;
  progress.Line("wrote " + options.output_path + (options.csv_path.empty() ? "" : " and " + options.csv_path) + ": " +
                std::to_string(n_p) + " points x " + std::to_string(n_t) + " steps (" + methods + ") in " +
                Fmt(summary.seconds) + " s");
  return summary;
}

}  // namespace flexstress::recover
