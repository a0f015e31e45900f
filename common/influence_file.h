// The influence file (schema "flexstress.influence" v1): for one body model, the section
// resultants at every element end for a unit value of each load case (METHOD.md §3) and for a
// unit value of each modal coordinate, plus the support reactions of each case. Written once per
// body model by `flexstress-fea influence`; independent of any trajectory.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/load_case.h"
#include "common/provenance.h"

namespace flexstress {

inline constexpr const char* kInfluenceSchema = "flexstress.influence";
inline constexpr long kInfluenceSchemaVersion = 1;

/// Resultant components stored per element end, in the element frame. Bending moments are EI
/// times curvature in each plane, so sxx(y, z) = N/A - Mz y/Iz - My z/Iy.
enum Resultant : int { kN = 0, kVy = 1, kVz = 2, kT = 3, kMy = 4, kMz = 5, kNumResultants = 6 };

/// Section columns: E_Pa, A_m2, Iy_m4, Iz_m4, y_extreme_m, z_extreme_m.
enum SectionColumn : int { kE = 0, kA = 1, kIy = 2, kIz = 3, kYExtreme = 4, kZExtreme = 5, kNumSectionColumns = 6 };

struct InfluenceData {
  std::string body;
  std::string fingerprint;  ///< modal basis the deformation cases were built from
  std::string model_hash;
  std::string case_set;     ///< "fixed", "planar" or "general"
  bool supports_are_real = false;  ///< fixed set: the supports are the body's real ground supports
  std::vector<LoadCase> cases;
  std::vector<std::int64_t> element_ids;  ///< (n_el)
  Eigen::MatrixXd section;                ///< (n_el x 6), see SectionColumn
  Eigen::VectorXd element_length_m;       ///< (n_el); empty in files written before it existed
  Eigen::MatrixXd case_resultants;        ///< (n_el*2*6 x n_cases), row ((e*2 + end)*6 + comp)
  Eigen::MatrixXd modal_resultants;       ///< (n_el*2*6 x m): resultants of each mode shape
  Eigen::VectorXd omega_rad_s;            ///< (m)
  Eigen::MatrixXd case_reactions;         ///< (n_support_dofs x n_cases), support reaction of each case
  Eigen::MatrixXd case_net_force;         ///< (3 x n_cases), sum of the applied nodal forces of each case

  int n_elements() const { return static_cast<int>(element_ids.size()); }
  int n_modes() const { return static_cast<int>(omega_rad_s.size()); }
  /// Index of an element id, or -1.
  int ElementIndex(std::int64_t id) const;
};

void WriteInfluenceFile(const std::string& path, const InfluenceData& d, const Provenance& p);
InfluenceData ReadInfluenceFile(const std::string& path);

}  // namespace flexstress
