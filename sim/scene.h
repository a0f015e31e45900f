// A simulation scene (TOML, docs/input-formats.md): time settings, bodies with their modes files,
// and prescribed loads. This version covers ground-fixed flexible bodies (kind = "fixed_body").
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/modes_file.h"
#include "sim/load_history.h"

namespace flexstress::sim {

struct TimeSettings {
  double t_end_s = 0;
  double output_step_s = 0;
  double rtol = 1e-8;
  double atol = 1e-12;
};

struct SceneBody {
  std::string name;
  std::string modes_path;
  ModesData modes;
  int n_modes = 0;                 ///< modes used (the first n of the modes file)
  Eigen::VectorXd damping_ratio;   ///< (n_modes)
};

struct SceneLoad {
  std::string name;
  int body = 0;                 ///< index into bodies
  std::int64_t node_id = 0;
  int node_index = 0;           ///< index into the body's modes nodes
  Eigen::Vector3d direction;    ///< unit vector, body frame
  LoadHistory history;
};

struct Scene {
  std::string file;
  std::string kind;             ///< "fixed_body"
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();
  TimeSettings time;
  std::vector<SceneBody> bodies;
  std::vector<SceneLoad> loads;
};

/// Parses a scene. `modes_overrides` maps body name -> modes file (from the command line), which
/// takes precedence over the scene's modes_file. @throws InputError naming file, line, key.
Scene LoadScene(const std::string& path, const std::map<std::string, std::string>& modes_overrides);

}  // namespace flexstress::sim
