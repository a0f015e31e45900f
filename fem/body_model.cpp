// Body-model TOML parsing with strict checks.
#include "fem/body_model.h"

#include <cctype>
#include <cmath>
#include <map>
#include <sstream>

#include "common/error.h"
#include "common/format.h"
#include "common/id_index.h"
#include "common/provenance.h"
#include "common/toml_table.h"
#include "fem/mesh_file.h"
#include "fem/solid_element.h"
#include "fem/solid_mesh.h"

namespace flexstress::fem {
namespace {

Section ParseSection(TomlTable& t) {
  Section s;
  const std::string shape = t.GetChoice("shape", {"rectangle", "general"}, "general");
  if (shape == "rectangle") {
    const double b = t.GetPositive("b_m");  // width, along local z
    const double h = t.GetPositive("h_m");  // height, along local y (the in-plane bending direction)
    s.A_m2 = b * h;
    s.Iz_m4 = b * h * h * h / 12.0;
    s.Iy_m4 = h * b * b * b / 12.0;
    const double lo = std::min(b, h), hi = std::max(b, h);
    // Saint-Venant torsion constant of a rectangle (Roark, series truncated after the first term).
    s.J_m4 = hi * lo * lo * lo * (1.0 / 3.0 - 0.21 * lo / hi * (1.0 - std::pow(lo / hi, 4) / 12.0));
    s.y_extreme_m = h / 2.0;
    s.z_extreme_m = b / 2.0;
  } else {
    s.A_m2 = t.GetPositive("A_m2");
    s.Iz_m4 = t.GetPositive("Iz_m4");
    s.out_of_plane_assumed = !t.Has("Iy_m4") || !t.Has("J_m4");
    s.Iy_m4 = t.GetPositive("Iy_m4", s.Iz_m4);
    s.J_m4 = t.GetPositive("J_m4", s.Iy_m4 + s.Iz_m4);
    if (t.Has("h_m")) {
      s.y_extreme_m = t.GetPositive("h_m") / 2.0;
    } else {
      // Solid rectangle with these A and Iz: h = sqrt(12 Iz / A).
      s.y_extreme_m = std::sqrt(12.0 * s.Iz_m4 / s.A_m2) / 2.0;
    }
    s.z_extreme_m = t.Has("b_m") ? t.GetPositive("b_m") / 2.0 : s.A_m2 / (2.0 * s.y_extreme_m) / 2.0;
  }
  t.RejectUnknownKeys();
  return s;
}

// Accepted material constants (docs/reliability.md): beyond them a model is a typing error or a
// stand-in for something the tools cannot represent accurately. Soft elastomers are ~1e6 Pa, steel
// 2.1e11; up to 1e18 a stiffer material stands for a rigid body (1e6 x steel still integrates,
// tests/sim/multibody_extremes_test.cpp). Densities: aerogels ~1, osmium 2.26e4.
constexpr double kMinE_Pa = 1e3, kMaxE_Pa = 1e18;
constexpr double kMinRho_kg_m3 = 1e-3, kMaxRho_kg_m3 = 1e6;
// Below this ratio of its length to the longest element's, a frame element's stiffness (EI/L^3)
// swamps the others: its frequencies drift by round-off at 1e-5 and K is singular at 1e-6.
constexpr double kMinLengthRatio = 1e-4;
// A point mass above this multiple of the body's own mass: the lowest frequencies lose their
// digits (1e10 x gave omega_1 80 % off, 1e12 x a negative omega^2 on the beam example).
constexpr double kMaxPointMassRatio = 1e6;

void RequireRange(TomlTable& t, const std::string& key, double v, double lo, double hi, const std::string& unit,
                  const std::string& why) {
  if (v >= lo && v <= hi) return;
  t.Fail(key, FormatNumber(v) + " " + unit + " is outside the accepted range [" + FormatNumber(lo) + ", " + FormatNumber(hi) +
                  "] " + unit + " (" + why + ")");
}

// A node or element id of a [mesh] row: TOML numbers in a row are read as doubles, so 2.5 must be
// refused here rather than truncated to 2.
std::int64_t IdOf(double v, const std::string& where, const std::string& what) {
  if (!(v == std::round(v)) || !(std::abs(v) <= 9007199254740992.0)) {  // 2^53: every integer exact
    throw InputError(where + ": " + what + " " + FormatNumber(v, "%.15g") + " is not an integer");
  }
  return static_cast<std::int64_t>(v);
}

}  // namespace

bool IsSolid(ElementType t) { return t != ElementType::kFrame2; }

SolidShape ShapeOf(ElementType t) {
  switch (t) {
    case ElementType::kTet10: return SolidShape::kTet10;
    case ElementType::kHex8: return SolidShape::kHex8;
    case ElementType::kHex20: return SolidShape::kHex20;
    case ElementType::kHex20R: return SolidShape::kHex20R;
    default: return SolidShape::kTet4;
  }
}

const char* ElementTypeName(ElementType t) {
  switch (t) {
    case ElementType::kFrame2: return "frame2";
    case ElementType::kTet4: return "tet4";
    case ElementType::kTet10: return "tet10";
    case ElementType::kHex8: return "hex8";
    case ElementType::kHex20: return "hex20";
    case ElementType::kHex20R: return "hex20r";
  }
  return "?";
}

const char* CouplingName(Coupling c) { return c == Coupling::kRigid ? "rigid" : "distributing"; }

int Mesh::NodeIndex(std::int64_t id) const { return IndexOfId(node_ids, id); }

int Mesh::ElementIndex(std::int64_t id) const { return IndexOfId(ElementIds(), id); }

std::vector<std::int64_t> Mesh::ElementIds() const {
  std::vector<std::int64_t> ids;
  for (const auto& e : elements) ids.push_back(e.id);
  return ids;
}

double BodyModel::ElementLength(int e) const {
  const auto& nodes = mesh.elements[static_cast<size_t>(e)].nodes;
  return (mesh.node_xyz_m.row(nodes.front()) - mesh.node_xyz_m.row(nodes.back())).norm();
}

int BodyModel::PointIndex(std::int64_t id) const {
  const int p = mesh.NodeIndex(id);
  if (p >= 0) return p;
  for (int k = 0; k < n_interfaces(); ++k) {
    if (interfaces[static_cast<size_t>(k)].id == id) return n_nodes() + k;
  }
  return -1;
}

std::int64_t BodyModel::PointId(int point) const {
  return point < n_nodes() ? mesh.node_ids[static_cast<size_t>(point)] : interfaces[static_cast<size_t>(point - n_nodes())].id;
}

DofLayout BodyModel::PointLayout(int point) const { return point < n_nodes() ? layout : DofLayout::kSpatialFrame; }

int BodyModel::PointDof(int point, int d) const {
  return point < n_nodes() ? point * dofs_per_node() + d : n_nodes() * dofs_per_node() + 6 * (point - n_nodes()) + d;
}

const std::vector<int>& NodeSet(const BodyModel& m, const std::string& name, const std::string& where) {
  const auto it = FindSet(m.mesh.node_sets, name);
  if (it == m.mesh.node_sets.end()) {
    std::string names;
    for (const auto& [n, nodes] : m.mesh.node_sets) names += (names.empty() ? "" : ", ") + n;
    throw InputError(where + ": node set '" + name + "' is not in the mesh " + m.mesh_file + " (its sets: " +
                     (names.empty() ? "(none)" : names) + ")");
  }
  return it->second;
}

BodyModel LoadBodyModel(const std::string& path, const std::vector<TomlOverride>& overrides) {
  TomlTable root = TomlTable::ParseFile(path, overrides);
  return ParseBodyModel(root);
}

namespace {

// The inline frame mesh: a [mesh] line or node and element rows.
void ParseFrameMesh(TomlTable& mesh, BodyModel& m) {
  Mesh& g = m.mesh;
  std::map<std::int64_t, int> index_of;
  std::vector<Eigen::Vector3d> xyz;
  auto add_node = [&](std::int64_t id, double x, double y, double z, const std::string& where) {
    if (index_of.count(id)) throw InputError(where + ": mesh: node " + std::to_string(id) + " defined twice");
    if (m.planar() && z != 0.0) {
      throw InputError(where + ": mesh: node " + std::to_string(id) + " has z != 0 in a planar_frame model");
    }
    index_of[id] = g.n_nodes();
    g.node_ids.push_back(id);
    xyz.emplace_back(x, y, z);
  };
  auto frame = [](std::int64_t id, int a, int b) {
    Element e;
    e.id = id;
    e.type = ElementType::kFrame2;
    e.nodes = {a, b};
    return e;
  };
  if (mesh.Has("line")) {
    // A straight line of equal elements: nodes 1..n+1, elements 1..n.
    TomlTable line = mesh.GetTable("line");
    const auto from = line.GetDoubles("from_m", 3);
    const auto to = line.GetDoubles("to_m", 3);
    const long n = line.GetInt("elements");
    if (n < 1) line.Fail("elements", "need at least 1 element");
    line.RejectUnknownKeys();
    for (long k = 0; k <= n; ++k) {
      const double s = static_cast<double>(k) / static_cast<double>(n);
      add_node(k + 1, from[0] + s * (to[0] - from[0]), from[1] + s * (to[1] - from[1]),
               from[2] + s * (to[2] - from[2]), line.Where());
    }
    for (long k = 0; k < n; ++k) g.elements.push_back(frame(k + 1, static_cast<int>(k), static_cast<int>(k + 1)));
  } else {
    const std::string nodes_where = mesh.Where("nodes");
    for (const auto& row : mesh.GetRows("nodes", 4)) {
      add_node(IdOf(row[0], nodes_where, "mesh.nodes: node id"), row[1], row[2], row[3], nodes_where);
    }
    const std::string el_where = mesh.Where("elements");
    std::map<std::int64_t, int> element_ids;
    for (const auto& row : mesh.GetRows("elements", 3)) {
      const auto id = IdOf(row[0], el_where, "mesh.elements: element id");
      if (element_ids.count(id)) throw InputError(el_where + ": mesh.elements: element " + std::to_string(id) + " defined twice");
      element_ids[id] = 1;
      int ends[2] = {0, 0};
      for (int k = 1; k <= 2; ++k) {
        const auto node = IdOf(row[static_cast<size_t>(k)], el_where, "mesh.elements: element " + std::to_string(id) + ": node id");
        if (!index_of.count(node)) {
          throw InputError(el_where + ": mesh.elements: element " + std::to_string(id) + " references node " +
                           std::to_string(node) + ", which is not defined in mesh.nodes");
        }
        ends[k - 1] = index_of[node];
      }
      g.elements.push_back(frame(id, ends[0], ends[1]));
    }
  }
  g.node_xyz_m.resize(static_cast<long>(xyz.size()), 3);
  for (size_t k = 0; k < xyz.size(); ++k) g.node_xyz_m.row(static_cast<long>(k)) = xyz[k].transpose();
  const bool has_y_hint = mesh.Has("y_hint");
  const std::string y_hint_where = has_y_hint ? mesh.Where("y_hint") : "";
  if (has_y_hint) {
    const auto v = mesh.GetDoubles("y_hint", 3);
    const Eigen::Vector3d y(v[0], v[1], v[2]);
    if (!(y.norm() > 0)) mesh.Fail("y_hint", "is zero: it must be a vector in the local x-y plane (omit it for the default axes)");
    for (auto& e : g.elements) e.y_hint = y;
  }
  mesh.RejectUnknownKeys();
  if (g.elements.empty()) throw InputError(mesh.Where() + ": mesh: no elements");
  const double scale = std::max(1.0, g.node_xyz_m.cwiseAbs().maxCoeff());
  double longest = 0;
  for (int e = 0; e < g.n_elements(); ++e) longest = std::max(longest, m.ElementLength(e));
  for (int e = 0; e < g.n_elements(); ++e) {
    const double L = m.ElementLength(e);
    const Element& el = g.elements[static_cast<size_t>(e)];
    const std::string ends = "nodes " + std::to_string(g.node_ids[static_cast<size_t>(el.nodes[0])]) + " and " +
                             std::to_string(g.node_ids[static_cast<size_t>(el.nodes[1])]);
    if (!(L > 1e-12 * scale)) {
      throw InputError(mesh.Where() + ": mesh: element " + std::to_string(el.id) + " has zero length (" + ends + " coincide)");
    }
    if (!(L >= kMinLengthRatio * longest)) {
      throw InputError(mesh.Where() + ": mesh: element " + std::to_string(el.id) + " (" + ends + ") is " + FormatNumber(L) +
                       " m long, " + FormatNumber(L / longest, "%.3g") + " times the longest element (" + FormatNumber(longest) +
                       " m): below " + FormatNumber(kMinLengthRatio) +
                       " of it the stiffness cannot be factorised accurately (merge the two nodes, or grade the mesh)");
    }
    if (has_y_hint) {
      const Eigen::Vector3d ex = (g.node_xyz_m.row(el.nodes[1]) - g.node_xyz_m.row(el.nodes[0])).transpose() / L;
      const Eigen::Vector3d y = el.y_hint / el.y_hint.norm();
      if (!((y - y.dot(ex) * ex).norm() > 1e-6)) {
        throw InputError(y_hint_where + ": mesh.y_hint: (" + FormatNumber(el.y_hint.x()) + ", " + FormatNumber(el.y_hint.y()) +
                         ", " + FormatNumber(el.y_hint.z()) + ") is parallel to element " + std::to_string(el.id) + " (" + ends +
                         "): it must point across the element, into its local x-y plane");
      }
    }
  }
}

// The mass of the body's elements (without point masses), kg.
double ElementMass(const BodyModel& m) {
  double mass = 0;
  for (int e = 0; e < m.mesh.n_elements(); ++e) {
    const Element& el = m.mesh.elements[static_cast<size_t>(e)];
    const double rho = m.MaterialOf(e).rho_kg_m3;
    if (IsSolid(el.type)) {
      Eigen::MatrixXd xyz(static_cast<long>(el.nodes.size()), 3);
      for (size_t k = 0; k < el.nodes.size(); ++k) xyz.row(static_cast<long>(k)) = m.mesh.node_xyz_m.row(el.nodes[k]);
      mass += rho * SolidVolume(ShapeOf(el.type), xyz);
    } else {
      mass += rho * m.SectionOf(e).A_m2 * m.ElementLength(e);
    }
  }
  return mass;
}

// The point of a `node` key: a mesh node or (solids) an interface id.
int PointOf(const BodyModel& m, TomlTable& t, const std::string& key) {
  const long id = t.GetInt(key);
  const int p = m.PointIndex(id);
  if (p < 0) t.Fail(key, "node " + std::to_string(id) + " is not a node of [mesh]" + (m.solid() ? " nor an interface id" : ""));
  return p;
}

// A support: `node` (a node or interface) or, on solids, `set` (every node of a node set).
std::vector<Support> ParseSupport(const BodyModel& m, TomlTable& st) {
  std::vector<int> points;
  if (m.solid() && st.Has("set")) {
    if (st.Has("node")) st.Fail("set", "give either node or set, not both");
    points = NodeSet(m, st.GetString("set"), st.Where("set"));
  } else {
    points.push_back(PointOf(m, st, "node"));
  }
  std::vector<Support> out;
  const auto names = st.GetStrings("dofs");
  for (int p : points) {
    Support s;
    s.node = p;
    const DofLayout layout = m.PointLayout(p);
    for (const auto& name : names) {
      int found = -1;
      for (int d = 0; d < DofsPerNode(layout); ++d) {
        if (name == DofName(layout, d)) found = d;
      }
      if (found < 0) {
        st.Fail("dofs", "'" + name + "' is not a dof of " +
                            (p >= m.n_nodes() ? std::string("an interface node") : "a node of a " + std::string(LayoutName(m.layout)) + " model") +
                            " (expected " + DofNames(layout) + ")");
      }
      s.dofs.push_back(found);
    }
    out.push_back(s);
  }
  st.RejectUnknownKeys();
  return out;
}

}  // namespace

BodyModel ParseBodyModel(TomlTable& root) {
  BodyModel m;
  m.file = root.file();
  {
    TomlTable body = root.GetTable("body");
    m.name = body.GetString("name");
    const std::string kind = body.GetChoice("kind", {"planar_frame", "spatial_frame", "solid"});
    m.layout = kind == "planar_frame" ? DofLayout::kPlanarFrame : kind == "solid" ? DofLayout::kSolid : DofLayout::kSpatialFrame;
    m.mass_kind = body.GetChoice("mass", {"lumped", "consistent"}, "lumped") == "lumped" ? MassKind::kLumped
                                                                                         : MassKind::kConsistent;
    body.RejectUnknownKeys();
  }
  {
    TomlTable mat = root.GetTable("material");
    Material material;
    material.E_Pa = mat.GetPositive("E_Pa");
    RequireRange(mat, "E_Pa", material.E_Pa, kMinE_Pa, kMaxE_Pa, "Pa",
                 "rubber is about 1e6, steel 2.1e11; up to 1e18 a stiffer value stands for a rigid body");
    material.nu = mat.GetDouble("nu", 0.3);
    if (!(material.nu > -1.0 && material.nu < 0.5)) mat.Fail("nu", "Poisson ratio must lie in (-1, 0.5)");
    material.G_Pa = material.E_Pa / (2.0 * (1.0 + material.nu));
    material.rho_kg_m3 = mat.GetPositive("rho_kg_m3");
    RequireRange(mat, "rho_kg_m3", material.rho_kg_m3, kMinRho_kg_m3, kMaxRho_kg_m3, "kg/m^3",
                 "aerogels are about 1, steel 7850, osmium 22600");
    mat.RejectUnknownKeys();
    m.materials.push_back(material);
  }
  if (m.solid()) {
    if (root.Has("section")) root.Fail("section", "a solid body has no [section]: its elements are 3D");
    TomlTable mesh = root.GetTable("mesh");
    ReadSolidMesh(mesh, m);
    ParseInterfaces(root, m);
  } else {
    TomlTable sec = root.GetTable("section");
    m.sections.push_back(ParseSection(sec));
    TomlTable mesh = root.GetTable("mesh");
    ParseFrameMesh(mesh, m);
  }
  double element_mass = -1;  // computed at the first point mass
  for (auto& pm : root.GetTableArray("point_masses")) {
    PointMass p;
    p.node = PointOf(m, pm, "node");
    p.mass_kg = pm.GetPositive("mass_kg");
    if (element_mass < 0) element_mass = ElementMass(m);
    if (!(p.mass_kg <= kMaxPointMassRatio * element_mass)) {
      pm.Fail("mass_kg", FormatNumber(p.mass_kg) + " kg is more than " + FormatNumber(kMaxPointMassRatio) +
                             " times the mass of the body's elements (" + FormatNumber(element_mass) +
                             " kg): the modes would lose their precision (accepted: up to " +
                             FormatNumber(kMaxPointMassRatio * element_mass) + " kg)");
    }
    pm.RejectUnknownKeys();
    if (p.node < m.n_nodes()) {
      m.point_masses.push_back(p);
    } else {
      // On an interface node (a bearing in a bore): shared by the nodes of its set in proportion
      // to their weights (docs/solid-elements.md; its rotary inertia is left out).
      const Interface& it = m.interfaces[static_cast<size_t>(p.node - m.n_nodes())];
      double total = 0;
      for (double w : it.weights) total += w;
      for (size_t k = 0; k < it.nodes.size(); ++k) m.point_masses.push_back({it.nodes[k], p.mass_kg * it.weights[k] / total});
    }
  }
  for (auto& st : root.GetTableArray("supports")) {
    for (const auto& s : ParseSupport(m, st)) m.supports.push_back(s);
  }
  if (root.Has("modes")) {
    TomlTable modes = root.GetTable("modes");
    m.n_modes = static_cast<int>(modes.GetInt("count"));
    if (m.n_modes < 1) modes.Fail("count", "need at least 1 mode");
    m.free_modes = modes.GetBool("free", false);
    if (m.free_modes && !m.supports.empty()) {
      modes.Fail("free", "free-free modes and [[supports]] exclude each other (the supports define the modes' frame)");
    }
    modes.RejectUnknownKeys();
  }
  if (root.Has("influence")) {
    TomlTable inf = root.GetTable("influence");
    InfluenceSpec& spec = m.influence;
    spec.given = true;
    spec.case_set = ParseCaseSet(inf.GetChoice("case_set", {"fixed", "planar", "general"}));
    if (spec.case_set == CaseSet::kGeneral && m.planar()) inf.Fail("case_set", "'general' needs kind = 'spatial_frame'");
    spec.gravity = inf.GetBool("gravity", false);
    if (inf.Has("load_nodes")) {
      for (long id : inf.GetInts("load_nodes")) {
        if (m.PointIndex(id) < 0) {
          inf.Fail("load_nodes", "node " + std::to_string(id) + " is not a node of [mesh]" + (m.solid() ? " nor an interface id" : ""));
        }
        spec.load_nodes.push_back(id);
      }
    }
    spec.moments = inf.GetBool("moments", false);
    if (m.solid()) spec.calculix_extrapolation = inf.GetChoice("extrapolation", {"exact", "calculix"}, "exact") == "calculix";
    for (auto& st : inf.GetTableArray("supports")) {
      for (const auto& s : ParseSupport(m, st)) spec.static_supports.push_back(s);
    }
    inf.RejectUnknownKeys();
  }
  root.RejectUnknownKeys();
  return m;
}

std::string ModelHash(const BodyModel& m) {
  std::ostringstream out;
  out.precision(17);
  const Material& mat = m.materials.front();
  const Mesh& g = m.mesh;
  auto write_nodes = [&] {
    for (int k = 0; k < g.n_nodes(); ++k) {
      out << g.node_ids[static_cast<size_t>(k)] << ':' << g.node_xyz_m(k, 0) << ',' << g.node_xyz_m(k, 1) << ','
          << g.node_xyz_m(k, 2) << ';';
    }
  };
  auto write_masses_and_supports = [&] {
    for (const auto& p : m.point_masses) out << 'p' << p.node << ':' << p.mass_kg << ';';
    for (const auto& s : m.supports) {
      out << 's' << s.node << ':';
      for (int d : s.dofs) out << d << ',';
    }
  };
  if (m.solid()) {
    out << m.name << "|solid|" << MassKindName(m.mass_kind) << '|' << mat.E_Pa << ',' << mat.nu << ',' << mat.rho_kg_m3 << '|';
    write_nodes();
    for (const auto& e : g.elements) {
      out << e.id << ':' << ElementTypeName(e.type);
      for (int n : e.nodes) out << ',' << n;
      out << ';';
    }
    write_masses_and_supports();
    for (const auto& it : m.interfaces) {
      out << 'i' << it.name << ':' << it.id << ':' << it.xyz_m.transpose() << ':' << CouplingName(it.coupling);
      for (int n : it.nodes) out << ',' << n;
      out << ';';
    }
  } else {
    // The text hashed is the one of the first version (one material, one section, 2-node frames),
    // so that the hash of an unchanged model file stays the same across versions.
    const Section& sec = m.sections.front();
    out << m.name << '|' << m.planar() << '|' << MassKindName(m.mass_kind) << '|' << mat.E_Pa << ',' << mat.G_Pa << ','
        << mat.rho_kg_m3 << '|' << sec.A_m2 << ',' << sec.Iy_m4 << ',' << sec.Iz_m4 << ',' << sec.J_m4 << ','
        << sec.y_extreme_m << ',' << sec.z_extreme_m << '|';
    write_nodes();
    for (const auto& e : g.elements) out << e.id << ':' << e.nodes[0] << '-' << e.nodes[1] << ':' << e.y_hint.transpose() << ';';
    write_masses_and_supports();
  }
  if (m.free_modes) out << "|free";
  const std::string text = out.str();
  return HashBytes(text.data(), text.size());
}

}  // namespace flexstress::fem
