// Planar or spatial formulation of a scene.
#include "sim/scene/formulation.h"

#include <cmath>

#include "common/error.h"

namespace flexstress::sim {

Formulation ChooseFormulation(const MultibodyModel& m, const std::string& requested, std::string& reason) {
  Formulation f = Formulation::kSpatial;
  if (requested == "spatial") {
    reason = "requested";
  } else {
    // The first thing that leaves the x-y plane, if any.
    std::string why;
    const double tol = 1e-12;
    for (const auto& b : m.bodies) {
      if (!why.empty()) break;
      if (std::abs(b.position_m.z()) > tol || std::abs(b.velocity_m_s.z()) > tol) why = "body '" + b.name + "' is off the x-y plane";
      else if ((b.rotation.col(2) - Eigen::Vector3d::UnitZ()).norm() > tol) why = "body '" + b.name + "' is turned out of the x-y plane";
      else if (b.angular_velocity_rad_s.head<2>().norm() > tol) why = "body '" + b.name + "' turns about an in-plane axis";
      else if (!b.planar_modes) why = "body '" + b.name + "' has out-of-plane modes";
    }
    for (const auto& j : m.joints) {
      if (!why.empty()) break;
      if (j.type == JointType::kSpherical) why = "joint '" + j.name + "' is spherical";
      for (const auto& s : j.side) {
        if (why.empty() && (s.axis - Eigen::Vector3d::UnitZ()).norm() > tol) why = "joint '" + j.name + "' has an axis other than +z";
      }
    }
    if (why.empty() && std::abs(m.gravity_m_s2.z()) > tol) why = "gravity has a z component";
    for (const auto& l : m.loads) {
      if (!why.empty()) break;
      const bool in_plane = l.torque ? l.direction.head<2>().norm() <= tol : std::abs(l.direction.z()) <= tol;
      if (!in_plane) why = std::string(l.torque ? "torque" : "force") + " '" + l.name + "' leaves the x-y plane";
    }
    if (requested == "planar" && !why.empty()) {
      throw InputError(m.file + ": formulation = \"planar\" but " + why + " (use \"spatial\" or \"auto\")");
    }
    if (why.empty()) {
      reason = requested == "planar" ? "requested" : "every body, joint, load and gravity lies in the x-y plane";
      f = Formulation::kPlanar;
    } else {
      reason = why;
    }
  }
  if (f == Formulation::kSpatial) {
    for (const auto& b : m.bodies) {
      if (b.kind != BodyKind::kNodalBeam) continue;
      const std::string why_spatial = " (the scene is spatial: " + reason + ")";
      if (b.nodal.spatial_elements.empty()) {
        throw InputError(m.file + ": nodal beam '" + b.name + "' cannot be spatial" + why_spatial + ": " + b.nodal.spatial_refusal);
      }
      if (b.nodal.consistent_mass) {
        throw InputError(m.file + ": nodal beam '" + b.name + "': mass = \"consistent\" is planar only; a spatial nodal "
                         "beam has lumped node masses and rotary inertias" + why_spatial);
      }
    }
  }
  return f;
}

}  // namespace flexstress::sim
