// What a nodal-beam body is made of: its body model's mesh as co-rotational elements
// (fem/corotational_beam.h), node masses, section and damping. Built by the scene reader, then
// immutable.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/element_table.h"
#include "fem/corotational_beam.h"
#include "fem/corotational_beam_3d.h"

namespace flexstress::sim {

struct NodalBeamModel {
  std::string model_path;      ///< body-model TOML (the same file fea reads)
  std::string model_hash;      ///< fem::ModelHash of that model
  std::vector<std::int64_t> node_ids;
  Eigen::MatrixXd node_xyz_m;  ///< (n x 3) body frame at rest
  Eigen::VectorXd node_mass_kg;       ///< lumped: half of each element, plus point masses
  Eigen::VectorXd node_rotary_kg_m2;  ///< half of each element's rho I L (Rayleigh beam)
  std::vector<fem::CorotationalElement> elements;  ///< planar elements (planar_frame models)
  /// Spatial elements (fem/corotational_beam_3d.h), for the spatial formulation: built when the
  /// sections and materials give Iy, Iz, J and G; otherwise `spatial_refusal` says what is missing.
  std::vector<fem::SpatialCorotationalElement> spatial_elements;
  std::string spatial_refusal;
  /// Non-empty when the spatial elements rest on assumed section properties (a general section
  /// without Iy_m4 or J_m4): what was assumed, for the warning of a spatial run.
  std::string spatial_assumption;
  /// (n) rotary inertia of each node in its own frame (kg m^2): half of each element's rho diag(Iy +
  /// Iz, Iy, Iz) L in its axes. The spatial body's; the planar one uses node_rotary_kg_m2.
  std::vector<Eigen::Matrix3d> node_inertia_kg_m2;
  Eigen::VectorXd element_mass_kg;     ///< (n_el) rho A L
  Eigen::VectorXd element_rotary_kg_m2;  ///< (n_el) rho I L
  ElementTable element_table;  ///< ids, sections and lengths, as the trajectory file stores them
  bool consistent_mass = false;  ///< linear-interpolation consistent mass instead of lumped
  /// Stiffness-proportional damping D = beta K on the element deformation rates.
  double damping_ratio = 0;    ///< target ratio at omega1
  double omega1_rad_s = 0;     ///< first flexible mode of the body model on its supports
  double beta_s = 0;           ///< 2 zeta / omega1

  int n_nodes() const { return static_cast<int>(node_ids.size()); }
  int NodeIndex(std::int64_t id) const;
};

}  // namespace flexstress::sim
