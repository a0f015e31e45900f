// The model of a scene, as the scene reader builds it and every later stage reads it (immutable):
// bodies of three kinds, joints, drivers, applied loads, gravity and the time settings.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/modes_file.h"
#include "sim/model/driver_motion.h"
#include "sim/model/inertia_invariants.h"
#include "sim/model/load_history.h"
#include "sim/model/nodal_beam_model.h"

namespace flexstress::sim {

enum class Formulation { kPlanar, kSpatial };
const char* FormulationName(Formulation f);  ///< "planar" or "spatial"

enum class BodyKind {
  kRigid,      ///< rigid body from mass properties or from a modes file's lumped masses
  kModal,      ///< floating frame with linear modes (or, ground_fixed, modes only)
  kNodalBeam,  ///< co-rotational beam elements between rigid node bodies
};
const char* BodyKindName(BodyKind k);  ///< "rigid", "flexible", "nodal_beam" (the scene's `type`)

/// Geometric stiffening of a modal body (docs/stiffening.md): off, on, or on when the axial-force
/// indicator of a first pass exceeds the body's threshold.
enum class StiffeningMode { kOff, kOn, kAuto };

/// The stiffening data a modal body integrates with, from its modes file (cut to the modes used).
struct BodyStiffening {
  /// Inertia cases (rigid and deformation) with axial force and their G_c (m x m): the modal
  /// stiffness gains sum_c l_c(t) G_c, l_c from the body's own motion.
  std::vector<LoadCase> inertia_cases;
  std::vector<Eigen::MatrixXd> inertia_G;
  /// Per node index: the G of the unit force cases there along x, y, z (empty where none). The
  /// node's second-order displacement is u2_k = -1/2 a^T G_k a (the chord shortening of a pinned
  /// link), so that a joint or load force F_k there stiffens the body by F_k G_k.
  std::vector<std::array<Eigen::MatrixXd, 3>> node_G;
  bool HasNode(int node) const { return node < static_cast<int>(node_G.size()) && node_G[static_cast<size_t>(node)][0].size() > 0; }
};

/// What the scene says about one body (independent of the formulation).
struct SceneBody {
  std::string name;
  BodyKind kind = BodyKind::kRigid;
  bool ground_fixed = false;   ///< modal: fixed to the ground, no rigid-body coordinates
  std::string source_path;     ///< modes file, body model (nodal beam), or "" (rigid from mass properties)
  std::string fingerprint;     ///< modal basis, or the modes file's basis the rigid masses came from
  InertiaInvariants inertia;   ///< rigid and modal bodies
  std::vector<std::int64_t> node_ids;
  Eigen::MatrixXd node_xyz_m;  ///< (n x 3) body frame
  Eigen::MatrixXd phi;         ///< (3n x m) translational mode shapes, node-major
  Eigen::MatrixXd psi;         ///< (3n x m) rotational mode shapes
  Eigen::VectorXd omega_rad_s, damping_ratio;  ///< (m)
  /// Modal bodies: the initial elastic state a(0) (sqrt(kg) m) and a'(0) (sqrt(kg) m/s), (m)
  /// each, zeros unless the scene gives them; kept by the assembly (docs/multibody.md §7).
  Eigen::VectorXd initial_a, initial_ad;
  bool planar_modes = true;    ///< no out-of-plane translation or in-plane rotation in any mode
  NodalBeamModel nodal;        ///< nodal beams only
  /// Nodal beams: start from the static equilibrium under gravity and the loads at t = 0 instead
  /// of undeformed (sim/assembly/static_preload.h).
  bool static_preload = false;
  // Modal bodies: geometric stiffening.
  StiffeningMode stiffening_mode = StiffeningMode::kOff;
  double stiffening_threshold = 0.01;  ///< auto: axial force / Euler load that switches it on
  bool stiffened = false;      ///< the body is integrated stiffened (on, or auto after the first pass)
  ModalStiffening stiffening_data;  ///< from the modes file (the indicator uses every case)
  BodyStiffening stiffening;   ///< what the equations use when stiffened
  // Initial guess of the pose and velocity (inertial), corrected by the assembly.
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();

  int n_modes() const { return static_cast<int>(omega_rad_s.size()); }
  int NodeIndex(std::int64_t id) const;
  /// First circular frequency (modal: first mode; nodal beam: its damping reference), or 0.
  double FirstFrequency() const;
};

enum class JointType { kRevolute, kSpherical, kPrismatic, kFixed };
const char* JointTypeName(JointType t);

struct JointSide {
  int body = -1;               ///< index into the bodies; -1 = ground
  int node = -1;               ///< node index in the body
  std::int64_t node_id = -1;
  Eigen::Vector3d ground_point = Eigen::Vector3d::Zero();   ///< inertial (ground side)
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();          ///< joint axis, body frame (ground: inertial)
  Eigen::Vector3d ref = Eigen::Vector3d::UnitX();           ///< reference direction normal to the axis
};

struct JointModel {
  std::string name;
  JointType type = JointType::kRevolute;
  std::array<JointSide, 2> side;
  int driver = -1;             ///< index into the drivers, -1 if free
};

struct DriverModel {
  std::string name;
  int joint = -1;
  DriverMotion motion;         ///< rad for a revolute, m for a prismatic joint
};

struct AppliedLoad {
  std::string name;
  int body = 0;
  int node = 0;
  std::int64_t node_id = 0;
  bool torque = false;          ///< torque (N m) instead of force (N)
  bool body_frame = false;      ///< direction turns with the body frame (a nodal beam: with the node)
  Eigen::Vector3d direction = Eigen::Vector3d::UnitX();  ///< unit
  LoadHistory history;
};

/// Accepted IDA tolerances (docs/reliability.md). rtol below 1e-14 is within a few ulps of double
/// precision (IDA cannot meet it); above 1e-2 the trajectory has no digits worth a stress. atol
/// is the absolute error of every coordinate and velocity (m, rad, modal coordinates in
/// sqrt(kg) m, and their rates per s): above 1e-2 it passes errors of a centimetre; below 1e-20
/// its inverse, IDA's weight, nears overflow.
inline constexpr double kMinRtol = 1e-14, kMaxRtol = 1e-2;
inline constexpr double kMinAtol = 1e-20, kMaxAtol = 1e-2;
/// Output steps of one run: 10^7 steps of the smallest scene hold about 2.4 GB of trajectory
/// (10^6 steps are the benchmark, bench/recover_stream.sh); more ends in std::bad_alloc.
inline constexpr double kMaxOutputSteps = 1e7;

struct TimeSettings {
  double t_end_s = 0;
  double output_step_s = 0;
  double rtol = 1e-8;
  double atol = 1e-10;
  int max_order = 4;   ///< BDF order limit (with automatic_order: the one it starts with)
  bool automatic_order = true;   ///< lower the limit when the error test fails on most steps
  double max_step_growth = 2.0;  ///< largest step-size growth factor after a successful step (IDA: 2)
  bool equilibrate = true;       ///< equilibrated LU of IDA's iteration matrix (false: plain dense LU)
  /// IDA's absolute tolerances. "uniform": atol for every coordinate and velocity; "scaled": a
  /// mode's velocity gets omega times the atol of its coordinate (cheaper on lightly damped stiff
  /// modes, less accurate in their accelerations; docs/multibody.md §6, "Error weights").
  std::string error_weights = "uniform";
  /// "auto" (sparse when a body is a nodal beam), "dense" or "sparse" (KLU on the DAE's pattern).
  std::string linear_solver = "auto";
  /// "ida" (variable order and step, error-controlled) or "generalized_alpha" (a fixed step
  /// step_s, numerical damping rho_inf of the modes the step does not resolve; sim/run/generalized_alpha.h).
  std::string integrator = "ida";
  double step_s = 0;       ///< generalized_alpha: the largest step (0: not given)
  double rho_inf = 0.8;    ///< generalized_alpha: spectral radius at infinite frequency
};

struct MultibodyModel {
  std::string file;             ///< scene file, for messages
  std::vector<SceneBody> bodies;
  std::vector<JointModel> joints;
  std::vector<DriverModel> drivers;
  std::vector<AppliedLoad> loads;
  Eigen::Vector3d gravity_m_s2 = Eigen::Vector3d::Zero();
};

struct Scene {
  std::string file;
  MultibodyModel multibody;
  TimeSettings time;
  Formulation formulation = Formulation::kSpatial;
  std::string formulation_reason;  ///< why this formulation was chosen
};

}  // namespace flexstress::sim
