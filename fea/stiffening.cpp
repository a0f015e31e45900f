// Geometric stiffness of the load cases, projected on the modes.
#include "fea/stiffening.h"

#include "fea/load_vectors.h"
#include "fem/assembly.h"
#include "fem/static_solver.h"
#include "fem/static_supports.h"

namespace flexstress::fea {

ModalStiffening ComputeStiffening(const fem::BodyModel& m, const ModesData& modes) {
  ModalStiffening st;
  const fem::InfluenceSpec& spec = m.influence;
  // Solids: geometric stiffening is not built for them (docs/solid-elements.md).
  if (!spec.given || m.solid()) return st;
  st.case_set = spec.case_set;
  const std::vector<LoadCase> cases =
      BuildCaseSet(spec.case_set, modes.n_modes(), spec.gravity, spec.load_nodes, spec.moments, m.planar(),
                   ModesLeaveThePlane(m, modes));
  // The same static problem as the influence cases: the static supports, which define the body
  // frame as the modal supports do.
  std::string support_text;
  const fem::StaticSolver solver(m, fem::StaticCaseSupports(m, &support_text));
  const Eigen::MatrixXd F = CaseLoadVectors(m, modes.node_mass_kg, modes, cases);
  const Eigen::MatrixXd U = solver.Displacements(F);
  std::vector<Eigen::VectorXd> N_kept;
  for (size_t c = 0; c < cases.size(); ++c) {
    const long col = static_cast<long>(c);
    const Eigen::VectorXd N = fem::ElementAxialForces(m, U.col(col));
    const double load = F.col(col).cwiseAbs().sum();
    if (!(N.cwiseAbs().maxCoeff() > 1e-9 * load)) continue;
    const fem::SparseMatrix Ks = fem::AssembleGeometricStiffness(m, U.col(col));
    Eigen::MatrixXd G = modes.shapes.transpose() * (Ks * modes.shapes);
    st.G.push_back(0.5 * (G + G.transpose()));  // symmetric up to round-off
    st.cases.push_back(cases[c]);
    N_kept.push_back(N);
  }
  const int n_el = m.mesh.n_elements();
  st.axial_force_N.resize(n_el, static_cast<long>(N_kept.size()));
  for (size_t c = 0; c < N_kept.size(); ++c) st.axial_force_N.col(static_cast<long>(c)) = N_kept[c];
  st.load_nodes = spec.load_nodes;
  st.elements.ids = m.mesh.ElementIds();
  st.elements.section.resize(n_el, kNumSectionColumns);
  st.elements.length_m.resize(n_el);
  for (int e = 0; e < n_el; ++e) {
    const fem::Section& s = m.SectionOf(e);
    st.elements.section.row(e) << m.MaterialOf(e).E_Pa, s.A_m2, s.Iy_m4, s.Iz_m4, s.y_extreme_m, s.z_extreme_m;
    st.elements.length_m[e] = m.ElementLength(e);
  }
  return st;
}

}  // namespace flexstress::fea
