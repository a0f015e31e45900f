// The body model (schema of the body-model TOML in docs/input-formats.md): a mesh of nodes and
// elements (frames given inline, solids read from a Gmsh or Abaqus mesh file), tables of
// materials and sections that the elements index, interface nodes coupled to node sets of a
// solid, point masses, supports, the number of modes and the influence case specification.
// Parsed once, then immutable. fea computes modes and influence coefficients from it; sim builds
// nodal-beam bodies from it.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/dof_layout.h"
#include "common/load_case.h"
#include "common/modes_file.h"
#include "common/toml_table.h"
#include "fem/solid_shape.h"

namespace flexstress::fem {

struct Material {
  double E_Pa = 0;
  double G_Pa = 0;
  double nu = 0.3;
  double rho_kg_m3 = 0;
};

struct Section {
  double A_m2 = 0;
  double Iy_m4 = 0;   ///< second moment about local y (bending in the local x-z plane)
  double Iz_m4 = 0;   ///< second moment about local z (bending in the local x-y plane)
  double J_m4 = 0;    ///< torsion constant
  double y_extreme_m = 0;  ///< distance of the extreme fibre from the centroid along local y
  double z_extreme_m = 0;  ///< ... along local z
  /// A general section without Iy_m4 or J_m4: Iy = Iz and J = Iy + Iz were assumed (harmless for
  /// planar models; a spatial nodal beam of such a model warns).
  bool out_of_plane_assumed = false;
};

/// Element types of the library (fem/element_kind.h gives their matrices).
enum class ElementType {
  kFrame2,  ///< 2-node Euler-Bernoulli frame, planar or spatial by the model's dof layout
  kTet4,    ///< 4-node tetrahedron (CalculiX C3D4)
  kTet10,   ///< 10-node tetrahedron (C3D10)
  kHex8,    ///< 8-node hexahedron, full integration (C3D8)
  kHex20,   ///< 20-node hexahedron, 3 x 3 x 3 points (C3D20)
  kHex20R,  ///< 20-node hexahedron, 2 x 2 x 2 points (C3D20R)
};
bool IsSolid(ElementType t);
/// Shape of a solid element type (kTet4 for frames, which have none).
SolidShape ShapeOf(ElementType t);
/// "frame2", "tet4", "tet10", "hex8", "hex20", "hex20r".
const char* ElementTypeName(ElementType t);

struct Element {
  std::int64_t id = 0;
  ElementType type = ElementType::kFrame2;
  std::vector<int> nodes;           ///< node indices (not ids), in the element's local order
  int material = 0;                 ///< index into BodyModel::materials
  int section = 0;                  ///< frames: index into BodyModel::sections (solids: unused)
  Eigen::Vector3d y_hint{0, 0, 0};  ///< frames: vector in the local x-y plane (zero: default)
};

struct Mesh {
  std::vector<std::int64_t> node_ids;
  Eigen::MatrixXd node_xyz_m;       ///< (n_nodes x 3), body frame
  std::vector<Element> elements;
  std::map<std::string, std::vector<int>> node_sets;  ///< solids: named node sets (node indices)

  int n_nodes() const { return static_cast<int>(node_ids.size()); }
  int n_elements() const { return static_cast<int>(elements.size()); }
  /// Index of a node or element id, or -1.
  int NodeIndex(std::int64_t id) const;
  int ElementIndex(std::int64_t id) const;
  std::vector<std::int64_t> ElementIds() const;
};

/// How an interface node is tied to its node set (docs/solid-elements.md).
enum class Coupling {
  kDistributing,  ///< RBE3-like: the node moves with the weighted mean of the set; its loads are
                  ///< distributed over the set without stiffening it
  kRigid,         ///< RBE2-like: the set moves rigidly with the node
};
const char* CouplingName(Coupling c);  ///< "distributing" or "rigid"

/// A node of a solid body where joints and loads attach: 6 dofs (ux, uy, uz, rx, ry, rz), tied to
/// a node set of the mesh. Its id is a node id of its own, distinct from the mesh's.
struct Interface {
  std::string name;
  std::int64_t id = 0;
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();  ///< body frame; default the set's centroid
  std::string set;
  std::vector<int> nodes;  ///< node indices of the set
  /// Distributing couplings: the weight of each set node, its share of the set's surface area (the
  /// HRZ-lumped area of the element faces the set covers), or 1 each when the set covers no face.
  std::vector<double> weights;
  Coupling coupling = Coupling::kDistributing;
};

struct PointMass {
  int node = 0;  ///< node index
  double mass_kg = 0;
};

/// Dofs held at a point: a mesh node (the model's layout) or an interface node (6 dofs).
struct Support {
  int node = 0;           ///< point index: a node index, or n_nodes + interface index
  std::vector<int> dofs;  ///< local dof indices at the point (its layout's order)
};

/// The [influence] table: which load cases fea solves.
struct InfluenceSpec {
  bool given = false;  ///< the model has an [influence] table
  CaseSet case_set = CaseSet::kPlanar;
  bool gravity = false;
  std::vector<std::int64_t> load_nodes;  ///< node or interface ids with force cases
  bool moments = false;
  /// Support of the static cases ([[influence.supports]]); empty: the modal supports. Any
  /// statically determinate support gives the same stress for a self-equilibrated load.
  std::vector<Support> static_supports;
  /// Solids: CalculiX's rounded extrapolation tables instead of the exact ones (`extrapolation`).
  bool calculix_extrapolation = false;
};

struct BodyModel {
  std::string file;
  std::string name;
  DofLayout layout = DofLayout::kPlanarFrame;
  MassKind mass_kind = MassKind::kLumped;
  Mesh mesh;
  std::vector<Material> materials;
  std::vector<Section> sections;
  std::vector<PointMass> point_masses;
  std::vector<Support> supports;
  std::vector<Interface> interfaces;  ///< solids
  std::string mesh_file;              ///< solids: the mesh file read
  int n_modes = 4;
  bool free_modes = false;  ///< [modes] free = true: free-free modes, the rigid-body modes removed
  InfluenceSpec influence;

  bool planar() const { return layout == DofLayout::kPlanarFrame; }
  bool solid() const { return layout == DofLayout::kSolid; }
  int dofs_per_node() const { return DofsPerNode(layout); }
  int n_nodes() const { return mesh.n_nodes(); }
  int n_interfaces() const { return static_cast<int>(interfaces.size()); }
  /// Mesh dofs (node-major, the model's layout), then 6 per interface node.
  int n_dofs() const { return n_nodes() * dofs_per_node() + 6 * n_interfaces(); }
  /// Point index of a node or interface id (interfaces after the n_nodes mesh nodes), or -1.
  int PointIndex(std::int64_t id) const;
  std::int64_t PointId(int point) const;
  /// The dof layout at a point (the model's, or spatial for an interface node).
  DofLayout PointLayout(int point) const;
  /// Global dof of local dof d at a point.
  int PointDof(int point, int d) const;
  const Material& MaterialOf(int e) const { return materials[static_cast<size_t>(mesh.elements[static_cast<size_t>(e)].material)]; }
  const Section& SectionOf(int e) const { return sections[static_cast<size_t>(mesh.elements[static_cast<size_t>(e)].section)]; }
  /// Distance between the element's end nodes.
  double ElementLength(int e) const;
};

/// Parses a body-model file, with `overrides` (--set) applied to its text first.
/// @throws InputError with file, line and key for every defect (missing file, syntax, unknown
/// key, E <= 0, zero-length element, undefined node, an override of a key the file cannot have).
BodyModel LoadBodyModel(const std::string& path, const std::vector<TomlOverride>& overrides = {});
BodyModel ParseBodyModel(TomlTable& root);

/// Node indices of a named node set of a solid model. @throws InputError naming `where` and the
/// sets the mesh has.
const std::vector<int>& NodeSet(const BodyModel& m, const std::string& name, const std::string& where);

/// Hash of everything in the model that the modes and influences depend on.
std::string ModelHash(const BodyModel& m);

}  // namespace flexstress::fem
