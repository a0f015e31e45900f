// Time integration of a multibody scene with IDA on a fixed output grid, and the trajectory of
// every body in the body-frame terms of METHOD.md §2.
#pragma once

#include <string>
#include <vector>

#include "common/progress.h"
#include "common/stress_file.h"
#include "common/trajectory_file.h"
#include "sim/ida_integrator.h"
#include "sim/multibody_system.h"
#include "sim/scene.h"

namespace flexstress::sim {

/// A stress point on a nodal beam, resolved against its body model.
struct NodalStressPoint {
  std::string name;
  int beam = 0;                ///< index into MultibodyModel::beams
  int element = 0;             ///< index into the beam's elements
  double xi = 0;               ///< 0 at the element's first node, 1 at its second
  double y_m = 0;              ///< fibre offset along the element's local y
};

/// Largest axial force of a nodal beam over the run, against its pinned-pinned Euler load.
struct AxialForcePeak {
  double force_N = 0;          ///< signed: > 0 tension
  double time_s = 0;
  std::int64_t element_id = 0;
};

struct MultibodyResult {
  TrajectoryData trajectory;   ///< rigid and floating-frame bodies (nodal beams are not in it)
  /// Normal stress at the nodal-beam points, method "nodal" (empty without points).
  StressData nodal_stress;
  std::vector<AxialForcePeak> axial_peaks;   ///< per nodal beam
  /// Per nodal beam, (n_t x 3 n_nodes): x, y (m) and rotation (rad) of every node, inertial.
  std::vector<Eigen::MatrixXd> beam_node_states;
  IdaStats stats;
  double seconds = 0;
  std::vector<std::string> redundant_rows;   ///< constraint rows left out as dependent
  int n_coordinates = 0;                     ///< velocity coordinates (rigid-body and modal)
  int n_modal = 0;                           ///< of which modal
  int n_independent_rows = 0;                ///< constraint rows kept
  double start_conditioning = 1.0;           ///< sigma_min/sigma_max of C at t = 0
  double worst_conditioning = 1.0;           ///< smallest sigma_min/sigma_max of C over the outputs
  double worst_conditioning_time_s = 0;
  std::string worst_conditioning_row;
};

/// @throws NumericalError naming the time, the weakest joint and the likely cause when IDA fails.
MultibodyResult SimulateMultibody(const MultibodyModel& model, Formulation f, const TimeSettings& time,
                                  Progress& progress, const std::vector<NodalStressPoint>& points = {});

}  // namespace flexstress::sim
