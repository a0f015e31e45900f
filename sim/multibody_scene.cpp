// Parsing of kind = "multibody" scenes (docs/input-formats.md) and the choice of formulation.
#include <cmath>
#include <filesystem>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "common/csv_table.h"
#include "common/error.h"
#include "common/toml_table.h"
#include "sim/scene.h"
#include "sim/scene_parsing.h"

namespace flexstress::sim {
namespace {

// Body with its nodes from a modes file (flexible, or rigid with the lumped masses of the model).
void FromModesFile(TomlTable& b, BodyModel& body, const std::string& path, bool flexible) {
  const ModesData md = ReadModesFile(path);
  body.modes_path = path;
  body.fingerprint = md.fingerprint;
  body.node_ids = md.node_ids;
  body.node_xyz_m = md.node_xyz_m;
  const int m = flexible ? static_cast<int>(b.GetInt("modes_used", md.n_modes())) : 0;
  if (m < 0 || m > md.n_modes()) {
    b.Fail("modes_used", "must be between 0 and " + std::to_string(md.n_modes()) + " (the modes in " + path + ")");
  }
  const int n = md.n_nodes();
  body.phi = Eigen::MatrixXd::Zero(3 * n, m);
  body.psi = Eigen::MatrixXd::Zero(3 * n, m);
  for (int p = 0; p < n; ++p) {
    for (int i = 0; i < m; ++i) {
      body.phi.block<3, 1>(3 * p, i) = md.Translation(i, p);
      body.psi.block<3, 1>(3 * p, i) = md.Rotation(i, p);
    }
  }
  body.omega_rad_s = md.omega_rad_s.head(m);
  body.damping_ratio = Eigen::VectorXd::Zero(m);
  if (flexible && b.Has("damping_ratio")) {
    const auto raw = b.GetNumberOrArray("damping_ratio");
    if (raw.size() == 1) {
      body.damping_ratio.setConstant(raw[0]);
    } else if (static_cast<int>(raw.size()) == m) {
      for (int i = 0; i < m; ++i) body.damping_ratio[i] = raw[static_cast<size_t>(i)];
    } else {
      b.Fail("damping_ratio", "give one value or one per mode used (" + std::to_string(m) + ")");
    }
    for (int i = 0; i < m; ++i) {
      if (!(body.damping_ratio[i] >= 0.0 && body.damping_ratio[i] < 1.0)) b.Fail("damping_ratio", "each ratio must lie in [0, 1)");
    }
  }
  body.inertia = InertiaInvariants::FromNodes(md.node_mass_kg, md.node_xyz_m, body.phi, m);
  if (m > 0) {
    // The floating-frame equations use the lumped node masses (as the load cases of METHOD §3 do);
    // modes computed with another mass matrix would not be orthonormal in it.
    const double dev = (body.inertia.modal_mass - Eigen::MatrixXd::Identity(m, m)).cwiseAbs().maxCoeff();
    if (md.mass_kind != "lumped" || dev > 1e-6) {
      b.Fail("modes_file", path + " holds " + md.mass_kind + "-mass modes (Phi^T M_lumped Phi differs from I by " +
                               std::to_string(dev) + "); a flexible multibody body needs lumped-mass modes "
                               "([modes] mass = \"lumped\" in its body model)");
    }
  }
  // In-plane modes: no z translation, no rotation about x or y, up to the eigensolver's noise.
  body.planar_modes = true;
  if (m > 0 && body.phi.rows() > 0) {
    const double scale_t = body.phi.cwiseAbs().maxCoeff(), scale_r = std::max(body.psi.cwiseAbs().maxCoeff(), scale_t);
    const double out_t = body.phi(Eigen::seq(2, Eigen::last, 3), Eigen::all).cwiseAbs().maxCoeff();
    const double out_r = std::max(body.psi(Eigen::seq(0, Eigen::last, 3), Eigen::all).cwiseAbs().maxCoeff(),
                                  body.psi(Eigen::seq(1, Eigen::last, 3), Eigen::all).cwiseAbs().maxCoeff());
    body.planar_modes = out_t <= 1e-9 * scale_t && out_r <= 1e-9 * scale_r;
  }
}

void RigidFromProperties(TomlTable& b, BodyModel& body) {
  const double mass = b.GetPositive("mass_kg");
  const Eigen::Vector3d com = GetVector(b, "com_m", Eigen::Vector3d::Zero());
  const auto in = b.GetDoubles("inertia_kg_m2");
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  if (in.size() == 3) {
    J.diagonal() << in[0], in[1], in[2];
  } else if (in.size() == 6) {  // Ixx, Iyy, Izz, Ixy, Iyz, Izx
    J << in[0], in[3], in[5], in[3], in[1], in[4], in[5], in[4], in[2];
  } else {
    b.Fail("inertia_kg_m2", "give [Ixx, Iyy, Izz] or [Ixx, Iyy, Izz, Ixy, Iyz, Izx] about the centre of mass");
  }
  // Principal moments of a real mass distribution are >= 0 and obey the triangle inequality
  // I1 + I2 >= I3 (tolerance for round-off in the given numbers).
  const Eigen::Vector3d I = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues();
  const double tol = 1e-9 * std::max(J.trace(), 1e-300);
  if (I.minCoeff() < -tol || I[0] + I[1] < I[2] - tol) {
    b.Fail("inertia_kg_m2", "no mass distribution has these principal moments (they must be >= 0 and the two "
                            "smaller must add up to at least the largest)");
  }
  body.inertia = InertiaInvariants::FromRigid(mass, com, J);
  auto points = b.GetTableArray("points");
  if (points.empty()) b.Fail("points", "a rigid body without modes_file needs [[bodies.points]] (id, xyz_m) for its joints");
  body.node_xyz_m.resize(static_cast<long>(points.size()), 3);
  for (size_t k = 0; k < points.size(); ++k) {
    const std::int64_t id = points[k].GetInt("id");
    if (body.NodeIndex(id) >= 0) points[k].Fail("id", "point " + std::to_string(id) + " defined twice");
    body.node_ids.push_back(id);
    body.node_xyz_m.row(static_cast<long>(k)) = GetVector(points[k], "xyz_m", Eigen::Vector3d::Zero()).transpose();
    points[k].RejectUnknownKeys();
  }
  body.phi = Eigen::MatrixXd::Zero(3 * static_cast<long>(points.size()), 0);
  body.psi = body.phi;
}

BodyModel ParseBody(TomlTable& b, const std::map<std::string, std::string>& overrides, const std::string& base_dir) {
  BodyModel body;
  body.name = b.GetString("name");
  if (body.name == "ground") b.Fail("name", "'ground' is the fixed frame; give the body another name");
  if (body.name.empty() || body.name.find('/') != std::string::npos) b.Fail("name", "must be non-empty and without '/'");
  const std::string type = b.GetChoice("type", {"rigid", "flexible"});
  body.flexible = type == "flexible";
  std::string modes_path;
  auto it = overrides.find(body.name);
  if (it != overrides.end()) {
    modes_path = it->second;
    if (b.Has("modes_file")) b.GetString("modes_file");
  } else if (b.Has("modes_file")) {
    modes_path = ResolvePath(base_dir, b.GetString("modes_file"));
  }
  if (body.flexible && modes_path.empty()) b.Fail("modes_file", "a flexible body needs its modes file");
  if (!modes_path.empty()) {
    FromModesFile(b, body, modes_path, body.flexible);
    // A rigid switch of a flexible body keeps its keys valid (that is how QSR runs are made).
    if (!body.flexible) {
      if (b.Has("modes_used")) b.GetInt("modes_used");
      if (b.Has("damping_ratio")) b.GetNumberOrArray("damping_ratio");
    }
  } else {
    RigidFromProperties(b, body);
  }
  for (auto& pm : b.GetTableArray("point_masses")) {
    const std::int64_t node = pm.GetInt("node");
    const int p = body.NodeIndex(node);
    if (p < 0) pm.Fail("node", "body '" + body.name + "' has no node " + std::to_string(node));
    if (body.flexible) {
      pm.Fail("node", "a point mass on a flexible body belongs in its body model ([[point_masses]] there), so that its "
                      "modes and load cases include it");
    }
    body.inertia.AddPointMass(pm.GetPositive("mass_kg"), body.node_xyz_m.row(p).transpose());
    pm.RejectUnknownKeys();
  }
  ParsePose(b, body);
  b.RejectUnknownKeys();
  return body;
}

int FindBody(const std::vector<BodyModel>& bodies, const std::string& name) {
  for (size_t k = 0; k < bodies.size(); ++k) {
    if (bodies[k].nodal_beam < 0 && bodies[k].name == name) return static_cast<int>(k);
  }
  return -2;
}

int FindBeam(const MultibodyModel& m, const std::string& name) {
  for (size_t k = 0; k < m.beams.size(); ++k) {
    if (m.beams[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

std::string BodyNames(const MultibodyModel& m) {
  std::string s = "ground";
  for (const auto& b : m.bodies) {
    if (b.nodal_beam < 0) s += ", " + b.name;
  }
  for (const auto& b : m.beams) s += ", " + b.name;
  return s;
}

// The body and node of an attachment: a node of a nodal beam is a body of its own.
struct NodeRef {
  int body = -1, node = -1;
  std::int64_t node_id = -1;
};
NodeRef FindNode(TomlTable& t, const MultibodyModel& m, int body, const std::string& body_key, const std::string& node_key) {
  NodeRef r;
  r.node_id = t.GetInt(node_key);
  const std::string name = t.GetString(body_key);
  const int beam = FindBeam(m, name);
  if (beam >= 0) {
    const NodalBeamModel& nb = m.beams[static_cast<size_t>(beam)];
    const int i = nb.NodeIndex(r.node_id);
    if (i < 0) t.Fail(node_key, "nodal beam '" + name + "' has no node " + std::to_string(r.node_id) + " (see " + nb.model_path + ")");
    r.body = nb.first_body + i;
    r.node = 0;
    return r;
  }
  const BodyModel& b = m.bodies[static_cast<size_t>(body)];
  r.body = body;
  r.node = b.NodeIndex(r.node_id);
  if (r.node < 0) {
    t.Fail(node_key, "body '" + b.name + "' has no node " + std::to_string(r.node_id) +
                         (b.modes_path.empty() ? "" : " (see " + b.modes_path + ")"));
  }
  return r;
}

JointSide ParseSide(TomlTable& j, const MultibodyModel& m, int k) {
  const std::string n = std::to_string(k);
  JointSide s;
  const std::string body = j.GetString("body" + n);
  s.body = body == "ground" ? -1 : FindBody(m.bodies, body);
  if (s.body == -2 && FindBeam(m, body) < 0) j.Fail("body" + n, "no body named '" + body + "' (bodies: " + BodyNames(m) + ")");
  if (s.body == -1) {
    if (j.Has("node" + n)) j.Fail("node" + n, "ground has no nodes: give point" + n + "_m = [x, y, z]");
    s.ground_point = GetVector(j, "point" + n + "_m", Eigen::Vector3d::Zero());
  } else {
    if (j.Has("point" + n + "_m")) j.Fail("point" + n + "_m", "a body is joined at one of its nodes: give node" + n);
    const NodeRef r = FindNode(j, m, s.body, "body" + n, "node" + n);
    s.body = r.body;
    s.node = r.node;
    s.node_id = r.node_id;
  }
  s.axis = GetUnit(j, "axis" + n, Eigen::Vector3d::UnitZ());
  Eigen::Vector3d ref = GetVector(j, "ref" + n, std::abs(s.axis.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  ref -= ref.dot(s.axis) * s.axis;
  if (!(ref.norm() > 1e-9)) j.Fail("ref" + n, "must not be parallel to axis" + n);
  s.ref = ref.normalized();
  return s;
}

DriverMotion ParseMotion(TomlTable& d, bool angular, const std::string& base_dir) {
  const std::string motion = d.GetChoice("motion", {"constant_speed", "polynomial", "table"});
  if (motion == "constant_speed") {
    // Only the keys of this joint's kind are read, so another kind's key is an unknown key.
    const std::vector<std::string> keys =
        angular ? std::vector<std::string>{"speed_rpm", "speed_rad_s"} : std::vector<std::string>{"speed_m_s"};
    int given = 0;
    for (const auto& k : keys) given += d.Has(k) ? 1 : 0;
    if (given != 1) d.Fail("motion", "give exactly one of " + keys[0] + (angular ? " or " + keys[1] : std::string()));
    double speed = 0;
    if (!angular) speed = d.GetDouble("speed_m_s");
    else if (d.Has("speed_rpm")) speed = d.GetDouble("speed_rpm") * 2 * M_PI / 60.0;
    else speed = d.GetDouble("speed_rad_s");
    double initial = 0;
    if (angular) {
      if (d.Has("initial_deg") && d.Has("initial_rad")) d.Fail("initial_deg", "give initial_deg or initial_rad, not both");
      initial = d.Has("initial_rad") ? d.GetDouble("initial_rad") : d.GetDouble("initial_deg", 0.0) * M_PI / 180.0;
    } else {
      initial = d.GetDouble("initial_m", 0.0);
    }
    return DriverMotion::ConstantSpeed(initial, speed);
  }
  if (motion == "polynomial") {
    const auto c = d.GetDoubles("coefficients");
    if (c.empty()) d.Fail("coefficients", "give at least one coefficient");
    return DriverMotion::Polynomial(Eigen::Map<const Eigen::VectorXd>(c.data(), static_cast<long>(c.size())));
  }
  const std::string file = ResolvePath(base_dir, d.GetString("table_file"));
  const CsvTable csv = ReadCsvTable(file);
  return DriverMotion::Table(csv.values.col(csv.RequireColumn("t_s")), csv.values.col(csv.RequireColumn("value")), file);
}

}  // namespace

Formulation ChooseFormulation(const MultibodyModel& m, const std::string& requested, std::string& reason) {
  if (requested == "spatial") {
    reason = "requested";
    return Formulation::kSpatial;
  }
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
    return Formulation::kPlanar;
  }
  reason = why;
  return Formulation::kSpatial;
}

void ParseMultibodyScene(TomlTable& root, Scene& s, const std::map<std::string, std::string>& modes_overrides,
                         const std::string& formulation_override) {
  const std::string base_dir = std::filesystem::path(s.file).parent_path().string();
  MultibodyModel& m = s.multibody;
  m.file = s.file;
  std::string formulation;
  {
    TomlTable scene = root.GetTable("scene");
    s.kind = scene.GetChoice("kind", {"multibody"});
    formulation = scene.GetChoice("formulation", {"auto", "planar", "spatial"}, "auto");
    m.gravity_m_s2 = GetVector(scene, "gravity_m_s2", Eigen::Vector3d::Zero());
    scene.RejectUnknownKeys();
  }
  if (!formulation_override.empty()) formulation = formulation_override;
  for (auto& b : root.GetTableArray("bodies")) {
    const std::string name = b.GetString("name");
    if (FindBody(m.bodies, name) >= 0 || FindBeam(m, name) >= 0) b.Fail("name", "body '" + name + "' defined twice");
    if (b.GetChoice("type", {"rigid", "flexible", "nodal_beam"}) == "nodal_beam") {
      if (name == "ground" || name.empty() || name.find('/') != std::string::npos) {
        b.Fail("name", "must be non-empty, without '/' and not 'ground'");
      }
      if (modes_overrides.count(name)) {
        throw InputError("--modes " + name + "=...: body '" + name + "' is a nodal beam, which has no modes file");
      }
      AddNodalBeam(b, base_dir, m);
      continue;
    }
    m.bodies.push_back(ParseBody(b, modes_overrides, base_dir));
  }
  if (m.bodies.empty()) throw InputError(AtLocation(s.file, 0, "no [[bodies]]"));
  std::vector<std::string> attachment_names;
  auto unique_name = [&](TomlTable& t, const std::string& name) {
    if (name.empty() || name.find('/') != std::string::npos) t.Fail("name", "must be non-empty and without '/'");
    for (const auto& n : attachment_names) {
      if (n == name) t.Fail("name", "'" + name + "' is already the name of a joint or load");
    }
    attachment_names.push_back(name);
  };
  std::vector<TomlTable> joint_tables = root.GetTableArray("joints");
  for (auto& j : joint_tables) {
    JointModel jm;
    jm.name = j.GetString("name");
    unique_name(j, jm.name);
    const std::string type = j.GetChoice("type", {"revolute", "spherical", "prismatic", "fixed"});
    jm.type = type == "revolute" ? JointType::kRevolute
              : type == "spherical" ? JointType::kSpherical
              : type == "prismatic" ? JointType::kPrismatic : JointType::kFixed;
    jm.side = {ParseSide(j, m, 1), ParseSide(j, m, 2)};
    if (jm.side[0].body == jm.side[1].body) j.Fail("body2", "a joint needs two different bodies");
    j.RejectUnknownKeys();
    m.joints.push_back(jm);
  }
  for (auto& d : root.GetTableArray("drivers")) {
    DriverModel dm;
    dm.name = d.GetString("name");
    for (const auto& other : m.drivers) {
      if (other.name == dm.name) d.Fail("name", "driver '" + dm.name + "' defined twice");
    }
    const std::string joint = d.GetString("joint");
    for (size_t k = 0; k < m.joints.size(); ++k) {
      if (m.joints[k].name == joint) dm.joint = static_cast<int>(k);
    }
    if (dm.joint < 0) d.Fail("joint", "no joint named '" + joint + "' in [[joints]]");
    JointModel& jm = m.joints[static_cast<size_t>(dm.joint)];
    if (jm.type != JointType::kRevolute && jm.type != JointType::kPrismatic) {
      d.Fail("joint", "joint '" + joint + "' is " + JointTypeName(jm.type) +
                          ": only revolute (angle) and prismatic (slide) joints can be driven");
    }
    if (jm.driver >= 0) d.Fail("joint", "joint '" + joint + "' already has a driver");
    dm.motion = ParseMotion(d, jm.type == JointType::kRevolute, base_dir);
    jm.driver = static_cast<int>(m.drivers.size());
    d.RejectUnknownKeys();
    m.drivers.push_back(std::move(dm));
  }
  for (auto& l : root.GetTableArray("loads")) {
    AppliedLoad load;
    load.name = l.GetString("name");
    unique_name(l, load.name);
    const std::string body = l.GetString("body");
    const int found = FindBody(m.bodies, body), beam = FindBeam(m, body);
    if (found < 0 && beam < 0) l.Fail("body", "no body named '" + body + "' (loads act on bodies, not on ground)");
    const NodeRef r = FindNode(l, m, found, "body", "node");
    load.body = r.body;
    load.node = r.node;
    load.node_id = r.node_id;
    const BodyModel& b = m.bodies[static_cast<size_t>(load.body)];
    load.torque = l.GetChoice("kind", {"force", "torque"}, "force") == "torque";
    load.body_frame = l.GetChoice("frame", {"inertial", "body"}, "inertial") == "body";
    if (!l.Has("direction")) l.Fail("direction", "required: the direction of the force or torque, e.g. [0, -1, 0]");
    load.direction = GetUnit(l, "direction", Eigen::Vector3d::UnitX());
    const double w1 = beam >= 0 ? m.beams[static_cast<size_t>(beam)].omega1_rad_s : b.n_modes() ? b.omega_rad_s[0] : 0.0;
    load.history = LoadHistory::Parse(l, w1, base_dir, load.torque ? "amplitude_Nm" : "amplitude_N");
    l.RejectUnknownKeys();
    m.loads.push_back(std::move(load));
  }
  s.formulation = ChooseFormulation(m, formulation, s.formulation_reason);
  if (s.formulation == Formulation::kSpatial && !m.beams.empty()) {
    throw InputError(s.file + ": nodal beam '" + m.beams.front().name + "' needs the planar formulation, but the scene is "
                     "spatial (" + s.formulation_reason + "); nodal beams are planar co-rotational elements in this version");
  }
  {
    TomlTable t = root.GetTable("time");
    double period = 0;
    for (const auto& d : m.drivers) {
      if (period == 0 && m.joints[static_cast<size_t>(d.joint)].type == JointType::kRevolute) period = d.motion.Period();
    }
    auto need_period = [&](const std::string& key) {
      if (period <= 0) t.Fail(key, "cycles need a revolute driver at constant speed; give seconds instead");
      return period;
    };
    if (t.Has("t_end_s") == t.Has("t_end_cycles")) t.Fail("", "give exactly one of t_end_s or t_end_cycles");
    s.time.t_end_s = t.Has("t_end_s") ? t.GetPositive("t_end_s") : t.GetPositive("t_end_cycles") * need_period("t_end_cycles");
    if (t.Has("output_step_s") == t.Has("outputs_per_cycle")) t.Fail("", "give exactly one of output_step_s or outputs_per_cycle");
    s.time.output_step_s = t.Has("output_step_s") ? t.GetPositive("output_step_s")
                                                  : need_period("outputs_per_cycle") / t.GetPositive("outputs_per_cycle");
    s.time.rtol = t.GetPositive("rtol", 1e-8);
    s.time.atol = t.GetPositive("atol", 1e-10);
    s.time.max_order = static_cast<int>(t.GetInt("max_order", 4));
    if (s.time.max_order < 1 || s.time.max_order > 5) t.Fail("max_order", "the BDF order limit must be 1 to 5");
    t.RejectUnknownKeys();
  }
  root.RejectUnknownKeys();
}

}  // namespace flexstress::sim
