// Small readers shared by the multibody scene parsers.
#include "sim/scene_parsing.h"

#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>

namespace flexstress::sim {

Eigen::Vector3d GetVector(TomlTable& t, const std::string& key, const Eigen::Vector3d& fallback) {
  if (!t.Has(key)) return fallback;
  const auto v = t.GetDoubles(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Vector3d GetUnit(TomlTable& t, const std::string& key, const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d v = GetVector(t, key, fallback);
  if (!(v.norm() > 0) || !v.allFinite()) t.Fail(key, "must be a non-zero vector");
  return v.normalized();
}

std::string ResolvePath(const std::string& base_dir, const std::string& p) {
  std::filesystem::path fp = p;
  if (fp.is_relative()) fp = std::filesystem::path(base_dir) / fp;
  return fp.string();
}

void ParsePose(TomlTable& b, BodyModel& body) {
  body.position_m = GetVector(b, "position_m", Eigen::Vector3d::Zero());
  const double angle = b.GetDouble("angle_deg", 0.0) * M_PI / 180.0;
  body.rotation = Eigen::AngleAxisd(angle, GetUnit(b, "rotation_axis", Eigen::Vector3d::UnitZ())).toRotationMatrix();
  body.velocity_m_s = GetVector(b, "velocity_m_s", Eigen::Vector3d::Zero());
  body.angular_velocity_rad_s = GetVector(b, "angular_velocity_rad_s", Eigen::Vector3d::Zero());
}

}  // namespace flexstress::sim
