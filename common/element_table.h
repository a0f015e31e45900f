// The beam elements a stress file refers to: ids, section properties and lengths, and the layout
// of element-end section resultants. Influence files (modal bodies) and trajectory files
// (nodal-beam bodies) both carry one, so that recover turns resultants into stresses at points
// and into the axial-force indicator with one piece of code, whatever model made them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace flexstress {

class H5Reader;
class H5Writer;

/// Resultant components stored per element end, in the element frame. Bending moments are EI
/// times curvature in each plane, so sxx(y, z) = N/A - Mz y/Iz - My z/Iy.
enum Resultant : int { kN = 0, kVy = 1, kVz = 2, kT = 3, kMy = 4, kMz = 5, kNumResultants = 6 };

/// Row of resultant `component` at `end` (0: first node, 1: second) of element e, in a block of
/// end resultants of (n_el*2*6) rows.
inline long ResultantRow(int e, int end, int component) { return (e * 2L + end) * kNumResultants + component; }

/// Section columns: E_Pa, A_m2, Iy_m4, Iz_m4, y_extreme_m, z_extreme_m.
enum SectionColumn : int { kE = 0, kA = 1, kIy = 2, kIz = 3, kYExtreme = 4, kZExtreme = 5, kNumSectionColumns = 6 };

struct ElementTable {
  std::vector<std::int64_t> ids;  ///< (n_el)
  Eigen::MatrixXd section;        ///< (n_el x 6), see SectionColumn
  Eigen::VectorXd length_m;       ///< (n_el); empty in influence files written before it existed
  /// (2 n_el) node ids of each element's first and second end; empty in files written before it
  /// existed (the hot-spot scan then ranks elements instead of nodes).
  std::vector<std::int64_t> end_node_ids;

  int size() const { return static_cast<int>(ids.size()); }
  /// Index of an element id, or -1.
  int Index(std::int64_t id) const;
};

/// Writes `/element_ids`, `/section`, `/element_length_m` under `group` ("" for the root).
void WriteElementTable(H5Writer& w, const std::string& group, const ElementTable& t);
/// Reads them back; `/element_length_m` is optional unless `lengths_required`.
/// @throws InputError naming the file and dataset (shapes, non-positive E, A or I).
ElementTable ReadElementTable(const H5Reader& r, const std::string& group, bool lengths_required);

}  // namespace flexstress
