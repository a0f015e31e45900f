// A simulation scene (TOML, docs/input-formats.md): time settings, bodies, and loads. Two kinds:
// "fixed_body" (ground-fixed flexible bodies under prescribed loads) and "multibody" (rigid and
// flexible floating-frame bodies, joints, drivers, gravity and applied loads).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/modes_file.h"
#include "sim/load_history.h"
#include "sim/multibody_system.h"

namespace flexstress {
class TomlTable;
}

namespace flexstress::sim {

struct TimeSettings {
  double t_end_s = 0;
  double output_step_s = 0;
  double rtol = 1e-8;
  double atol = 1e-12;
  int max_order = 4;   ///< BDF order limit (multibody scenes)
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
  std::string kind;             ///< "fixed_body" or "multibody"
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();
  TimeSettings time;
  std::vector<SceneBody> bodies;
  std::vector<SceneLoad> loads;
  // kind = "multibody":
  MultibodyModel multibody;
  Formulation formulation = Formulation::kSpatial;
  std::string formulation_reason;  ///< why this formulation was chosen
};

/// Resolves `requested` ("auto", "planar", "spatial") for a multibody model: planar only when
/// every body, joint, load and gravity lies in the x-y plane. @throws InputError when "planar" is
/// requested for a scene that is not planar, naming the item.
Formulation ChooseFormulation(const MultibodyModel& m, const std::string& requested, std::string& reason);

/// @throws InputError when a --modes override names no body of the scene (a misspelt name would
/// otherwise leave the scene's own modes file in use without a word).
void RequireKnownBodies(const std::map<std::string, std::string>& modes_overrides, const std::vector<std::string>& bodies,
                        const std::string& scene_file);

/// Parses the multibody part of a scene (called by LoadScene for kind = "multibody").
void ParseMultibodyScene(TomlTable& root, Scene& s, const std::map<std::string, std::string>& modes_overrides,
                         const std::string& formulation_override);

/// Parses a scene. `modes_overrides` maps body name -> modes file (from the command line), which
/// takes precedence over the scene's modes_file. @throws InputError naming file, line, key.
/// `formulation_override` ("" or auto/planar/spatial) replaces the scene's formulation.
Scene LoadScene(const std::string& path, const std::map<std::string, std::string>& modes_overrides,
                const std::string& formulation_override = "");

}  // namespace flexstress::sim
