// flexstress-recover: superposition (modal and rigid bodies) or nodal-beam resultants at stress points.
#include "recover/recover_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>
#include <map>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/field_file.h"
#include "common/format.h"
#include "common/influence_file.h"
#include "common/progress.h"
#include "common/stress_file.h"
#include "common/stress_points.h"
#include "common/trajectory_csv.h"
#include "common/toml_table.h"
#include "common/trajectory_file.h"
#include "recover/chunked_superposition.h"
#include "recover/fatigue.h"
#include "recover/gemm.h"
#include "recover/hot_spots.h"
#include "recover/nodal_recovery.h"
#include "recover/rainflow.h"
#include "recover/point_weights.h"
#include "recover/solid_points.h"
#include "recover/stress_measures.h"
#include "recover/superposition.h"

namespace flexstress::recover {
namespace {

std::string Fmt(double v) { return FormatNumber(v, "%.4g"); }

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

const char* MethodName(Method m) {
  switch (m) {
    case Method::kMam: return "mam";
    case Method::kMdm: return "mdm";
    case Method::kMamKg: return "mam_kg";
    case Method::kNodal: return "nodal";
  }
  return "?";
}

void ReportAxial(const Progress& progress, const std::string& body, const AxialIndicator& ax, const std::string& source) {
  if (!ax.available) {
    progress.Line("body '" + body + "': no element lengths in " + source + " (an older file): axial-force indicator skipped");
  } else if (ax.ratio > 0.01) {
    // Printed even with -q: it says the linear model may be off, not how the run went.
    std::fprintf(stderr, "flexstress-recover: warning: body '%s': the axial force reaches %.3g %% of its Euler load "
                 "(%s %.4g N at t = %.6g s in element %ld; pi^2 E I / L^2 = %.4g N as a pinned-pinned column of length "
                 "%.4g m). A linear floating-frame model leaves out the change of bending stiffness this causes "
                 "(%s); a geometrically nonlinear model shows how much it matters.\n",
                 body.c_str(), 100 * ax.ratio, ax.force_N < 0 ? "compression" : "tension", std::abs(ax.force_N), ax.time_s,
                 ax.element_id, ax.euler_load_N, ax.length_m, ax.force_N < 0 ? "softer in compression" : "stiffer in tension");
  } else {
    progress.Line("body '" + body + "': axial force at most " + Fmt(100 * ax.ratio) + " % of its Euler load");
  }
}

// The axial-force indicator of a frame body by MAM, a chunk of steps at a time: the element
// forces of a long run are never held whole.
AxialIndicator ChunkedAxialIndicator(const InfluenceData& inf, const BodyTrajectory& body, const Eigen::VectorXd& time_s,
                                     long chunk_steps) {
  const Eigen::MatrixXd rows = AxialForceRows(inf.elements);
  const Eigen::MatrixXd case_rows = rows * inf.case_resultants, mode_rows = rows * inf.modal_resultants;
  const bool planar = inf.case_set != CaseSet::kGeneral;
  const long n_t = time_s.size();
  const long chunk = chunk_steps > 0 ? std::min(chunk_steps, n_t) : ChunkSteps(rows.rows(), 1, n_t);
  ChunkedSuperposition chunks(inf, body);
  Eigen::MatrixXd block(rows.rows(), chunk);
  AxialIndicator best;
  for (long t0 = 0; t0 < n_t; t0 += chunk) {
    const long n = std::min(chunk, n_t - t0);
    chunks.Load(t0, n);
    auto b = block.leftCols(n);
    chunks.Mam(case_rows, mode_rows, b);
    const AxialIndicator a = AxialForceIndicator(inf.elements, planar, b.transpose(), time_s.segment(t0, n));
    if (t0 == 0 || a.ratio > best.ratio) best = a;
  }
  return best;
}

std::string PointLocation(const StressPoint& p) {
  switch (p.kind) {
    case PointKind::kBeamFibre:
      return "element " + std::to_string(p.element_id) + " xi " + FormatNumber(p.xi, "%.6g") + " fibre " +
             (p.explicit_offset || p.fibre.empty() ? "" : p.fibre + " ") + "y " + FormatNumber(p.y_m, "%.6g") + " m z " +
             FormatNumber(p.z_m, "%.6g") + " m";
    case PointKind::kSolidNode: return "node " + std::to_string(p.node_id);
    case PointKind::kSolidIntegrationPoint:
      return "element " + std::to_string(p.element_id) + " integration point " + std::to_string(p.ip);
    case PointKind::kSolidCoordinates:
      return "at (" + FormatNumber(p.at_m.x(), "%.6g") + ", " + FormatNumber(p.at_m.y(), "%.6g") + ", " +
             FormatNumber(p.at_m.z(), "%.6g") + ") m";
  }
  return "";
}

// MAM - MDM per point (METHOD.md §6.3: it measures what the truncated modes carry statically).
void MamMdmDifference(StressData& out, RecoverSummary& summary) {
  long mam = -1, mdm = -1;
  for (size_t k = 0; k < out.methods.size(); ++k) {
    if ((out.methods[k] == "mam" || out.methods[k] == "mam_kg") && mam < 0) mam = static_cast<long>(k);
    if (out.methods[k] == "mdm") mdm = static_cast<long>(k);
  }
  if (mam < 0 || mdm < 0) return;
  const Eigen::MatrixXd& A = out.stress_Pa[static_cast<size_t>(mam)];
  const Eigen::MatrixXd& B = out.stress_Pa[static_cast<size_t>(mdm)];
  const long n_p = A.cols();
  out.mam_mdm_max_Pa.resize(n_p);
  out.mam_mdm_time_s.resize(n_p);
  out.mam_range_Pa.resize(n_p);
  for (long p = 0; p < n_p; ++p) {
    Eigen::Index t = 0;
    out.mam_mdm_max_Pa[p] = (A.col(p) - B.col(p)).cwiseAbs().maxCoeff(&t);
    out.mam_mdm_time_s[p] = out.time_s[t];
    out.mam_range_Pa[p] = A.col(p).maxCoeff() - A.col(p).minCoeff();
    const double ratio = out.mam_mdm_max_Pa[p] / std::max(out.mam_range_Pa[p], 1e-300);
    if (out.mam_range_Pa[p] > 0 && (summary.mam_mdm_point.empty() || ratio > summary.mam_mdm_ratio)) {
      summary.mam_mdm_point = out.points[static_cast<size_t>(p)];
      summary.mam_mdm_ratio = ratio;
      summary.mam_mdm_time_s = out.mam_mdm_time_s[p];
    }
  }
}

std::string DescribeSpec(const FatigueSpec& f) {
  std::string s = "Basquin N = " + FormatNumber(f.reference_cycles, "%.6g") + " (" +
                  FormatNumber(f.reference_range_Pa, "%.6g") + " Pa / range)^" + FormatNumber(f.slope, "%.6g");
  if (f.cutoff_range_Pa > 0) s += ", no damage below " + FormatNumber(f.cutoff_range_Pa, "%.6g") + " Pa";
  if (f.mean_correction == MeanStressCorrection::kGoodman) {
    s += ", Goodman with S_u = " + FormatNumber(f.ultimate_strength_Pa, "%.6g") + " Pa";
  }
  if (f.repeats != 1) s += ", history repeated " + FormatNumber(f.repeats, "%.6g") + " times";
  return s + ", rainflow ASTM E1049, Palmgren-Miner";
}

void CountFatigue(const FatigueSpec& spec, const std::string& spec_file, StressData& out, RecoverSummary& summary,
                  const Progress& progress) {
  const long n_p = static_cast<long>(out.points.size()), n_t = out.time_s.size();
  for (size_t m = 0; m < out.methods.size(); ++m) {
    StressData::Fatigue f;
    f.method = out.methods[m];
    f.spec = DescribeSpec(spec);
    f.damage.resize(n_p);
    f.max_range_Pa.resize(n_p);
    f.equivalent_range_Pa.resize(n_p);
    f.cycles.resize(n_p);
    for (long p = 0; p < n_p; ++p) {
      const std::vector<RainflowCycle> cycles = RainflowCount(out.stress_Pa[m].col(p).data(), n_t);
      FatigueResult r;
      try {
        r = AssessFatigue(cycles, spec);
      } catch (const NumericalError& e) {
        throw NumericalError(spec_file + ": point '" + out.points[static_cast<size_t>(p)] + "' (" + f.method +
                             "): " + e.what());
      }
      f.damage[p] = r.damage;
      f.max_range_Pa[p] = r.max_range_Pa;
      f.equivalent_range_Pa[p] = r.equivalent_range_Pa;
      f.cycles[p] = r.n_cycles_full + 0.5 * r.n_cycles_half;
      if (r.damage > summary.max_damage) {
        summary.max_damage = r.damage;
        summary.damage_point = out.points[static_cast<size_t>(p)];
        summary.damage_method = f.method;
      }
    }
    out.fatigue.push_back(f);
  }
  progress.Line("fatigue (" + DescribeSpec(spec) + "): largest damage " + FormatNumber(summary.max_damage, "%.4g") +
                " at point '" + summary.damage_point + "' by " + summary.damage_method);
}

// Outputs are checked before they are committed: an input that passed its checks can still give
// a non-finite stress (a fibre offset of 1e300 m).
void RequireFinite(const Eigen::MatrixXd& v, const StressData& out, const std::string& output) {
  for (long p = 0; p < v.cols(); ++p) {
    for (long t = 0; t < v.rows(); ++t) {
      if (!std::isfinite(v(t, p))) {
        throw NumericalError(output + ": the stress at point '" + out.points[static_cast<size_t>(p)] + "' is " +
                             FormatNumber(v(t, p)) + " at step " + std::to_string(t) + " (t = " +
                             FormatNumber(out.time_s[t]) + " s); nothing was written (check the point's offsets and the "
                             "influence file's sections)");
      }
    }
  }
}

}  // namespace

Method ParseMethod(const std::string& name) {
  for (Method m : {Method::kMam, Method::kMdm, Method::kMamKg, Method::kNodal}) {
    if (name == MethodName(m)) return m;
  }
  throw InputError("--methods: unknown method '" + name + "' (expected mam, mdm, mam_kg or nodal)");
}

void RecoverOptions::Validate() const {
  if (trajectory_path.empty()) throw InputError("--trajectory: a trajectory file is required");
  if (points_path.empty() && hotspots <= 0) {
    throw InputError("--points: a stress-point file is required (or --hotspots N to find the points)");
  }
  if (!points_path.empty() && hotspots < 0) throw InputError("--hotspots: the number of hot spots must be >= 0");
  if (hotspots > 100000) throw InputError("--hotspots " + std::to_string(hotspots) + ": at most 100000 per body");
  if (!(std::isfinite(hotspots_from_s) && hotspots_from_s >= 0)) {
    throw InputError("--hotspots-from " + FormatNumber(hotspots_from_s) + ": the start of the hot-spot ranking must be a time >= 0 s");
  }
  if (hotspots_from_s > 0 && hotspots <= 0) throw InputError("--hotspots-from needs --hotspots N");
  if (output_path.empty()) throw InputError("--output: an output file is required");
  if (field_every < 0) throw InputError("--field-every: the step interval must be >= 1 (0: about 200 frames)");
  if (chunk_steps < 0) throw InputError("--chunk-steps: must be >= 1 (0: by the memory budget)");
  ParseMeasure(criterion);
  ParseOverrides(overrides);
  std::vector<std::string> inputs = influence_paths;
  inputs.push_back(trajectory_path);
  if (!points_path.empty()) inputs.push_back(points_path);
  if (!fatigue_path.empty()) inputs.push_back(fatigue_path);
  std::vector<std::string> outputs = {output_path};
  if (!csv_path.empty()) outputs.push_back(csv_path);
  if (!field_path.empty()) {
    if (field_path.size() < 5 || field_path.compare(field_path.size() - 5, 5, ".xdmf") != 0) {
      throw InputError("--field " + field_path + ": the field output must end in .xdmf (its data go beside it in .h5)");
    }
    outputs.push_back(field_path);
    outputs.push_back(FieldFileWriter::DataPathFor(field_path));
  }
  for (size_t k = 0; k < outputs.size(); ++k) {
    std::vector<std::string> others = inputs;
    others.insert(others.end(), outputs.begin(), outputs.begin() + static_cast<long>(k));
    RequireDistinctOutput(outputs[k], others);
  }
}

std::string RecoverOptions::Describe() const {
  std::string s = "trajectory = " + trajectory_path + "\n";
  for (const auto& p : influence_paths) s += "influence = " + p + "\n";
  if (!points_path.empty()) s += "points = " + points_path + "\n";
  if (hotspots > 0) s += "hotspots = " + std::to_string(hotspots) + "\n";
  if (hotspots > 0 || !field_path.empty()) s += "criterion = " + criterion + "\n";
  if (hotspots_from_s > 0) s += "hotspots_from_s = " + FormatNumber(hotspots_from_s, "%.17g") + "\n";
  if (!field_path.empty()) s += "field = " + field_path + "\nfield_every = " + std::to_string(field_every) + "\n";
  if (chunk_steps > 0) s += "chunk_steps = " + std::to_string(chunk_steps) + "\n";
  if (!fatigue_path.empty()) s += "fatigue = " + fatigue_path + "\n";
  for (const auto& o : overrides) s += "set = " + o + "\n";
  s += "output = " + output_path + "\n";
  if (!csv_path.empty()) s += "csv = " + csv_path + "\n";
  s += "methods =";
  for (const auto& m : methods) s += std::string(" ") + MethodName(m);
  return s + (methods.empty() ? " by body kind\n" : "\n");
}

SummaryRecord RecoverSummary::Record() const {
  std::string names;
  for (const auto& m : methods) names += (names.empty() ? "" : ",") + m;
  SummaryRecord r = {{"methods", names}, {"n_points", std::to_string(n_points)}, {"n_steps", std::to_string(n_steps)},
                     {"seconds", Fmt(seconds)}};
  for (const auto& b : residuals) {
    r.emplace_back("equilibrium_residual." + b.body, Fmt(b.equilibrium_residual));
    r.emplace_back("equilibrium_residual_step." + b.body, std::to_string(b.worst_step));
  }
  if (!mam_mdm_point.empty()) {
    r.emplace_back("mam_mdm.worst_point", mam_mdm_point);
    r.emplace_back("mam_mdm.worst_ratio_of_range", Fmt(mam_mdm_ratio));
    r.emplace_back("mam_mdm.worst_time_s", Fmt(mam_mdm_time_s));
  }
  if (max_damage >= 0) {
    r.emplace_back("fatigue.max_damage", Fmt(max_damage));
    r.emplace_back("fatigue.max_damage_point", damage_point);
    r.emplace_back("fatigue.max_damage_method", damage_method);
  }
  for (const auto& [body, ax] : axial) AddAxialSummary(body, ax, r);
  for (const auto& [body, a] : adequacy) AddAdequacySummary(body, a, r);
  return r;
}

RecoverSummary RunRecover(const RecoverOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.Validate();
  RemoveStaleOutput(options.output_path);
  if (!options.csv_path.empty()) RemoveStaleOutput(options.csv_path);
  if (!options.field_path.empty()) {
    RemoveStaleOutput(options.field_path);
    RemoveStaleOutput(FieldFileWriter::DataPathFor(options.field_path));
  }
  Progress progress(options.quiet, "flexstress-recover");
  progress.Line(std::string("products through ") + BlasDescription());

  const bool csv_in = EndsWith(options.trajectory_path, ".csv");
  const TrajectoryData traj =
      csv_in ? ReadTrajectoryCsv(options.trajectory_path) : ReadTrajectoryFile(options.trajectory_path);
  std::vector<StressPoint> points;
  if (!options.points_path.empty()) points = LoadStressPoints(options.points_path, ParseOverrides(options.overrides));
  std::map<std::string, std::pair<InfluenceData, std::string>> influences;
  for (const auto& path : options.influence_paths) {
    InfluenceData inf = ReadInfluenceFile(path);
    const std::string body = inf.body;
    if (influences.count(body)) throw InputError(path + ": a second influence file for body '" + body + "'");
    influences.emplace(body, std::pair{std::move(inf), path});
  }
  FatigueSpec fatigue;
  if (!options.fatigue_path.empty()) {
    TomlTable root = TomlTable::ParseFile(options.fatigue_path);
    TomlTable table = root.GetTable("fatigue");
    fatigue = ParseFatigueSpec(table);
    root.RejectUnknownKeys();
  }
  const long n_t = traj.time_s.size();
  if (n_t == 0) throw InputError(options.trajectory_path + ": the trajectory has no steps");

  // The full-field pass: hot spots (every body with an influence file) and field frames (solids).
  const StressMeasure criterion = ParseMeasure(options.criterion);
  std::vector<long> frame_steps;
  std::unique_ptr<FieldFileWriter> field;
  if (!options.field_path.empty()) {
    const long every = options.field_every > 0 ? options.field_every : std::max<long>(1, (n_t + 199) / 200);
    for (long t = 0; t < n_t; t += every) frame_steps.push_back(t);
    Eigen::VectorXd frame_times(static_cast<long>(frame_steps.size()));
    for (size_t f = 0; f < frame_steps.size(); ++f) frame_times[static_cast<long>(f)] = traj.time_s[frame_steps[f]];
    field = std::make_unique<FieldFileWriter>(options.field_path, frame_times, StressMeasureName(criterion));
  }
  StressData out;
  out.hotspots.criterion = StressMeasureName(criterion);
  int field_bodies = 0;
  std::vector<std::string> hot_locations;  // by hot-spot rank, as the scan describes them
  for (auto& [body_name, entry] : influences) {
    const InfluenceData& inf = entry.first;
    const bool field_here = field && inf.is_solid();
    if (options.hotspots <= 0 && !field_here) {
      if (field) progress.Line("body '" + body_name + "' is a frame: no field output (solid meshes only)");
      continue;
    }
    const BodyTrajectory& body = traj.Body(body_name, options.trajectory_path);
    CheckCompatible(body, options.trajectory_path, inf, entry.second);
    std::map<long, long> frame_of_step;
    if (field_here) {
      field->AddBody(body_name, inf.solid.mesh);
      for (size_t f = 0; f < frame_steps.size(); ++f) frame_of_step[frame_steps[f]] = static_cast<long>(f);
      ++field_bodies;
    }
    const auto sink = [&](long step, const Eigen::VectorXd& v) { field->WriteFrame(body_name, frame_of_step.at(step), v); };
    // The first output at or after --hotspots-from (its time is stored with each peak).
    const long first_step = static_cast<long>(
        std::lower_bound(traj.time_s.data(), traj.time_s.data() + traj.time_s.size(), options.hotspots_from_s) - traj.time_s.data());
    if (options.hotspots > 0 && first_step >= traj.time_s.size()) {
      throw InputError("--hotspots-from " + FormatNumber(options.hotspots_from_s) + " s: the trajectory " + options.trajectory_path +
                       " ends at " + FormatNumber(traj.time_s[traj.time_s.size() - 1]) + " s");
    }
    const std::vector<HotSpot> spots = ScanBody(inf, body, criterion, std::max(options.hotspots, 0),
                                                field_here ? frame_steps : std::vector<long>{}, sink, progress,
                                                options.chunk_steps, first_step);
    for (size_t r = 0; r < spots.size(); ++r) {
      const HotSpot& h = spots[r];
      for (const auto& p : points) {
        if (p.name == h.point.name) {
          throw InputError(AtLocation(options.points_path, p.line, "point '" + p.name + "' has the name of hot spot " +
                                                                    std::to_string(r + 1) + " of body '" + body_name +
                                                                    "'; rename the point (hot_* names are the scan's)"));
        }
      }
      out.hotspots.point.push_back(static_cast<std::int64_t>(points.size()));
      out.hotspots.peak_Pa.conservativeResize(out.hotspots.peak_Pa.size() + 1);
      out.hotspots.peak_Pa[out.hotspots.peak_Pa.size() - 1] = h.peak_Pa;
      out.hotspots.time_s.conservativeResize(out.hotspots.time_s.size() + 1);
      out.hotspots.time_s[out.hotspots.time_s.size() - 1] = traj.time_s[h.step];
      progress.Line("hot spot " + std::to_string(r + 1) + " of body '" + body_name + "': " + StressMeasureName(criterion) +
                    " " + Fmt(h.peak_Pa / 1e6) + " MPa at t = " + Fmt(traj.time_s[h.step]) + " s, " + h.location);
      points.push_back(h.point);
      hot_locations.push_back(h.location);
    }
  }
  if (field && field_bodies == 0) {
    throw InputError("--field " + options.field_path + ": no --influence file is of a solid body (the field output "
                     "animates solid meshes; frame bodies have their hot spots and points)");
  }
  if (points.empty()) throw InputError("no stress points: give --points, or --hotspots N with --influence files");

  // The methods: nodal on nodal beams, mam (qsr on a rigid trajectory) and mdm on the others.
  // One run recovers one kind: a stress file holds the same methods for every point.
  bool any_modes = false, any_nodal = false, any_other = false, any_stiffened = false;
  std::string nodal_body, other_body;
  for (const auto& p : points) {
    const BodyTrajectory& b = traj.Body(p.body, options.trajectory_path);
    if (b.nodal_beam()) {
      any_nodal = true;
      nodal_body = b.name;
    } else {
      any_other = true;
      other_body = b.name;
      any_modes = any_modes || b.n_modes() > 0;
      any_stiffened = any_stiffened || b.stiffened;
    }
  }
  if (any_nodal && any_other) {
    throw InputError(options.points_path + ": points on the nodal beam '" + nodal_body + "' and on the " +
                     (any_modes ? "modal" : "rigid") + " body '" + other_body + "' need two runs of flexstress-recover "
                     "(one stress file holds one set of methods: nodal, or mam and mdm)");
  }
  std::vector<Method> methods = options.methods;
  // A stiffened trajectory needs the stiffened recovery: the same axial force as its dynamics.
  if (methods.empty()) {
    methods = any_nodal       ? std::vector<Method>{Method::kNodal}
              : any_stiffened ? std::vector<Method>{Method::kMamKg, Method::kMdm}
                              : std::vector<Method>{Method::kMam, Method::kMdm};
  }
  for (Method m : methods) {
    if ((m == Method::kNodal) != any_nodal) {
      throw InputError(std::string("--methods ") + MethodName(m) + ": the points are on " +
                       (any_nodal ? "the nodal beam '" + nodal_body + "', whose method is nodal"
                                  : "the modal or rigid body '" + other_body + "', whose methods are mam and mdm"));
    }
  }

  out.time_s = traj.time_s;
  const long n_p = static_cast<long>(points.size());
  std::vector<Method> written;  // a rigid trajectory makes MAM the QSR method and MDM meaningless
  for (Method m : methods) {
    if (m == Method::kMdm && !any_modes) continue;
    written.push_back(m);
    out.methods.push_back(m == Method::kMam && !any_modes     ? "qsr"
                          : m == Method::kMamKg && !any_modes ? "qsr_kg"
                                                              : MethodName(m));
    out.stress_Pa.push_back(Eigen::MatrixXd::Zero(n_t, n_p));
  }
  out.hotspots.method = any_modes ? "mam" : "qsr";  // the scan is linear MAM whatever the methods
  for (const auto& p : points) {
    out.points.push_back(p.name);
    out.point_bodies.push_back(p.body);
    out.point_quantities.push_back(StressMeasureName(p.measure));
  }

  RecoverSummary summary;
  std::map<std::string, std::vector<long>> points_of_body;
  for (long k = 0; k < n_p; ++k) points_of_body[points[static_cast<size_t>(k)].body].push_back(k);
  for (const auto& [body_name, idx] : points_of_body) {
    const BodyTrajectory& body = traj.Body(body_name, options.trajectory_path);
    std::vector<StressPoint> body_points;
    for (long k : idx) body_points.push_back(points[static_cast<size_t>(k)]);
    // PointWeights resolves named fibres ("top") to their offsets from the section: kept for the
    // points' locations in the output.
    auto keep_offsets = [&] {
      for (size_t i = 0; i < idx.size(); ++i) {
        StressPoint& p = points[static_cast<size_t>(idx[i])];
        p.y_m = body_points[i].y_m;
        p.z_m = body_points[i].z_m;
      }
    };
    auto store = [&](Method m, const Eigen::MatrixXd& sxx) {
      for (size_t w = 0; w < written.size(); ++w) {
        if (written[w] != m) continue;
        for (size_t j = 0; j < idx.size(); ++j) out.stress_Pa[w].col(idx[j]) = sxx.col(static_cast<long>(j));
      }
    };
    auto record_residual = [&](const BodyStress& s, const InfluenceData& inf) {
      Eigen::Index worst = 0;
      if (s.residual_per_step.size() > 0) s.residual_per_step.maxCoeff(&worst);
      summary.residuals.push_back({body_name, s.equilibrium_residual, static_cast<long>(worst), inf.supports_are_real});
      out.residual_bodies.push_back(body_name);
      out.residual.conservativeResize(n_t, out.residual.cols() + 1);
      out.residual.col(out.residual.cols() - 1) = s.residual_per_step;
    };
    if (body.nodal_beam()) {
      const Eigen::MatrixXd R = NodalEndResultants(body.nodal);  // (n_el*12 x n_t)
      const Eigen::MatrixXd G = PointWeights(body.nodal.elements, body_points, options.points_path, "nodal beam");
      keep_offsets();
      store(Method::kNodal, (G * R).transpose());
      const AxialIndicator ax =
          AxialForceIndicator(body.nodal.elements, !body.nodal.spatial, (AxialForceRows(body.nodal.elements) * R).transpose(),
                              traj.time_s);
      summary.axial.emplace_back(body_name, ax);
      progress.Line("body '" + body_name + "': " + std::to_string(idx.size()) + " points, nodal beam of " +
                    std::to_string(body.nodal.elements.size()) + " elements (node states of " + options.trajectory_path + ")");
      ReportAxial(progress, body_name, ax, options.trajectory_path);
      continue;
    }
    auto it = influences.find(body_name);
    if (it == influences.end()) {
      throw InputError(AtLocation(options.points_path, points[static_cast<size_t>(idx[0])].line,
                                  "point '" + points[static_cast<size_t>(idx[0])].name + "' is on body '" + body_name +
                                      "', but no --influence file is for that body"));
    }
    const InfluenceData& inf = it->second.first;
    CheckCompatible(body, options.trajectory_path, inf, it->second.second);
    if (inf.is_solid()) {
      // Solid points: tensor histories, then each point's component or measure.
      const PointInfluence pi = SolidPointInfluence(inf, body_points, options.points_path);
      const BodyStress tensors = Superpose(inf, body, pi, options.chunk_steps);
      const Eigen::MatrixXd mam = MeasureHistories(tensors.mam_Pa, body_points);
      const Eigen::MatrixXd mdm = MeasureHistories(tensors.mdm_Pa, body_points);
      store(Method::kMam, mam);
      store(Method::kMdm, mdm);
      if (std::find(written.begin(), written.end(), Method::kMamKg) != written.end()) {
        throw InputError("--methods mam_kg: body '" + body_name + "' is a solid; the stiffened recovery is built for frame "
                         "bodies only (docs/solid-elements.md)");
      }
      record_residual(tensors, inf);
      progress.Line("body '" + body_name + "': " + std::to_string(idx.size()) + " points on a solid of " +
                    std::to_string(inf.solid.mesh.n_elements()) + " elements, " + std::to_string(inf.cases.size()) +
                    " cases (" + CaseSetName(inf.case_set) + " set), " + std::to_string(body.n_modes()) + " modes, " +
                    (inf.supports_are_real ? "support reaction ratio " : "equilibrium residual ") +
                    Fmt(tensors.equilibrium_residual));
      const ModelAdequacy adequacy =
          AssessModel(inf, body, AxialIndicator{}, mam, mdm, MeasureHistories(tensors.static_Pa, body_points));
      summary.adequacy.emplace_back(body_name, adequacy);
      progress.Line("body '" + body_name + "': model adequacy: " + adequacy.recommended + " (" + adequacy.reason + ")");
      continue;
    }
    const Eigen::MatrixXd G = PointWeights(inf.elements, body_points, options.points_path);
    keep_offsets();
    const BodyStress s = Superpose(inf, body, PointInfluence{G * inf.case_resultants, G * inf.modal_resultants},
                                   options.chunk_steps);
    store(Method::kMam, s.mam_Pa);
    store(Method::kMdm, s.mdm_Pa);
    Eigen::MatrixXd mam_kg;
    if (std::find(written.begin(), written.end(), Method::kMamKg) != written.end()) {
      mam_kg = StiffenedMam(inf, it->second.second, body, G, traj.time_s);
      store(Method::kMamKg, mam_kg);
    }
    record_residual(s, inf);
    progress.Line("body '" + body_name + "': " + std::to_string(idx.size()) + " points, " +
                  std::to_string(inf.cases.size()) + " cases (" + CaseSetName(inf.case_set) + " set), " +
                  std::to_string(body.n_modes()) + " modes, " +
                  (inf.supports_are_real ? "support reaction ratio " : "equilibrium residual ") +
                  Fmt(s.equilibrium_residual) + (inf.supports_are_real ? " (real ground supports)" : ""));
    const AxialIndicator ax = ChunkedAxialIndicator(inf, body, traj.time_s, options.chunk_steps);
    summary.axial.emplace_back(body_name, ax);
    ReportAxial(progress, body_name, ax, it->second.second);
    const ModelAdequacy adequacy = AssessModel(inf, body, ax, mam_kg.size() ? mam_kg : s.mam_Pa, s.mdm_Pa, s.static_Pa);
    summary.adequacy.emplace_back(body_name, adequacy);
    progress.Line("body '" + body_name + "': model adequacy: " + adequacy.recommended + " (" + adequacy.reason +
                  "); axial force " + Fmt(100 * adequacy.axial_force_ratio) + " % of the Euler load, deflection " +
                  Fmt(100 * adequacy.deflection_ratio) + " % of the length, rotation " + Fmt(adequacy.rotation_rad) +
                  " rad, MAM - MDM " + Fmt(100 * adequacy.truncation) + " %, dynamic part " +
                  Fmt(100 * adequacy.dynamic_part) + " % of the range");
  }
  for (const auto& p : points) out.point_locations.push_back(PointLocation(p));
  for (size_t h = 0; h < hot_locations.size(); ++h) {
    out.point_locations[static_cast<size_t>(out.hotspots.point[h])] = hot_locations[h];
  }
  for (const auto& v : out.stress_Pa) RequireFinite(v, out, options.output_path);
  MamMdmDifference(out, summary);
  if (fatigue.enabled()) CountFatigue(fatigue, options.fatigue_path, out, summary, progress);

  summary.n_points = static_cast<int>(n_p);
  summary.n_steps = n_t;
  summary.methods = out.methods;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const SummaryRecord record = summary.Record();
  // All outputs or none: the stress file, the make target, is renamed last.
  OutputTransaction outputs(options.output_path);
  WriteStressFile(options.output_path, out, {"flexstress-recover", options.Describe(), record});
  if (!options.csv_path.empty()) WriteStressCsv(options.csv_path, out);
  if (field) field->Commit();
  outputs.Commit();
  PrintSummary(progress, record);
  progress.Line("wrote " + options.output_path + (options.csv_path.empty() ? "" : " and " + options.csv_path) +
                (field ? " and " + options.field_path + " (+ " + field->h5_path() + ", " +
                             std::to_string(frame_steps.size()) + " frames)"
                       : "") +
                ": " + std::to_string(n_p) + " points x " + std::to_string(n_t) + " steps");
  return summary;
}

}  // namespace flexstress::recover
