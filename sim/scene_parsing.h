// Small readers shared by the multibody scene parsers: vectors, unit vectors, paths relative to
// the scene file, and the initial pose of a body.
#pragma once

#include <string>

#include <Eigen/Core>

#include "common/toml_table.h"
#include "sim/floating_body.h"
#include "sim/multibody_system.h"

namespace flexstress::sim {

Eigen::Vector3d GetVector(TomlTable& t, const std::string& key, const Eigen::Vector3d& fallback);
/// Normalised; fails naming the key for a zero or non-finite vector.
Eigen::Vector3d GetUnit(TomlTable& t, const std::string& key, const Eigen::Vector3d& fallback);
/// `p` relative to the scene's directory unless absolute.
std::string ResolvePath(const std::string& base_dir, const std::string& p);
/// position_m, angle_deg about rotation_axis, velocity_m_s, angular_velocity_rad_s.
void ParsePose(TomlTable& b, BodyModel& body);
/// A [[bodies]] table of type "nodal_beam": reads its body model, appends the beam to m.beams and
/// one rigid body per node to m.bodies.
void AddNodalBeam(TomlTable& b, const std::string& base_dir, MultibodyModel& m);

}  // namespace flexstress::sim
