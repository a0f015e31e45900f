// What the planar and the spatial nodal-beam bodies share: the position columns that reach joints
// and loads, their dense mass from its triplets, and the one-line description of their damping.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "sim/model/nodal_beam_model.h"

namespace flexstress::sim {

/// (n_nodes * per_node) flags: the coordinates of every node in joint_nodes or load_nodes.
std::vector<bool> AttachedNodeColumns(int n_nodes, int per_node, const std::vector<int>& joint_nodes,
                                      const std::vector<int>& load_nodes);

/// The dense (n x n) matrix of triplets (summed where they repeat).
Eigen::MatrixXd DenseFromTriplets(int n, const std::vector<Eigen::Triplet<double>>& triplets);

/// "stiffness-proportional damping beta = ... s (ratio ... at ... Hz, growing with frequency)" or
/// "undamped".
std::string DampingDescription(const NodalBeamModel& beam);

}  // namespace flexstress::sim
