// The flexstress-sim command: read a scene, simulate, write the trajectory file.
#pragma once

#include <map>
#include <string>

#include "sim/ida_integrator.h"

namespace flexstress::sim {

struct SimOptions {
  std::string scene_path;
  std::string output_path;
  std::string csv_body;      ///< also write this body's trajectory as CSV (empty: no)
  std::string csv_path;
  std::map<std::string, std::string> modes_overrides;  ///< body -> modes file
  double rtol = 0;           ///< > 0 overrides the scene
  double atol = 0;
  std::string formulation;   ///< "" (scene decides), auto, planar or spatial
  std::string points_path;   ///< stress points; those on nodal beams are evaluated by sim
  std::string stress_path;   ///< stress file of the nodal-beam points (method "nodal")
  std::string stress_csv_path;
  bool quiet = false;
  void Validate() const;
  std::string Describe() const;
};

struct SimSummary {
  int n_bodies = 0;
  int n_modes_total = 0;
  long n_steps_out = 0;
  IdaStats stats;
  double seconds = 0;
};

SimSummary RunSim(const SimOptions& options);


}  // namespace flexstress::sim
