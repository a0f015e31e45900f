// Scene parsing.
#include "sim/scene.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "common/toml_table.h"

namespace flexstress::sim {

Scene LoadScene(const std::string& path, const std::map<std::string, std::string>& modes_overrides,
                const std::string& formulation_override) {
  TomlTable root = TomlTable::ParseFile(path);
  Scene s;
  s.file = path;
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  {
    TomlTable peek = root.GetTable("scene");
    if (peek.GetChoice("kind", {"fixed_body", "multibody"}) == "multibody") {
      ParseMultibodyScene(root, s, modes_overrides, formulation_override);
      std::vector<std::string> names;
      for (const auto& b : s.multibody.bodies) {
        if (b.nodal_beam < 0) names.push_back(b.name);
      }
      RequireKnownBodies(modes_overrides, names, path);
      return s;
    }
    if (!formulation_override.empty()) {
      throw InputError("--formulation applies to kind = \"multibody\" scenes; " + path + " is a fixed_body scene");
    }
  }
  {
    TomlTable scene = root.GetTable("scene");
    s.kind = scene.GetChoice("kind", {"fixed_body"});
    if (scene.Has("gravity_m_s2")) {
      const auto g = scene.GetDoubles("gravity_m_s2", 3);
      s.gravity_m_s2 = {g[0], g[1], g[2]};
    }
    scene.RejectUnknownKeys();
  }
  for (auto& b : root.GetTableArray("bodies")) {
    SceneBody body;
    body.name = b.GetString("name");
    for (const auto& other : s.bodies) {
      if (other.name == body.name) b.Fail("name", "body '" + body.name + "' defined twice");
    }
    auto it = modes_overrides.find(body.name);
    if (it != modes_overrides.end()) {
      body.modes_path = it->second;
      if (b.Has("modes_file")) b.GetString("modes_file");  // superseded, but still a known key
    } else {
      std::filesystem::path mp = b.GetString("modes_file");
      if (mp.is_relative()) mp = std::filesystem::path(base_dir) / mp;
      body.modes_path = mp.string();
    }
    body.modes = ReadModesFile(body.modes_path);
    body.n_modes = static_cast<int>(b.GetInt("modes_used", body.modes.n_modes()));
    if (body.n_modes < 0 || body.n_modes > body.modes.n_modes()) {
      b.Fail("modes_used", "must be between 0 and " + std::to_string(body.modes.n_modes()) +
                               " (the modes in " + body.modes_path + ")");
    }
    body.damping_ratio = Eigen::VectorXd::Zero(body.n_modes);
    if (b.Has("damping_ratio")) {
      const auto raw = b.GetNumberOrArray("damping_ratio");
      if (raw.size() == 1) {
        body.damping_ratio.setConstant(raw[0]);
      } else if (static_cast<int>(raw.size()) == body.n_modes) {
        for (int i = 0; i < body.n_modes; ++i) body.damping_ratio[i] = raw[static_cast<size_t>(i)];
      } else {
        b.Fail("damping_ratio", "give one value or one per mode used (" + std::to_string(body.n_modes) + ")");
      }
      for (int i = 0; i < body.n_modes; ++i) {
        if (!(body.damping_ratio[i] >= 0.0 && body.damping_ratio[i] < 1.0)) {
          b.Fail("damping_ratio", "each ratio must lie in [0, 1)");
        }
      }
    }
    b.RejectUnknownKeys();
    s.bodies.push_back(std::move(body));
  }
  if (s.bodies.empty()) throw InputError(AtLocation(path, 0, "no [[bodies]]"));
  {
    TomlTable t = root.GetTable("time");
    const double w1 = s.bodies[0].modes.omega_rad_s[0];
    const double period = 2 * M_PI / w1;
    if (t.Has("t_end_s") == t.Has("t_end_periods")) t.Fail("", "give exactly one of t_end_s or t_end_periods");
    s.time.t_end_s = t.Has("t_end_s") ? t.GetPositive("t_end_s") : t.GetPositive("t_end_periods") * period;
    if (t.Has("output_step_s") == t.Has("outputs_per_period")) {
      t.Fail("", "give exactly one of output_step_s or outputs_per_period");
    }
    s.time.output_step_s =
        t.Has("output_step_s") ? t.GetPositive("output_step_s") : period / t.GetPositive("outputs_per_period");
    s.time.rtol = t.GetPositive("rtol", 1e-8);
    s.time.atol = t.GetPositive("atol", 1e-12);
    t.RejectUnknownKeys();
  }
  for (auto& l : root.GetTableArray("loads")) {
    SceneLoad load;
    load.name = l.GetString("name");
    const std::string body = l.GetString("body");
    load.body = -1;
    for (size_t k = 0; k < s.bodies.size(); ++k) {
      if (s.bodies[k].name == body) load.body = static_cast<int>(k);
    }
    if (load.body < 0) l.Fail("body", "no body named '" + body + "' in [[bodies]]");
    const SceneBody& sb = s.bodies[static_cast<size_t>(load.body)];
    load.node_id = l.GetInt("node");
    load.node_index = sb.modes.NodeIndex(load.node_id);
    if (load.node_index < 0) {
      l.Fail("node", "body '" + body + "' has no node " + std::to_string(load.node_id) + " (see " + sb.modes_path + ")");
    }
    const auto dir = l.GetDoubles("direction", 3);
    load.direction = {dir[0], dir[1], dir[2]};
    if (!(load.direction.norm() > 0)) l.Fail("direction", "must be a non-zero vector");
    load.direction.normalize();
    if (sb.modes.dofs_per_node == 3 && load.direction.z() != 0) {
      l.Fail("direction", "a planar body takes loads in its x-y plane only");
    }
    load.history = LoadHistory::Parse(l, sb.modes.omega_rad_s[0], base_dir);
    l.RejectUnknownKeys();
    s.loads.push_back(std::move(load));
  }
  root.RejectUnknownKeys();
  std::vector<std::string> names;
  for (const auto& b : s.bodies) names.push_back(b.name);
  RequireKnownBodies(modes_overrides, names, path);
  return s;
}

void RequireKnownBodies(const std::map<std::string, std::string>& modes_overrides, const std::vector<std::string>& bodies,
                        const std::string& scene_file) {
  for (const auto& [name, path] : modes_overrides) {
    if (std::find(bodies.begin(), bodies.end(), name) != bodies.end()) continue;
    std::string list;
    for (const auto& b : bodies) list += (list.empty() ? "" : ", ") + b;
    throw InputError("--modes " + name + "=" + path + ": " + scene_file + " has no body named '" + name +
                     "' (bodies: " + list + ")");
  }
}

}  // namespace flexstress::sim
