// The trajectory file (schema "flexstress.trajectory" v2): per body and output time, the
// body-frame terms of METHOD.md §2 (rdd, w, wd, g, a, ad, add) and the forces at attachment nodes;
// for a nodal-beam body, the states of its nodes and the element data recover needs to turn them
// into section resultants. Written by `flexstress-sim`; read by `flexstress-recover`, which also
// accepts the CSV layout of trajectory_csv.h from other simulators.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/element_table.h"
#include "common/provenance.h"

namespace flexstress {

inline constexpr const char* kTrajectorySchema = "flexstress.trajectory";
inline constexpr long kTrajectorySchemaVersion = 2;

/// Force (and moment) that a joint or force element applies to a body at one node, body frame.
struct Attachment {
  std::string name;            ///< joint or load name
  std::int64_t node_id = -1;   ///< body-model node id
  Eigen::MatrixXd force_N;     ///< (n_t x 3)
  Eigen::MatrixXd moment_Nm;   ///< (n_t x 3), zeros where the joint transmits no moment
};

/// A nodal-beam body (co-rotational elements: planar, fem/corotational_beam.h, or spatial,
/// fem/corotational_beam_3d.h): node states and the element data that turns them into
/// resultants. Inertial frame.
struct NodalBeamStates {
  std::string model_hash;             ///< body model the beam was built from (fem::ModelHash)
  std::vector<std::int64_t> node_ids;  ///< (n_nodes)
  /// Planar: (n_t x 3 n_nodes) x, y (m) and frame angle (rad) of each node. Spatial: (n_t x 7
  /// n_nodes) x, y, z (m) and the unit quaternion (w, x, y, z) node frame -> inertial.
  Eigen::MatrixXd q;
  /// Planar: (n_t x 3 n_nodes) their rates (m/s, rad/s). Spatial: (n_t x 6 n_nodes) velocity
  /// (m/s, inertial) and angular velocity (rad/s, node frame).
  Eigen::MatrixXd v;
  ElementTable elements;              ///< ids, sections (E, A, I, extreme fibres) and rest lengths
  std::vector<std::int64_t> element_node_a, element_node_b;  ///< (n_el) end node ids
  bool spatial = false;
  Eigen::MatrixXd element_angles_rad;  ///< planar: (n_el x 2) element direction at rest in node a's and b's frame
  /// Spatial: (n_el x 18) the element axes at rest (columns x, y, z) in node a's frame, then in
  /// node b's, each 3 x 3 row-major.
  Eigen::MatrixXd element_axes;
  Eigen::VectorXd element_GJ_Nm2;  ///< spatial: (n_el) torsional stiffness (the section table has no G, J)

  int coordinates_per_node() const { return spatial ? 7 : 3; }
  int velocities_per_node() const { return spatial ? 6 : 3; }
  int n_nodes() const { return static_cast<int>(node_ids.size()); }
};

struct BodyTrajectory {
  std::string name;
  std::string fingerprint;     ///< modal basis used (empty for a rigid body)
  Eigen::MatrixXd rdd;         ///< (n_t x 3) m/s^2, acceleration of the frame origin in the body frame
  /// (n_t x 3) m/s, velocity of the frame origin in the body frame, A^T dr/dt. Optional: empty
  /// (0 rows) in files written before it was stored and from the CSV layout.
  Eigen::MatrixXd rd;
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
  bool stiffened = false;         ///< modal bodies: integrated with geometric stiffening
  /// Nodal-beam bodies only: their node states. The floating-frame terms above are then empty
  /// (0 rows) and the attachment forces are inertial.
  NodalBeamStates nodal;

  int n_modes() const { return static_cast<int>(a.cols()); }
  bool nodal_beam() const { return nodal.n_nodes() > 0; }
  /// "rigid", "flexible" or "nodal_beam".
  const char* kind() const;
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
