// Solid meshes into body models, with the checks a user needs before any matrix is built.
#include "fem/solid_mesh.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <set>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "common/error.h"
#include "fem/mesh_file.h"
#include "fem/solid_element.h"
#include "fem/solid_shape.h"

namespace flexstress::fem {
namespace {

std::string IdList(const std::vector<std::int64_t>& ids, size_t most = 5) {
  std::string s;
  for (size_t k = 0; k < ids.size() && k < most; ++k) s += (k ? ", " : "") + std::to_string(ids[k]);
  if (ids.size() > most) s += ", ...";
  return s;
}

ElementType TypeOf(const MeshFileElement& e) {
  switch (e.shape) {
    case SolidShape::kTet4: return ElementType::kTet4;
    case SolidShape::kTet10: return ElementType::kTet10;
    case SolidShape::kHex8: return ElementType::kHex8;
    case SolidShape::kHex20: return ElementType::kHex20;
    case SolidShape::kHex20R: return ElementType::kHex20R;
  }
  return ElementType::kTet4;
}

// The weights of a distributing coupling: each set node's share of the surface the set covers,
// from the faces of elements whose nodes all lie in the set, HRZ-lumped (the diagonal of the face's
// consistent area matrix scaled to its area, so that quadratic faces give positive weights). Equal
// weights when the set covers no face (a set of scattered nodes).
std::vector<double> SurfaceWeights(const BodyModel& m, const std::vector<int>& nodes) {
  std::map<int, size_t> position;
  for (size_t k = 0; k < nodes.size(); ++k) position[nodes[k]] = k;
  std::vector<double> w(nodes.size(), 0.0);
  bool any = false;
  Eigen::VectorXd N;
  Eigen::MatrixXd dN;
  for (const auto& e : m.mesh.elements) {
    if (!IsSolid(e.type)) continue;
    for (const auto& face : ElementFaces(ShapeOf(e.type))) {
      bool covered = true;
      for (int local : face) covered = covered && position.count(e.nodes[static_cast<size_t>(local)]);
      if (!covered) continue;
      const int nf = static_cast<int>(face.size());
      Eigen::MatrixXd x(nf, 3);
      for (int a = 0; a < nf; ++a) x.row(a) = m.mesh.node_xyz_m.row(e.nodes[static_cast<size_t>(face[static_cast<size_t>(a)])]);
      Eigen::VectorXd diag = Eigen::VectorXd::Zero(nf);
      double area = 0;
      for (const auto& [rs, wg] : FaceRule(nf)) {
        EvaluateFaceShape(nf, rs, N, dN);
        const Eigen::Vector3d tr = x.transpose() * dN.col(0), ts = x.transpose() * dN.col(1);
        const double dA = wg * tr.cross(ts).norm();
        area += dA;
        diag += dA * N.cwiseAbs2();
      }
      for (int a = 0; a < nf; ++a) {
        w[position[e.nodes[static_cast<size_t>(face[static_cast<size_t>(a)])]]] += diag[a] * area / diag.sum();
      }
      any = true;
    }
  }
  if (!any) std::fill(w.begin(), w.end(), 1.0);
  return w;
}

int Find(std::vector<int>& parent, int a) {
  while (parent[static_cast<size_t>(a)] != a) a = parent[static_cast<size_t>(a)] = parent[static_cast<size_t>(parent[static_cast<size_t>(a)])];
  return a;
}

}  // namespace

void ReadSolidMesh(TomlTable& t, BodyModel& m) {
  const std::string path = t.GetPath("file");
  const std::string selection = t.GetString("elements", "");
  t.RejectUnknownKeys();
  const MeshFile f = ReadMeshFile(path);
  m.mesh_file = path;
  Mesh& g = m.mesh;
  std::map<std::int64_t, int> index_of;
  for (size_t k = 0; k < f.node_ids.size(); ++k) {
    if (!index_of.emplace(f.node_ids[k], static_cast<int>(k)).second) {
      throw InputError(path + ": node " + std::to_string(f.node_ids[k]) + " is defined twice");
    }
  }
  std::set<std::int64_t> chosen;
  if (!selection.empty()) {
    const auto it = FindSet(f.element_sets, selection);
    if (it == f.element_sets.end()) {
      t.Fail("elements", "element set '" + selection + "' is not in " + path + " (its element sets: " + SetNames(f.element_sets) + ")");
    }
    chosen.insert(it->second.begin(), it->second.end());
  }
  g.node_ids = f.node_ids;
  g.node_xyz_m = f.node_xyz_m;
  std::vector<bool> used(f.node_ids.size(), false);
  std::set<std::int64_t> element_ids;
  for (const auto& fe : f.elements) {
    if (!selection.empty() && !chosen.count(fe.id)) continue;
    if (!element_ids.insert(fe.id).second) {
      throw InputError(AtLocation(path, fe.line, "element " + std::to_string(fe.id) + " is defined twice"));
    }
    Element e;
    e.id = fe.id;
    e.type = TypeOf(fe);
    for (auto id : fe.node_ids) {
      const auto it = index_of.find(id);
      if (it == index_of.end()) {
        throw InputError(AtLocation(path, fe.line, "element " + std::to_string(fe.id) + " references node " +
                                                       std::to_string(id) + ", which is not defined"));
      }
      e.nodes.push_back(it->second);
      used[static_cast<size_t>(it->second)] = true;
    }
    Eigen::MatrixXd xyz(static_cast<long>(e.nodes.size()), 3);
    for (size_t k = 0; k < e.nodes.size(); ++k) xyz.row(static_cast<long>(k)) = g.node_xyz_m.row(e.nodes[k]);
    const double size = (xyz.colwise().maxCoeff() - xyz.colwise().minCoeff()).norm();
    const double det = MinJacobianDeterminant(fe.shape, xyz);
    if (!(det > 1e-10 * size * size * size)) {
      throw InputError(AtLocation(path, fe.line, "element " + std::to_string(fe.id) + " (" + SolidShapeName(fe.shape) +
                                                     ") is inverted or degenerate: det(dx/dxi) = " + std::to_string(det) +
                                                     " <= 0 at a node or integration point (check its node order)"));
    }
    g.elements.push_back(e);
  }
  if (g.elements.empty()) {
    throw InputError(path + ": the mesh has no 3D elements" + (selection.empty() ? "" : " in set '" + selection + "'") +
                     " (a solid body takes tet4, tet10, hex8, hex20 and hex20r elements)");
  }
  std::vector<std::int64_t> unused;
  for (size_t k = 0; k < used.size(); ++k) {
    if (!used[k]) unused.push_back(f.node_ids[k]);
  }
  if (!unused.empty() && selection.empty()) {
    throw InputError(path + ": " + std::to_string(unused.size()) + " node(s) belong to no element of the body (" +
                     IdList(unused) + "): remove them, mesh their region, or choose the body's elements with "
                     "[mesh] elements = \"SET\"");
  }
  if (!unused.empty()) {
    // A chosen part of the mesh: keep its nodes only, renumbered, and the sets' nodes among them.
    std::vector<int> renumber(used.size(), -1);
    std::vector<std::int64_t> ids;
    for (size_t k = 0; k < used.size(); ++k) {
      if (used[k]) {
        renumber[k] = static_cast<int>(ids.size());
        ids.push_back(f.node_ids[k]);
      }
    }
    Eigen::MatrixXd xyz(static_cast<long>(ids.size()), 3);
    for (size_t k = 0; k < used.size(); ++k) {
      if (used[k]) xyz.row(renumber[k]) = f.node_xyz_m.row(static_cast<long>(k));
    }
    g.node_ids = ids;
    g.node_xyz_m = xyz;
    for (auto& e : g.elements) {
      for (int& n : e.nodes) n = renumber[static_cast<size_t>(n)];
    }
    for (auto& [id, k] : index_of) k = renumber[static_cast<size_t>(k)];
  }
  // Connected components through shared nodes.
  std::vector<int> parent(static_cast<size_t>(g.n_nodes()));
  std::iota(parent.begin(), parent.end(), 0);
  for (const auto& e : g.elements) {
    for (size_t k = 1; k < e.nodes.size(); ++k) parent[static_cast<size_t>(Find(parent, e.nodes[k]))] = Find(parent, e.nodes[0]);
  }
  std::map<int, std::int64_t> components;
  for (int p = 0; p < g.n_nodes(); ++p) components.emplace(Find(parent, p), g.node_ids[static_cast<size_t>(p)]);
  if (components.size() > 1) {
    std::vector<std::int64_t> examples;
    for (const auto& [root, id] : components) examples.push_back(id);
    throw InputError(path + ": the mesh is not connected: " + std::to_string(components.size()) +
                     " separate parts (one node of each: " + IdList(examples, 8) + "); a body is one connected part");
  }
  for (const auto& [name, ids] : f.node_sets) {
    std::vector<int> nodes;
    for (auto id : ids) {
      const auto it = index_of.find(id);
      if (it == index_of.end()) throw InputError(path + ": node set '" + name + "' holds node " + std::to_string(id) + ", which is not defined");
      if (it->second >= 0) nodes.push_back(it->second);  // (nodes outside a chosen part are not the body's)
    }
    if (!nodes.empty()) g.node_sets[name] = nodes;
  }
  if (g.node_sets.empty()) {
    throw InputError(path + ": the mesh has no node sets: interfaces and supports are named sets (Gmsh physical "
                            "groups, *NSET or *ELSET in an .inp file)");
  }
}

void ParseInterfaces(TomlTable& root, BodyModel& m) {
  std::map<int, std::string> owner;  // node -> the interface whose set holds it
  for (auto& t : root.GetTableArray("interfaces")) {
    Interface it;
    it.name = t.GetString("name");
    it.id = t.GetInt("id");
    for (const auto& other : m.interfaces) {
      if (other.name == it.name) t.Fail("name", "interface '" + it.name + "' is defined twice");
      if (other.id == it.id) t.Fail("id", "id " + std::to_string(it.id) + " is also interface '" + other.name + "'");
    }
    if (m.mesh.NodeIndex(it.id) >= 0) {
      t.Fail("id", "id " + std::to_string(it.id) + " is a node of the mesh; an interface node needs an id of its own");
    }
    it.set = t.GetString("set");
    it.nodes = NodeSet(m, it.set, t.Where("set"));
    it.coupling = t.GetChoice("coupling", {"distributing", "rigid"}, "distributing") == "rigid" ? Coupling::kRigid
                                                                                              : Coupling::kDistributing;
    if (it.nodes.size() < 3) {
      t.Fail("set", "set '" + it.set + "' has " + std::to_string(it.nodes.size()) +
                        " node(s); an interface needs at least 3 (not on one line) to carry moments");
    }
    it.weights = it.coupling == Coupling::kDistributing ? SurfaceWeights(m, it.nodes) : std::vector<double>(it.nodes.size(), 1.0);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double total = 0;
    for (size_t k = 0; k < it.nodes.size(); ++k) {
      centroid += it.weights[k] * m.mesh.node_xyz_m.row(it.nodes[k]).transpose();
      total += it.weights[k];
    }
    centroid /= total;
    Eigen::Matrix3d spread = Eigen::Matrix3d::Zero();
    for (size_t k = 0; k < it.nodes.size(); ++k) {
      const Eigen::Vector3d r = m.mesh.node_xyz_m.row(it.nodes[k]).transpose() - centroid;
      spread += it.weights[k] * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
    }
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(spread).eigenvalues();
    if (!(ev[0] > 1e-10 * ev[2])) t.Fail("set", "the nodes of set '" + it.set + "' lie on one line: an interface cannot carry a moment about it");
    if (t.Has("at_m")) {
      const auto v = t.GetDoubles("at_m", 3);
      it.xyz_m = Eigen::Vector3d(v[0], v[1], v[2]);
    } else {
      it.xyz_m = centroid;
    }
    for (int p : it.nodes) {
      const auto o = owner.find(p);
      if (o != owner.end()) {
        t.Fail("set", "node " + std::to_string(m.mesh.node_ids[static_cast<size_t>(p)]) + " is in the sets of interfaces '" +
                          o->second + "' and '" + it.name + "'; the sets of two interfaces must not share nodes");
      }
      owner[p] = it.name;
    }
    t.RejectUnknownKeys();
    m.interfaces.push_back(it);
  }
}

}  // namespace flexstress::fem
