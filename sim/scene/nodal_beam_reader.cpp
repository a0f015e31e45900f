// A nodal-beam body from its scene table and body model: elements, masses, damping.
#include <cmath>

#include "common/error.h"
#include "common/format.h"
#include "fem/assembly.h"
#include "fem/body_model.h"
#include "fem/modal_analysis.h"
#include "sim/scene/body_reader.h"
#include "sim/scene/toml_readers.h"

namespace flexstress::sim {
namespace {

NodalBeamModel FromBodyModel(const fem::BodyModel& fm) {
  NodalBeamModel nb;
  nb.node_ids = fm.mesh.node_ids;
  nb.node_xyz_m = fm.mesh.node_xyz_m;
  nb.node_mass_kg = fem::LumpedNodeMass(fm);
  nb.node_rotary_kg_m2 = Eigen::VectorXd::Zero(fm.n_nodes());
  if (fm.planar()) nb.elements = fem::CorotationalElements(fm);
  try {
    nb.spatial_elements = fem::SpatialCorotationalElements(fm);
  } catch (const InputError& e) {
    nb.spatial_refusal = e.what();
  }
  nb.node_inertia_kg_m2.assign(static_cast<size_t>(fm.n_nodes()), Eigen::Matrix3d::Zero());
  for (const auto& sec : fm.sections) {
    if (sec.out_of_plane_assumed) {
      nb.spatial_assumption = fm.file + ": the section gives no Iy_m4 or J_m4, so the spatial beam assumes Iy = Iz (" +
                              FormatNumber(sec.Iy_m4) + " m^4) and J = Iy + Iz (" + FormatNumber(sec.J_m4) +
                              " m^4, a round section's); give them, or shape = \"rectangle\"";
    }
  }
  const int n_el = fm.mesh.n_elements();
  nb.element_mass_kg.resize(n_el);
  nb.element_rotary_kg_m2.resize(n_el);
  nb.element_table.ids = fm.mesh.ElementIds();
  nb.element_table.section.resize(n_el, kNumSectionColumns);
  nb.element_table.length_m.resize(n_el);
  for (int k = 0; k < n_el; ++k) {
    const fem::Element& fe = fm.mesh.elements[static_cast<size_t>(k)];
    const int node_a = fe.nodes[0], node_b = fe.nodes[1];
    const double length_m = fm.ElementLength(k);
    const fem::Section& s = fm.SectionOf(k);
    const double rho = fm.MaterialOf(k).rho_kg_m3;
    nb.element_mass_kg[k] = rho * s.A_m2 * length_m;
    // Rotary inertia of the section (Rayleigh beam): negligible in the response of a slender
    // beam, but it keeps the node rotations from being massless.
    nb.element_rotary_kg_m2[k] = rho * s.Iz_m4 * length_m;
    nb.node_rotary_kg_m2[node_a] += 0.5 * nb.element_rotary_kg_m2[k];
    nb.node_rotary_kg_m2[node_b] += 0.5 * nb.element_rotary_kg_m2[k];
    if (!nb.spatial_elements.empty()) {
      const Eigen::Matrix3d& axes = nb.spatial_elements[static_cast<size_t>(k)].axes_in_a;  // = in b at rest
      const Eigen::Vector3d diag(s.Iy_m4 + s.Iz_m4, s.Iy_m4, s.Iz_m4);
      const Eigen::Matrix3d J = 0.5 * rho * length_m * axes * diag.asDiagonal() * axes.transpose();
      nb.node_inertia_kg_m2[static_cast<size_t>(node_a)] += J;
      nb.node_inertia_kg_m2[static_cast<size_t>(node_b)] += J;
    }
    nb.element_table.section.row(k) << fm.MaterialOf(k).E_Pa, s.A_m2, s.Iy_m4, s.Iz_m4, s.y_extreme_m, s.z_extreme_m;
    nb.element_table.length_m[k] = length_m;
  }
  return nb;
}

// First flexible frequency of the body model on its own supports, the frequency at which the
// stiffness-proportional damping meets the target ratio.
double FirstFrequency(TomlTable& b, const fem::BodyModel& fm) {
  if (b.Has("damping_omega_rad_s")) return b.GetPositive("damping_omega_rad_s");
  if (fm.supports.empty()) {
    b.Fail("damping_ratio", "the body model " + fm.file + " has no [[supports]] to define its first mode; give "
                            "damping_omega_rad_s, the frequency at which the ratio applies");
  }
  fem::BodyModel lumped = fm;
  lumped.mass_kind = MassKind::kLumped;
  const fem::DofMap map = fem::BuildDofMap(lumped);
  return fem::ComputeModes(lumped, map, fem::AssembleStiffness(lumped), fem::AssembleMass(lumped), 1).omega_rad_s[0];
}

}  // namespace

void ParseNodalBeam(TomlTable& b, const std::string& base_dir, SceneBody& body) {
  const std::string path = ResolvePath(base_dir, b.GetString("model"));
  const fem::BodyModel fm = fem::LoadBodyModel(path);
  if (fm.solid()) {
    b.Fail("model", path + " is a solid model; a nodal beam is made of frame elements (a planar_frame or spatial_frame "
                           "model): model the body as a flexible (modal) body");
  }
  NodalBeamModel nb = FromBodyModel(fm);
  if (!fm.planar() && nb.spatial_elements.empty()) b.Fail("model", nb.spatial_refusal);
  nb.model_path = path;
  nb.model_hash = fem::ModelHash(fm);
  nb.consistent_mass =
      b.GetChoice("mass", {"lumped", "consistent"}, MassKindName(fm.mass_kind)) == std::string("consistent");
  nb.damping_ratio = b.GetDouble("damping_ratio", 0.0);
  if (!(nb.damping_ratio >= 0.0 && nb.damping_ratio < 1.0)) b.Fail("damping_ratio", "must lie in [0, 1)");
  if (nb.damping_ratio > 0) {
    nb.omega1_rad_s = FirstFrequency(b, fm);
    nb.beta_s = 2.0 * nb.damping_ratio / nb.omega1_rad_s;
  }
  body.source_path = path;
  body.fingerprint = nb.model_hash;
  body.node_ids = nb.node_ids;
  body.node_xyz_m = nb.node_xyz_m;
  body.planar_modes = fm.planar();  // a spatial frame model makes the scene spatial
  body.nodal = std::move(nb);
}

}  // namespace flexstress::sim
