// Scene parsing: [scene], [[bodies]], joints, drivers, loads, the formulation and [time].
#include "sim/scene/scene_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "common/format.h"
#include "sim/scene/body_reader.h"
#include "sim/scene/formulation.h"
#include "sim/scene/joint_reader.h"
#include "sim/scene/toml_readers.h"

namespace flexstress::sim {
namespace {

// One time vocabulary for every scene: seconds, or cycles of the scene's reference period, which
// is the period of its first constant-speed revolute driver or, without one, of the first mode
// of its first flexible body.
void ParseTime(TomlTable& t, const MultibodyModel& m, TimeSettings& time) {
  for (const auto& [old_key, new_key] : {std::pair{"t_end_periods", "t_end_cycles"}, {"outputs_per_period", "outputs_per_cycle"}}) {
    if (t.Has(old_key)) {
      t.Fail(old_key, std::string("was renamed ") + new_key + " (a cycle is the period of the scene's driver or, without "
                                                              "one, of its first flexible body's first mode)");
    }
  }
  double period = 0;
  for (const auto& d : m.drivers) {
    if (period == 0 && m.joints[static_cast<size_t>(d.joint)].type == JointType::kRevolute) period = d.motion.Period();
  }
  for (const auto& b : m.bodies) {
    if (period == 0 && b.kind == BodyKind::kModal && b.n_modes() > 0) period = 2 * M_PI / b.omega_rad_s[0];
  }
  auto need_period = [&](const std::string& key) {
    if (period <= 0) {
      t.Fail(key, "a cycle is the period of a constant-speed revolute driver or of a flexible body's first mode, and the "
                  "scene has neither; give seconds instead");
    }
    return period;
  };
  if (t.Has("t_end_s") == t.Has("t_end_cycles")) t.Fail("", "give exactly one of t_end_s or t_end_cycles");
  time.t_end_s = t.Has("t_end_s") ? t.GetPositive("t_end_s") : t.GetPositive("t_end_cycles") * need_period("t_end_cycles");
  if (t.Has("output_step_s") == t.Has("outputs_per_cycle")) t.Fail("", "give exactly one of output_step_s or outputs_per_cycle");
  time.output_step_s = t.Has("output_step_s") ? t.GetPositive("output_step_s")
                                              : need_period("outputs_per_cycle") / t.GetPositive("outputs_per_cycle");
  // t_end / output_step in double: the count is checked before it becomes an integer (t_end_s =
  // 1e300 overflowed the conversion in OutputTimes).
  const double n_out = std::floor(time.t_end_s / time.output_step_s + 1e-9) + 1;
  if (!(n_out <= kMaxOutputSteps)) {
    const std::string end_key = t.Has("t_end_s") ? "t_end_s" : "t_end_cycles";
    const std::string step_key = t.Has("output_step_s") ? "output_step_s" : "outputs_per_cycle";
    const std::string from = end_key == "t_end_s" && step_key == "output_step_s" ? "" : " (from " + end_key + " and " + step_key + ")";
    t.Fail(end_key, "t_end_s = " + FormatNumber(time.t_end_s) + " s with output_step_s = " + FormatNumber(time.output_step_s) +
                        " s" + from + " gives " + FormatNumber(n_out, "%.3g") +
                        " output steps, more than the limit of " + FormatNumber(kMaxOutputSteps, "%.0e") +
                        ": shorten the run or coarsen the output step");
  }
  time.rtol = t.GetPositive("rtol", 1e-8);
  if (!(time.rtol >= kMinRtol && time.rtol <= kMaxRtol)) {
    t.Fail("rtol", FormatNumber(time.rtol) + " is outside the accepted range [" + FormatNumber(kMinRtol) + ", " +
                       FormatNumber(kMaxRtol) + "] (below it double precision cannot meet it, above it the trajectory has "
                       "no digits)");
  }
  time.atol = t.GetPositive("atol", 1e-10);
  if (!(time.atol >= kMinAtol && time.atol <= kMaxAtol)) {
    t.Fail("atol", FormatNumber(time.atol) + " is outside the accepted range [" + FormatNumber(kMinAtol) + ", " +
                       FormatNumber(kMaxAtol) + "] (the absolute error of every coordinate and velocity: m, rad, modal "
                       "coordinates in sqrt(kg) m, and their rates)");
  }
  time.max_order = static_cast<int>(t.GetInt("max_order", 4));
  if (time.max_order < 1 || time.max_order > 5) t.Fail("max_order", "the BDF order limit must be 1 to 5");
  time.automatic_order = t.GetBool("automatic_order", true);
  time.max_step_growth = t.GetDouble("max_step_growth", 2.0);
  time.equilibrate = t.GetBool("equilibrate", true);
  time.error_weights = t.GetChoice("error_weights", {"uniform", "scaled"}, "uniform");
  time.linear_solver = t.GetChoice("linear_solver", {"auto", "dense", "sparse"}, "auto");
  time.integrator = t.GetChoice("integrator", {"ida", "generalized_alpha"}, "ida");
  if (time.integrator == "generalized_alpha") {
    if (!t.Has("step_s")) {
      t.Fail("integrator", "generalized_alpha integrates with a fixed step: give step_s (the largest step in s; "
                           "docs/multibody.md §6, \"The generalised-alpha integrator\", has the accuracy it buys)");
    }
    time.step_s = t.GetPositive("step_s");
    if (!(time.step_s >= 1e-6 * time.output_step_s && time.step_s <= time.output_step_s * (1 + 1e-12))) {
      t.Fail("step_s", FormatNumber(time.step_s) + " s is outside [1e-6, 1] times the output step (" +
                           FormatNumber(time.output_step_s) + " s): each output interval is split into equal steps of "
                           "at most step_s, at most a million of them");
    }
    time.rho_inf = t.GetDouble("rho_inf", 0.8);
    if (!(time.rho_inf >= 0 && time.rho_inf <= 1)) {
      t.Fail("rho_inf", FormatNumber(time.rho_inf) + " is outside [0, 1] (the spectral radius at infinite frequency: 1 "
                            "keeps every mode, 0 damps the unresolved ones in one step)");
    }
  } else {
    for (const char* key : {"step_s", "rho_inf"}) {
      if (t.Has(key)) t.Fail(key, "is a key of integrator = \"generalized_alpha\"; IDA chooses its own steps");
    }
  }
  if (!(time.max_step_growth >= 1.1 && time.max_step_growth <= 4)) {
    t.Fail("max_step_growth", FormatNumber(time.max_step_growth) + " is outside [1.1, 4] (the largest factor by which IDA may "
                              "grow its step after a successful one; IDA's own default is 2)");
  }
  t.RejectUnknownKeys();
}

// A stiffened body's joint and load forces stiffen it through the second-order displacement of
// their nodes (BodyStiffening::node_G): every such node needs its force cases in the modes file.
void RequireStiffeningNodes(const MultibodyModel& m) {
  auto check = [&](int body, int node, std::int64_t node_id, const std::string& what) {
    if (body < 0) return;
    const SceneBody& b = m.bodies[static_cast<size_t>(body)];
    if (b.stiffening_mode == StiffeningMode::kOff || b.stiffening.HasNode(node)) return;
    throw InputError(m.file + ": " + what + " acts on body '" + b.name + "' at node " + std::to_string(node_id) +
                     ", which has no force cases in " + b.source_path + ": a stiffened body needs every joint and load "
                     "node among the [influence] load_nodes of its body model (docs/stiffening.md)");
  };
  for (const auto& j : m.joints) {
    for (const auto& s : j.side) check(s.body, s.node, s.node_id, "joint '" + j.name + "'");
  }
  for (const auto& l : m.loads) check(l.body, l.node, l.node_id, "load '" + l.name + "'");
}

}  // namespace

void RequireKnownBodies(const std::map<std::string, std::string>& modes_overrides, const MultibodyModel& m,
                        const std::string& scene_file) {
  for (const auto& [name, path] : modes_overrides) {
    bool found = false;
    std::string list;
    for (const auto& b : m.bodies) {
      found = found || b.name == name;
      list += (list.empty() ? "" : ", ") + b.name;
    }
    if (found) continue;
    throw InputError("--modes " + name + "=" + path + ": " + scene_file + " has no body named '" + name +
                     "' (bodies: " + list + ")");
  }
}

Scene LoadScene(const std::string& path, const std::map<std::string, std::string>& modes_overrides,
                const std::string& formulation_override, const std::vector<TomlOverride>& overrides) {
  TomlTable root = TomlTable::ParseFile(path, overrides);
  Scene s;
  s.file = path;
  MultibodyModel& m = s.multibody;
  m.file = path;
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  std::string formulation = "auto";
  if (root.Has("scene")) {
    TomlTable scene = root.GetTable("scene");
    if (scene.Has("kind") && scene.GetString("kind") == "fixed_body") {
      scene.Fail("kind", "the fixed_body kind was folded into the one scene kind: remove the key and give each body "
                         "type = \"flexible\" and ground_fixed = true (docs/input-formats.md §4)");
    }
    if (scene.Has("kind")) scene.GetChoice("kind", {"multibody"});  // the one kind, still accepted
    formulation = scene.GetChoice("formulation", {"auto", "planar", "spatial"}, "auto");
    m.gravity_m_s2 = GetVector(scene, "gravity_m_s2", Eigen::Vector3d::Zero());
    scene.RejectUnknownKeys();
  }
  if (!formulation_override.empty()) formulation = formulation_override;
  for (auto& b : root.GetTableArray("bodies")) {
    SceneBody body = ParseBody(b, modes_overrides, base_dir);
    for (const auto& other : m.bodies) {
      if (other.name == body.name) b.Fail("name", "body '" + body.name + "' defined twice");
    }
    m.bodies.push_back(std::move(body));
  }
  if (m.bodies.empty()) throw InputError(AtLocation(path, 0, "no [[bodies]]"));
  ParseJointsDriversLoads(root, base_dir, m);
  RequireStiffeningNodes(m);
  s.formulation = ChooseFormulation(m, formulation, s.formulation_reason);
  TomlTable time = root.GetTable("time");
  ParseTime(time, m, s.time);
  root.RejectUnknownKeys();
  RequireKnownBodies(modes_overrides, m, path);
  return s;
}

}  // namespace flexstress::sim
