// Nodal-beam resultants from node states.
#include "recover/nodal_recovery.h"

#include <Eigen/Geometry>

#include "common/id_index.h"
#include "fem/corotational_beam.h"
#include "fem/corotational_beam_3d.h"

namespace flexstress::recover {

namespace {

// Id, end nodes and rest length of element e, the same for the planar and the spatial element.
template <class Element>
void SetTopology(const NodalBeamStates& beam, int e, Element& el) {
  el.id = beam.elements.ids[static_cast<size_t>(e)];
  el.node_a = IndexOfId(beam.node_ids, beam.element_node_a[static_cast<size_t>(e)]);
  el.node_b = IndexOfId(beam.node_ids, beam.element_node_b[static_cast<size_t>(e)]);
  el.length_m = beam.elements.length_m[e];
}

// Spatial beams: node poses from positions and unit quaternions.
Eigen::MatrixXd SpatialEndResultants(const NodalBeamStates& beam) {
  const ElementTable& table = beam.elements;
  const int n_el = table.size();
  std::vector<fem::SpatialCorotationalElement> elements(static_cast<size_t>(n_el));
  for (int e = 0; e < n_el; ++e) {
    fem::SpatialCorotationalElement& el = elements[static_cast<size_t>(e)];
    SetTopology(beam, e, el);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) {
        el.axes_in_a(r, c) = beam.element_axes(e, 3 * r + c);
        el.axes_in_b(r, c) = beam.element_axes(e, 9 + 3 * r + c);
      }
    }
    el.EA_N = table.section(e, kE) * table.section(e, kA);
    el.GJ_Nm2 = beam.element_GJ_Nm2[e];
    el.EIy_Nm2 = table.section(e, kE) * table.section(e, kIy);
    el.EIz_Nm2 = table.section(e, kE) * table.section(e, kIz);
  }
  auto pose = [](const Eigen::MatrixXd& q, long t, int node) {
    fem::NodePose p;
    p.x = q.row(t).segment<3>(7 * node).transpose();
    p.R = Eigen::Quaterniond(q(t, 7 * node + 3), q(t, 7 * node + 4), q(t, 7 * node + 5), q(t, 7 * node + 6))
              .normalized()
              .toRotationMatrix();
    return p;
  };
  const long n_t = beam.q.rows();
  Eigen::MatrixXd R(n_el * 2L * kNumResultants, n_t);
  for (long t = 0; t < n_t; ++t) {
    for (int e = 0; e < n_el; ++e) {
      const fem::SpatialCorotationalElement& el = elements[static_cast<size_t>(e)];
      const Eigen::Matrix<double, 2, 6> r = fem::EndResultants(el, pose(beam.q, t, el.node_a), pose(beam.q, t, el.node_b));
      for (int end = 0; end < 2; ++end) R.block<6, 1>(ResultantRow(e, end, 0), t) = r.row(end).transpose();
    }
  }
  return R;
}

}  // namespace

Eigen::MatrixXd NodalEndResultants(const NodalBeamStates& beam) {
  if (beam.spatial) return SpatialEndResultants(beam);
  const ElementTable& table = beam.elements;
  const int n_el = table.size();
  std::vector<fem::CorotationalElement> elements(static_cast<size_t>(n_el));
  for (int e = 0; e < n_el; ++e) {
    fem::CorotationalElement& el = elements[static_cast<size_t>(e)];
    SetTopology(beam, e, el);
    el.alpha_a = beam.element_angles_rad(e, 0);
    el.alpha_b = beam.element_angles_rad(e, 1);
    el.EA_N = table.section(e, kE) * table.section(e, kA);
    el.EI_Nm2 = table.section(e, kE) * table.section(e, kIz);
  }
  const long n_t = beam.q.rows();
  Eigen::MatrixXd R(n_el * 2L * kNumResultants, n_t);
  for (long t = 0; t < n_t; ++t) {
    for (int e = 0; e < n_el; ++e) {
      const fem::CorotationalElement& el = elements[static_cast<size_t>(e)];
      fem::ElementCoordinates q;
      q << beam.q.row(t).segment<3>(3 * el.node_a).transpose(), beam.q.row(t).segment<3>(3 * el.node_b).transpose();
      const Eigen::Matrix<double, 2, 6> r = fem::EndResultants(el, q);
      for (int end = 0; end < 2; ++end) R.block<6, 1>(ResultantRow(e, end, 0), t) = r.row(end).transpose();
    }
  }
  return R;
}

}  // namespace flexstress::recover
