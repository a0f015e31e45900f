// A nodal-beam body from its scene table and body model: elements, masses, damping, node bodies.
#include <cmath>

#include "common/error.h"
#include "common/format.h"
#include "fea/assembly.h"
#include "fea/beam_model.h"
#include "fea/modal_analysis.h"
#include "sim/scene_parsing.h"

namespace flexstress::sim {
namespace {

NodalBeamModel FromBeamModel(const fea::BeamModel& fm) {
  NodalBeamModel nb;
  nb.node_ids = fm.node_ids;
  nb.node_xyz_m = fm.node_xyz_m;
  nb.node_mass_kg = fea::LumpedNodeMass(fm);
  nb.node_rotary_kg_m2 = Eigen::VectorXd::Zero(fm.n_nodes());
  nb.A_m2 = fm.section.A_m2;
  nb.Iz_m4 = fm.section.Iz_m4;
  nb.y_extreme_m = fm.section.y_extreme_m;
  for (int k = 0; k < static_cast<int>(fm.elements.size()); ++k) {
    const fea::Element& fe = fm.elements[static_cast<size_t>(k)];
    NodalElement e;
    e.id = fe.id;
    e.node_a = fe.node_a;
    e.node_b = fe.node_b;
    e.length_m = fm.ElementLength(k);
    const Eigen::Vector3d d = fm.node_xyz_m.row(fe.node_b) - fm.node_xyz_m.row(fe.node_a);
    // All node frames start as the body frame, so the element's direction in them is its angle.
    e.alpha_a = e.alpha_b = std::atan2(d.y(), d.x());
    e.EA_N = fm.material.E_Pa * fm.section.A_m2;
    e.EI_Nm2 = fm.material.E_Pa * fm.section.Iz_m4;
    e.mass_kg = fm.material.rho_kg_m3 * fm.section.A_m2 * e.length_m;
    // Rotary inertia of the section (Rayleigh beam): negligible in the response of a slender
    // beam, but it keeps the node rotations from being massless.
    e.rotary_kg_m2 = fm.material.rho_kg_m3 * fm.section.Iz_m4 * e.length_m;
    nb.node_rotary_kg_m2[e.node_a] += 0.5 * e.rotary_kg_m2;
    nb.node_rotary_kg_m2[e.node_b] += 0.5 * e.rotary_kg_m2;
    nb.elements.push_back(e);
  }
  return nb;
}

// First flexible frequency of the body model on its own supports, the frequency at which the
// stiffness-proportional damping meets the target ratio.
double FirstFrequency(TomlTable& b, const fea::BeamModel& fm) {
  if (b.Has("damping_omega_rad_s")) return b.GetPositive("damping_omega_rad_s");
  if (fm.supports.empty()) {
    b.Fail("damping_ratio", "the body model " + fm.file + " has no [[supports]] to define its first mode; give "
                            "damping_omega_rad_s, the frequency at which the ratio applies");
  }
  fea::BeamModel lumped = fm;
  lumped.mass_kind = "lumped";
  const fea::DofMap map = fea::BuildDofMap(lumped);
  return fea::ComputeModes(lumped, map, fea::AssembleStiffness(lumped), fea::AssembleMass(lumped), 1).omega_rad_s[0];
}

}  // namespace

void AddNodalBeam(TomlTable& b, const std::string& base_dir, MultibodyModel& m) {
  const std::string name = b.GetString("name");
  const std::string path = ResolvePath(base_dir, b.GetString("model"));
  const fea::BeamModel fm = fea::LoadBeamModel(path);
  if (!fm.planar) {
    b.Fail("model", path + " is a spatial frame; nodal beams are planar co-rotational elements (planar_frame models) "
                           "in this version: model the body as a flexible (modal) body, or in the x-y plane");
  }
  NodalBeamModel nb = FromBeamModel(fm);
  nb.name = name;
  nb.model_path = path;
  nb.fingerprint = fea::ModelHash(fm);
  nb.consistent_mass = b.GetChoice("mass", {"lumped", "consistent"}, fm.mass_kind) == "consistent";
  nb.damping_ratio = b.GetDouble("damping_ratio", 0.0);
  if (!(nb.damping_ratio >= 0.0 && nb.damping_ratio < 1.0)) b.Fail("damping_ratio", "must lie in [0, 1)");
  if (nb.damping_ratio > 0) {
    nb.omega1_rad_s = FirstFrequency(b, fm);
    nb.beta_s = 2.0 * nb.damping_ratio / nb.omega1_rad_s;
  }
  BodyModel pose;
  ParsePose(b, pose);
  b.RejectUnknownKeys();

  const int beam = static_cast<int>(m.beams.size());
  nb.first_body = static_cast<int>(m.bodies.size());
  for (int i = 0; i < nb.n_nodes(); ++i) {
    BodyModel node;
    node.name = name + "/" + std::to_string(nb.node_ids[static_cast<size_t>(i)]);
    node.nodal_beam = beam;
    node.fingerprint = nb.fingerprint;
    const double J = nb.node_rotary_kg_m2[i];
    node.inertia = InertiaInvariants::FromRigid(nb.node_mass_kg[i], Eigen::Vector3d::Zero(),
                                                Eigen::Vector3d(J, J, J).asDiagonal());
    node.node_ids = {nb.node_ids[static_cast<size_t>(i)]};
    node.node_xyz_m = Eigen::MatrixXd::Zero(1, 3);
    node.phi = Eigen::MatrixXd::Zero(3, 0);
    node.psi = node.phi;
    const Eigen::Vector3d offset = pose.rotation * nb.node_xyz_m.row(i).transpose();
    node.position_m = pose.position_m + offset;
    node.rotation = pose.rotation;
    node.velocity_m_s = pose.velocity_m_s + pose.angular_velocity_rad_s.cross(offset);
    node.angular_velocity_rad_s = pose.angular_velocity_rad_s;
    m.bodies.push_back(std::move(node));
  }
  m.beams.push_back(std::move(nb));
}

}  // namespace flexstress::sim
