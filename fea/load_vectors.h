// Nodal load vectors of the METHOD.md §3 cases on a body model.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "common/load_case.h"
#include "common/modes_file.h"
#include "fem/body_model.h"

namespace flexstress::fea {

/// (n_dofs x n_cases): column c is the full nodal load of case c for a unit coefficient.
/// Inertia cases use the lumped translational masses `node_mass_kg` (n_nodes); deformation cases
/// use the translational part of the shapes in `modes`.
/// @throws InputError if a force case names a node that the model lacks.
Eigen::MatrixXd CaseLoadVectors(const fem::BodyModel& m, const Eigen::VectorXd& node_mass_kg, const ModesData& modes,
                                const std::vector<LoadCase>& cases);

/// For each mode of a spatial body, whether it moves across the plane z = 0 beyond round-off
/// (solids: by the Poisson effect at least; spatial frames: the modes bent out of the plane). Such
/// a mode needs a third case in the planar set (kDeformationOutOfPlane); for the others it would
/// carry no load. All false for planar models.
std::vector<bool> ModesLeaveThePlane(const fem::BodyModel& m, const ModesData& modes);

/// Resultant force of each load column: sum of the translational nodal loads, (3 x n_cases).
Eigen::MatrixXd NetForce(const fem::BodyModel& m, const Eigen::MatrixXd& loads);

}  // namespace flexstress::fea
