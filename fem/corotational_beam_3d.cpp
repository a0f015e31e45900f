// Co-rotational spatial Euler-Bernoulli element: co-rotated frame, end rotations by the
// logarithm, their exact variation (Battini and Pacoste 2002, eqs. 20-35, derived here in terms of
// the frame's spin).
#include "fem/corotational_beam_3d.h"

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "common/error.h"
#include "common/element_table.h"
#include "common/format.h"
#include "common/skew.h"
#include "fem/frame_element.h"

namespace flexstress::fem {

std::vector<SpatialCorotationalElement> SpatialCorotationalElements(const BodyModel& m) {
  std::vector<SpatialCorotationalElement> out;
  for (int k = 0; k < m.mesh.n_elements(); ++k) {
    const Element& fe = m.mesh.elements[static_cast<size_t>(k)];
    const Section& s = m.SectionOf(k);
    const Material& mat = m.MaterialOf(k);
    if (!(s.Iy_m4 > 0 && s.Iz_m4 > 0 && s.J_m4 > 0 && mat.G_Pa > 0)) {
      throw InputError(m.file + ": element " + std::to_string(fe.id) +
                       ": a spatial nodal beam needs Iy, Iz, J and G > 0 (section Iy = " + FormatNumber(s.Iy_m4) +
                       ", Iz = " + FormatNumber(s.Iz_m4) + ", J = " + FormatNumber(s.J_m4) +
                       " m^4, material G = " + FormatNumber(mat.G_Pa) + " Pa)");
    }
    SpatialCorotationalElement e;
    e.id = fe.id;
    e.node_a = fe.nodes[0];
    e.node_b = fe.nodes[1];
    e.length_m = m.ElementLength(k);
    // Node frames start as the body frame, so the element axes in them are the body-frame axes.
    e.axes_in_a = e.axes_in_b = ElementAxes(m, k).transpose();
    e.EA_N = mat.E_Pa * s.A_m2;
    e.GJ_Nm2 = mat.G_Pa * s.J_m4;
    e.EIy_Nm2 = mat.E_Pa * s.Iy_m4;
    e.EIz_Nm2 = mat.E_Pa * s.Iz_m4;
    out.push_back(e);
  }
  return out;
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond p(R);
  if (p.w() < 0) p.coeffs() = -p.coeffs();
  const Eigen::Vector3d v = p.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v / p.w();  // angle = 2 atan(s / w) ~ 2 s / w, to round-off
  return (2.0 * std::atan2(s, p.w()) / s) * v;
}

Eigen::Matrix3d InverseLeftJacobian(const Eigen::Vector3d& theta) {
  const double phi = theta.norm();
  const Eigen::Matrix3d S = Skew(theta);
  // (1 - (phi/2) cot(phi/2)) / phi^2, by its series below 1e-3 rad (cancellation).
  const double c = phi < 1e-3 ? 1.0 / 12.0 + phi * phi / 720.0
                              : (1.0 - 0.5 * phi * std::cos(0.5 * phi) / std::sin(0.5 * phi)) / (phi * phi);
  return Eigen::Matrix3d::Identity() - 0.5 * S + c * S * S;
}

SpatialDeformation Deform(const SpatialCorotationalElement& e, const NodePose& a, const NodePose& b) {
  const Eigen::Matrix3d Ea = a.R * e.axes_in_a, Eb = b.R * e.axes_in_b;  // carried section axes
  const Eigen::Vector3d chord = b.x - a.x;
  const double l = chord.norm();
  const Eigen::Vector3d e1 = chord / l;
  const Eigen::Vector3d pa = Ea.col(1), pb = Eb.col(1), p = 0.5 * (pa + pb);
  const Eigen::Vector3d e3 = e1.cross(p).normalized(), e2 = e3.cross(e1);
  SpatialDeformation out;
  out.frame.col(0) = e1;
  out.frame.col(1) = e2;
  out.frame.col(2) = e3;
  const Eigen::Vector3d theta_a = RotationVector(out.frame.transpose() * Ea);
  const Eigen::Vector3d theta_b = RotationVector(out.frame.transpose() * Eb);
  out.d << l - e.length_m, theta_a, theta_b;

  // The co-rotated frame's spin in its own axes, G delta, from delta e1 = (I - e1 e1^T) delta chord / l
  // and e2 the normalised part of p normal to e1 (|that part| = p . e2).
  Eigen::Matrix<double, 3, 12> G = Eigen::Matrix<double, 3, 12>::Zero();
  const double pe1 = p.dot(e1), pe2 = p.dot(e2);
  G.block<1, 3>(0, 0) = (pe1 / (l * pe2)) * e3.transpose();
  G.block<1, 3>(0, 6) = -(pe1 / (l * pe2)) * e3.transpose();
  G.block<1, 3>(0, 3) = (0.5 / pe2) * pa.cross(e3).transpose();
  G.block<1, 3>(0, 9) = (0.5 / pe2) * pb.cross(e3).transpose();
  G.block<1, 3>(1, 0) = e3.transpose() / l;
  G.block<1, 3>(1, 6) = -e3.transpose() / l;
  G.block<1, 3>(2, 0) = -e2.transpose() / l;
  G.block<1, 3>(2, 6) = e2.transpose() / l;

  out.B.setZero();
  out.B.block<1, 3>(0, 0) = -e1.transpose();
  out.B.block<1, 3>(0, 6) = e1.transpose();
  // The end's spin relative to the frame, in its axes: frame^T w_node - G delta.
  for (int end = 0; end < 2; ++end) {
    Eigen::Matrix<double, 3, 12> spin = -G;
    spin.block<3, 3>(0, end == 0 ? 3 : 9) += out.frame.transpose();
    out.B.block<3, 12>(1 + 3 * end, 0) = InverseLeftJacobian(end == 0 ? theta_a : theta_b) * spin;
  }
  return out;
}

Eigen::Matrix<double, 7, 7> LocalStiffness(const SpatialCorotationalElement& e) {
  const double L = e.length_m;
  Eigen::Matrix<double, 7, 7> K = Eigen::Matrix<double, 7, 7>::Zero();
  K(0, 0) = e.EA_N / L;
  K(1, 1) = K(4, 4) = e.GJ_Nm2 / L;
  K(1, 4) = K(4, 1) = -e.GJ_Nm2 / L;
  K(2, 2) = K(5, 5) = 4 * e.EIy_Nm2 / L;
  K(2, 5) = K(5, 2) = 2 * e.EIy_Nm2 / L;
  K(3, 3) = K(6, 6) = 4 * e.EIz_Nm2 / L;
  K(3, 6) = K(6, 3) = 2 * e.EIz_Nm2 / L;
  return K;
}

double ElementStrainEnergy(const SpatialCorotationalElement& e, const NodePose& a, const NodePose& b) {
  const Eigen::Matrix<double, 7, 1> d = Deform(e, a, b).d;
  return 0.5 * d.dot(LocalStiffness(e) * d);
}

Eigen::Matrix<double, 2, 6> EndResultants(const SpatialCorotationalElement& e, const NodePose& a, const NodePose& b) {
  const Eigen::Matrix<double, 7, 1> d = Deform(e, a, b).d;
  const double L = e.length_m;
  // Local cubics with zero end deflections: v' = theta_z at the ends, w' = -theta_y.
  auto curvature = [L](double xi, double slope_a, double slope_b) {
    return ((6 * xi - 4) * slope_a + (6 * xi - 2) * slope_b) / L;
  };
  Eigen::Matrix<double, 2, 6> r = Eigen::Matrix<double, 2, 6>::Zero();
  for (int end = 0; end < 2; ++end) {
    r(end, kN) = e.EA_N * d[0] / L;
    r(end, kT) = e.GJ_Nm2 * (d[4] - d[1]) / L;
    r(end, kMy) = e.EIy_Nm2 * curvature(end, -d[2], -d[5]);
    r(end, kMz) = e.EIz_Nm2 * curvature(end, d[3], d[6]);
  }
  r(0, kVy) = r(1, kVy) = (r(1, kMz) - r(0, kMz)) / L;
  r(0, kVz) = r(1, kVz) = (r(1, kMy) - r(0, kMy)) / L;
  return r;
}

}  // namespace flexstress::fem
