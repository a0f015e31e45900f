// Ground-fixed flexible bodies under prescribed loads: the uncoupled modal equations
// add_i + 2 zeta_i w_i ad_i + w_i^2 a_i = phi_i^T F(t), integrated by IDA on a fixed output grid.
#pragma once

#include "common/trajectory_file.h"
#include "common/progress.h"
#include "sim/ida_integrator.h"
#include "sim/scene.h"

namespace flexstress::sim {

struct SimulationResult {
  TrajectoryData trajectory;
  IdaStats stats;
  double seconds = 0;
};

/// Integrates every body of a "fixed_body" scene. @throws NumericalError on integrator failure.
SimulationResult SimulateFixedBodies(const Scene& scene, Progress& progress);

}  // namespace flexstress::sim
