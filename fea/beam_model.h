// The body model of a beam-frame body (schema of the body-model TOML in docs/input-formats.md):
// nodes, Euler-Bernoulli elements, material, section, point masses, supports, the number of modes
// and the influence case specification. Parsed once, then immutable.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexstress {
class TomlTable;
}

namespace flexstress::fea {

struct Material {
  double E_Pa = 0;
  double G_Pa = 0;
  double rho_kg_m3 = 0;
};

struct Section {
  double A_m2 = 0;
  double Iy_m4 = 0;   ///< second moment about local y (bending in the local x-z plane)
  double Iz_m4 = 0;   ///< second moment about local z (bending in the local x-y plane)
  double J_m4 = 0;    ///< torsion constant
  double y_extreme_m = 0;  ///< distance of the extreme fibre from the centroid along local y
  double z_extreme_m = 0;  ///< ... along local z
};

struct Element {
  std::int64_t id = 0;
  int node_a = 0;               ///< node index (not id)
  int node_b = 0;
  Eigen::Vector3d y_hint{0, 0, 0};  ///< spatial: vector in the local x-y plane (zero: default)
};

struct PointMass {
  int node = 0;  ///< node index
  double mass_kg = 0;
};

struct Support {
  int node = 0;           ///< node index
  std::vector<int> dofs;  ///< local dof indices at the node
};

struct BeamModel {
  std::string file;
  std::string name;
  bool planar = true;             ///< planar frame (ux, uy, rz) or spatial frame (6 dofs per node)
  std::string mass_kind = "lumped";
  Material material;
  Section section;
  std::vector<std::int64_t> node_ids;
  Eigen::MatrixXd node_xyz_m;     ///< (n_nodes x 3), body frame
  std::vector<Element> elements;
  std::vector<PointMass> point_masses;
  std::vector<Support> supports;
  int n_modes = 4;
  // Influence specification ([influence] table).
  std::string case_set = "planar";
  bool gravity = false;
  std::vector<std::int64_t> load_nodes;
  bool moments = false;
  /// Support of the static cases ([[influence.supports]]); empty: the modal supports. Any
  /// statically determinate support gives the same stress for a self-equilibrated load.
  std::vector<Support> static_supports;

  int dofs_per_node() const { return planar ? 3 : 6; }
  int n_nodes() const { return static_cast<int>(node_ids.size()); }
  int n_dofs() const { return n_nodes() * dofs_per_node(); }
  double ElementLength(int e) const;
  int NodeIndex(std::int64_t id) const;
};

/// Parses a body-model file. @throws InputError with file, line and key for every defect
/// (missing file, syntax, unknown key, E <= 0, zero-length element, undefined node, ...).
BeamModel LoadBeamModel(const std::string& path);
BeamModel ParseBeamModel(TomlTable& root);

/// Hash of everything in the model that the modes and influences depend on.
std::string ModelHash(const BeamModel& m);

/// "ux", "uy", "rz" (planar) or "ux".."rz" (spatial): the name of local dof `d`.
const char* DofName(bool planar, int d);

}  // namespace flexstress::fea
