// Body-model TOML parsing with strict checks.
#include "fea/beam_model.h"

#include <cmath>
#include <map>
#include <sstream>

#include "common/error.h"
#include "common/provenance.h"
#include "common/toml_table.h"

namespace flexstress::fea {
namespace {

const char* const kPlanarDofs[3] = {"ux", "uy", "rz"};
const char* const kSpatialDofs[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};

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

}  // namespace

const char* DofName(bool planar, int d) { return planar ? kPlanarDofs[d] : kSpatialDofs[d]; }

double BeamModel::ElementLength(int e) const {
  const auto& el = elements[static_cast<size_t>(e)];
  return (node_xyz_m.row(el.node_b) - node_xyz_m.row(el.node_a)).norm();
}

int BeamModel::NodeIndex(std::int64_t id) const {
  for (size_t k = 0; k < node_ids.size(); ++k) {
    if (node_ids[k] == id) return static_cast<int>(k);
  }
  return -1;
}

BeamModel LoadBeamModel(const std::string& path) {
  TomlTable root = TomlTable::ParseFile(path);
  return ParseBeamModel(root);
}

BeamModel ParseBeamModel(TomlTable& root) {
  BeamModel m;
  m.file = root.file();
  {
    TomlTable body = root.GetTable("body");
    m.name = body.GetString("name");
    m.planar = body.GetChoice("kind", {"planar_frame", "spatial_frame"}) == "planar_frame";
    m.mass_kind = body.GetChoice("mass", {"lumped", "consistent"}, "lumped");
    body.RejectUnknownKeys();
  }
  {
    TomlTable mat = root.GetTable("material");
    m.material.E_Pa = mat.GetPositive("E_Pa");
    const double nu = mat.GetDouble("nu", 0.3);
    if (!(nu > -1.0 && nu < 0.5)) mat.Fail("nu", "Poisson ratio must lie in (-1, 0.5)");
    m.material.G_Pa = m.material.E_Pa / (2.0 * (1.0 + nu));
    m.material.rho_kg_m3 = mat.GetPositive("rho_kg_m3");
    mat.RejectUnknownKeys();
  }
  {
    TomlTable sec = root.GetTable("section");
    m.section = ParseSection(sec);
  }
  TomlTable mesh = root.GetTable("mesh");
  std::map<std::int64_t, int> index_of;
  auto add_node = [&](std::int64_t id, double x, double y, double z, int line) {
    if (index_of.count(id)) throw InputError(AtLocation(m.file, line, "mesh: node " + std::to_string(id) + " defined twice"));
    if (m.planar && z != 0.0) {
      throw InputError(AtLocation(m.file, line, "mesh: node " + std::to_string(id) +
                                                    " has z != 0 in a planar_frame model"));
    }
    index_of[id] = static_cast<int>(m.node_ids.size());
    m.node_ids.push_back(id);
    m.node_xyz_m.conservativeResize(static_cast<long>(m.node_ids.size()), 3);
    m.node_xyz_m.row(m.node_xyz_m.rows() - 1) << x, y, z;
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
               from[2] + s * (to[2] - from[2]), line.LineOf());
    }
    for (long k = 0; k < n; ++k) m.elements.push_back({k + 1, static_cast<int>(k), static_cast<int>(k + 1), {0, 0, 0}});
  } else {
    const int nodes_line = mesh.LineOf("nodes");
    for (const auto& row : mesh.GetRows("nodes", 4)) {
      add_node(static_cast<std::int64_t>(row[0]), row[1], row[2], row[3], nodes_line);
    }
    const int el_line = mesh.LineOf("elements");
    for (const auto& row : mesh.GetRows("elements", 3)) {
      Element e;
      e.id = static_cast<std::int64_t>(row[0]);
      for (int k = 1; k <= 2; ++k) {
        const auto id = static_cast<std::int64_t>(row[static_cast<size_t>(k)]);
        if (!index_of.count(id)) {
          throw InputError(AtLocation(m.file, el_line, "mesh.elements: element " + std::to_string(e.id) +
                                                           " references node " + std::to_string(id) +
                                                           ", which is not defined in mesh.nodes"));
        }
        (k == 1 ? e.node_a : e.node_b) = index_of[id];
      }
      m.elements.push_back(e);
    }
  }
  if (mesh.Has("y_hint")) {
    const auto v = mesh.GetDoubles("y_hint", 3);
    for (auto& e : m.elements) e.y_hint = {v[0], v[1], v[2]};
  }
  mesh.RejectUnknownKeys();
  if (m.elements.empty()) throw InputError(AtLocation(m.file, mesh.LineOf(), "mesh: no elements"));
  for (size_t e = 0; e < m.elements.size(); ++e) {
    const double L = m.ElementLength(static_cast<int>(e));
    const double scale = std::max(1.0, m.node_xyz_m.cwiseAbs().maxCoeff());
    if (!(L > 1e-12 * scale)) {
      throw InputError(AtLocation(m.file, mesh.LineOf(), "mesh: element " + std::to_string(m.elements[e].id) +
                                                             " has zero length (nodes " +
                                                             std::to_string(m.node_ids[m.elements[e].node_a]) + " and " +
                                                             std::to_string(m.node_ids[m.elements[e].node_b]) +
                                                             " coincide)"));
    }
  }
  auto node_of = [&](TomlTable& t, const std::string& key) {
    const long id = t.GetInt(key);
    if (!index_of.count(id)) t.Fail(key, "node " + std::to_string(id) + " is not defined in [mesh]");
    return index_of[id];
  };
  for (auto& pm : root.GetTableArray("point_masses")) {
    PointMass p;
    p.node = node_of(pm, "node");
    p.mass_kg = pm.GetPositive("mass_kg");
    pm.RejectUnknownKeys();
    m.point_masses.push_back(p);
  }
  auto parse_support = [&](TomlTable& st) {
    Support s;
    s.node = node_of(st, "node");
    for (const auto& name : st.GetStrings("dofs")) {
      int found = -1;
      for (int d = 0; d < m.dofs_per_node(); ++d) {
        if (name == DofName(m.planar, d)) found = d;
      }
      if (found < 0) {
        st.Fail("dofs", "'" + name + "' is not a dof of a " + std::string(m.planar ? "planar" : "spatial") +
                            " frame (expected " + (m.planar ? "ux, uy, rz" : "ux, uy, uz, rx, ry, rz") + ")");
      }
      s.dofs.push_back(found);
    }
    st.RejectUnknownKeys();
    return s;
  };
  for (auto& st : root.GetTableArray("supports")) m.supports.push_back(parse_support(st));
  if (root.Has("modes")) {
    TomlTable modes = root.GetTable("modes");
    m.n_modes = static_cast<int>(modes.GetInt("count"));
    if (m.n_modes < 1) modes.Fail("count", "need at least 1 mode");
    modes.RejectUnknownKeys();
  }
  if (root.Has("influence")) {
    TomlTable inf = root.GetTable("influence");
    m.case_set = inf.GetChoice("case_set", {"fixed", "planar", "general"});
    if (m.case_set == "general" && m.planar) inf.Fail("case_set", "'general' needs kind = 'spatial_frame'");
    m.gravity = inf.GetBool("gravity", false);
    if (inf.Has("load_nodes")) {
      for (long id : inf.GetInts("load_nodes")) {
        if (!index_of.count(id)) inf.Fail("load_nodes", "node " + std::to_string(id) + " is not defined in [mesh]");
        m.load_nodes.push_back(id);
      }
    }
    m.moments = inf.GetBool("moments", false);
    for (auto& st : inf.GetTableArray("supports")) m.static_supports.push_back(parse_support(st));
    inf.RejectUnknownKeys();
  }
  root.RejectUnknownKeys();
  return m;
}

std::string ModelHash(const BeamModel& m) {
  std::ostringstream out;
  out.precision(17);
  out << m.name << '|' << m.planar << '|' << m.mass_kind << '|' << m.material.E_Pa << ',' << m.material.G_Pa << ','
      << m.material.rho_kg_m3 << '|' << m.section.A_m2 << ',' << m.section.Iy_m4 << ',' << m.section.Iz_m4 << ','
      << m.section.J_m4 << ',' << m.section.y_extreme_m << ',' << m.section.z_extreme_m << '|';
  for (size_t k = 0; k < m.node_ids.size(); ++k) {
    out << m.node_ids[k] << ':' << m.node_xyz_m(static_cast<long>(k), 0) << ',' << m.node_xyz_m(static_cast<long>(k), 1)
        << ',' << m.node_xyz_m(static_cast<long>(k), 2) << ';';
  }
  for (const auto& e : m.elements) out << e.id << ':' << e.node_a << '-' << e.node_b << ':' << e.y_hint.transpose() << ';';
  for (const auto& p : m.point_masses) out << 'p' << p.node << ':' << p.mass_kg << ';';
  for (const auto& s : m.supports) {
    out << 's' << s.node << ':';
    for (int d : s.dofs) out << d << ',';
  }
  const std::string text = out.str();
  return HashBytes(text.data(), text.size());
}

}  // namespace flexstress::fea
