// Shared pieces of the nodal-beam bodies.
#include "sim/dynamics/nodal_beam_shared.h"

#include <cmath>

#include "common/format.h"

namespace flexstress::sim {

std::vector<bool> AttachedNodeColumns(int n_nodes, int per_node, const std::vector<int>& joint_nodes,
                                      const std::vector<int>& load_nodes) {
  std::vector<bool> whole(static_cast<size_t>(n_nodes * per_node), false);
  for (const auto* nodes : {&joint_nodes, &load_nodes}) {
    for (int node : *nodes) {
      for (int c = 0; c < per_node; ++c) whole[static_cast<size_t>(per_node * node + c)] = true;
    }
  }
  return whole;
}

Eigen::MatrixXd DenseFromTriplets(int n, const std::vector<Eigen::Triplet<double>>& triplets) {
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (const auto& e : triplets) M(e.row(), e.col()) += e.value();
  return M;
}

std::string DampingDescription(const NodalBeamModel& nb) {
  if (!(nb.beta_s > 0)) return "undamped";
  return "stiffness-proportional damping beta = " + FormatNumber(nb.beta_s) + " s (ratio " +
         FormatNumber(nb.damping_ratio) + " at " + FormatNumber(nb.omega1_rad_s / (2 * M_PI)) +
         " Hz, growing with frequency)";
}

}  // namespace flexstress::sim
