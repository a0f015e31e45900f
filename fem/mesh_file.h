// Solid meshes from files: Gmsh .msh 4.1 ASCII and Abaqus/CalculiX .inp. Both readers give the
// same raw mesh: nodes, the 3D elements (in the Abaqus node order), and named node and element
// sets. Surface and line elements are not elements of the body; their nodes make node sets (a
// Gmsh physical surface, an .inp ELSET of CPS6 faces).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/text.h"
#include "fem/solid_shape.h"

namespace flexstress::fem {

struct MeshFileElement {
  std::int64_t id = 0;
  SolidShape shape = SolidShape::kTet10;
  std::vector<std::int64_t> node_ids;  ///< Abaqus order
  int line = 0;                        ///< where it is defined, for messages
};

struct MeshFile {
  std::string path;
  std::vector<std::int64_t> node_ids;
  Eigen::MatrixXd node_xyz_m;  ///< (n x 3)
  std::vector<MeshFileElement> elements;
  std::map<std::string, std::vector<std::int64_t>> node_sets;     ///< sorted, unique ids
  std::map<std::string, std::vector<std::int64_t>> element_sets;  ///< ids of 3D elements
};

/// Reads a .msh (Gmsh 4.1 ASCII) or .inp file by its extension.
/// @throws InputError naming the file and line: unreadable file, other format versions (binary
/// .msh, 2.2), unsupported 3D element types (with the type), element nodes that are not defined.
MeshFile ReadMeshFile(const std::string& path);
MeshFile ReadGmshMesh(const std::string& path);
MeshFile ReadAbaqusMesh(const std::string& path);

/// Set names for messages: "A, B, C" or "(none)".
std::string SetNames(const std::map<std::string, std::vector<std::int64_t>>& sets);

/// The set `name` of a set map (node or element sets): as written, else upper-case, since Abaqus
/// set names are case-insensitive and the .inp reader keeps them upper-case. end() if neither.
template <class SetMap>
typename SetMap::const_iterator FindSet(const SetMap& sets, const std::string& name) {
  auto it = sets.find(name);
  return it != sets.end() ? it : sets.find(UpperCase(name));
}

}  // namespace flexstress::fem
