// The trajectory file (schema "flexstress.trajectory" v1): per body and output time, the
// body-frame terms of METHOD.md §2 (rdd, w, wd, g, a, ad, add) and the forces at attachment nodes.
// Written by `flexstress-sim`; read by `flexstress-recover`, which also accepts the CSV layout of
// trajectory_csv.h from other simulators.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/provenance.h"

namespace flexstress {

inline constexpr const char* kTrajectorySchema = "flexstress.trajectory";
inline constexpr long kTrajectorySchemaVersion = 1;

/// Force (and moment) that a joint or force element applies to a body at one node, body frame.
struct Attachment {
  std::string name;            ///< joint or load name
  std::int64_t node_id = -1;   ///< body-model node id
  Eigen::MatrixXd force_N;     ///< (n_t x 3)
  Eigen::MatrixXd moment_Nm;   ///< (n_t x 3), zeros where the joint transmits no moment
};

struct BodyTrajectory {
  std::string name;
  std::string fingerprint;     ///< modal basis used (empty for a rigid body)
  Eigen::MatrixXd rdd;         ///< (n_t x 3) m/s^2, acceleration of the frame origin in the body frame
  Eigen::MatrixXd w;           ///< (n_t x 3) rad/s, angular velocity in the body frame
  Eigen::MatrixXd wd;          ///< (n_t x 3) rad/s^2, angular acceleration in the body frame
  Eigen::MatrixXd g;           ///< (n_t x 3) m/s^2, gravity in the body frame
  Eigen::MatrixXd a, ad, add;  ///< (n_t x m) modal coordinates and derivatives (sqrt(kg) m, /s, /s^2)
  Eigen::VectorXd damping_ratio;  ///< (m) modal damping ratio used by the simulation
  Eigen::VectorXd omega_rad_s;    ///< (m) circular frequencies used by the simulation
  std::vector<Attachment> attachments;
  // For plotting and animation (optional: empty when the producer has none).
  Eigen::MatrixXd position_m;     ///< (n_t x 3) inertial position of the frame origin
  Eigen::MatrixXd orientation;    ///< (n_t x 4) unit quaternion (w, x, y, z), body -> inertial

  int n_modes() const { return static_cast<int>(a.cols()); }
};

struct TrajectoryData {
  std::string motion;          ///< "fixed", "planar" or "spatial"
  Eigen::VectorXd time_s;      ///< (n_t)
  std::vector<BodyTrajectory> bodies;
  // Accuracy diagnostics of a multibody run (optional).
  Eigen::VectorXd position_residual;  ///< (n_t) max |constraint value| (m or rad)
  Eigen::VectorXd velocity_residual;  ///< (n_t) max |constraint rate| (m/s or rad/s)
  Eigen::MatrixXd energy_J;           ///< (n_t x 3) kinetic, gravity potential, strain energy

  /// Body by name. @throws InputError listing the bodies present.
  const BodyTrajectory& Body(const std::string& name, const std::string& file) const;
};

/// Checks the shapes of every field against time_s and n_modes. @throws InputError naming `file`.
void ValidateTrajectory(const TrajectoryData& t, const std::string& file);

void WriteTrajectoryFile(const std::string& path, const TrajectoryData& t, const Provenance& p);
TrajectoryData ReadTrajectoryFile(const std::string& path);

}  // namespace flexstress
