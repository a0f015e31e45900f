// Influence file reading and writing.
#include "common/influence_file.h"

#include <algorithm>

#include "common/atomic_output.h"
#include "common/case_table.h"
#include "common/error.h"
#include "common/format.h"
#include "common/h5_file.h"
#include "common/solid_mesh_table.h"

namespace flexstress {

namespace {
constexpr auto kPlain = H5Writer::Compression::kNone;
}  // namespace

void WriteInfluenceFile(const std::string& path, const InfluenceData& d, const Provenance& p) {
  AtomicOutput out(path);
  {
    H5Writer w(out.temp_path());
    WriteHeader(w, kInfluenceSchema, kInfluenceSchemaVersion, p);
    w.Attr("/", "body", d.body);
    w.Attr("/", "fingerprint", d.fingerprint);
    w.Attr("/", "model_hash", d.model_hash);
    w.Attr("/", "case_set", CaseSetName(d.case_set));
    w.AttrInt("/", "supports_are_real", d.supports_are_real ? 1 : 0);
    WriteCaseTable(w, "/cases", "/case_labels", d.cases);
    w.Attr("/", "layout", LayoutName(d.layout));
    if (d.is_solid()) {
      const SolidInfluence& s = d.solid;
      w.Group("/solid");
      w.Attr("/solid", "extrapolation", s.extrapolation);
      WriteSolidMeshTable(w, "/solid", s.mesh);
      w.Matrix("/solid/case_node_stress", s.case_node_stress, "Pa per unit case coefficient", kPlain);
      w.Attr("/solid/case_node_stress", "rows", "node*6 + component, components xx, yy, zz, xy, yz, zx");
      w.Matrix("/solid/modal_node_stress", s.modal_node_stress, "Pa per unit modal coordinate", kPlain);
      w.Matrix("/solid/case_displacements", s.case_displacements, "m (rad) per unit case coefficient", kPlain);
      w.Attr("/solid/case_displacements", "rows", "node*3 + (ux, uy, uz), then 3 n_nodes + interface*6 + (ux..rz)");
      w.Ints("/solid/interface_ids", s.interface_ids);
    } else {
      WriteElementTable(w, "", d.elements);
      w.Matrix("/case_resultants", d.case_resultants, "N or N m per unit case coefficient");
      w.Attr("/case_resultants", "rows", "((element*2 + end)*6 + component), components N, Vy, Vz, T, My, Mz");
      w.Matrix("/modal_resultants", d.modal_resultants, "N or N m per unit modal coordinate");
    }
    w.Vector("/omega_rad_s", d.omega_rad_s, "rad/s");
    w.Matrix("/case_reactions", d.case_reactions, "N or N m per unit case coefficient");
    w.Matrix("/case_net_force", d.case_net_force, "N per unit case coefficient");
    w.Matrix("/mode_shapes", d.mode_shapes, "1/sqrt(kg) (translations m, rotations rad, per unit modal coordinate)", kPlain);
    w.AttrInt("/mode_shapes", "dofs_per_node", DofsPerNode(d.layout));
    const StiffenedRecovery& s = d.stiffened;
    if (!s.empty()) {
      const std::string g = "/stiffened";
      w.Group(g);
      w.Attr(g, "tolerance", s.tolerance);
      w.AttrInt(g, "n_candidates", s.n_candidates);
      w.Ints(g + "/axial_cases", std::vector<std::int64_t>(s.axial_cases.begin(), s.axial_cases.end()));
      w.Matrix(g + "/K", s.K, "N/m (basis units)");
      Eigen::MatrixXd Ks(static_cast<long>(s.Ks.size()) * s.size(), s.size());
      for (size_t c = 0; c < s.Ks.size(); ++c) Ks.middleRows(static_cast<long>(c) * s.size(), s.size()) = s.Ks[c];
      w.Matrix(g + "/K_sigma", Ks, "per unit case coefficient; rows: axial case c, basis vector i at c*n_V + i");
      w.Matrix(g + "/F", s.F, "per unit case coefficient");
      w.Matrix(g + "/D", s.D, "per unit modal velocity");
      w.Matrix(g + "/resultants", s.resultants, "N or N m per unit basis coordinate");
    }
    w.Close();
  }
  out.Commit();
}

InfluenceData ReadInfluenceFile(const std::string& path) {
  H5Reader r(path);
  const std::int64_t version = r.RequireSchema(kInfluenceSchema, kInfluenceSchemaVersion, 1);
  InfluenceData d;
  d.body = r.AttrString("/", "body");
  d.fingerprint = r.AttrString("/", "fingerprint");
  d.model_hash = r.AttrString("/", "model_hash");
  try {
    d.case_set = ParseCaseSet(r.AttrString("/", "case_set"));
  } catch (const InputError& e) {
    r.Fail("/", e.what());
  }
  d.supports_are_real = r.AttrInt("/", "supports_are_real") != 0;
  d.omega_rad_s = r.Vector("/omega_rad_s");
  d.cases = ReadCaseTable(r, "/cases", d.n_modes());
  const long n_cases = static_cast<long>(d.cases.size());
  if (version >= 2) {
    try {
      d.layout = ParseLayout(r.AttrString("/", "layout"));
    } catch (const InputError& e) {
      r.Fail("/", e.what());
    }
  }
  long n_el = 0;
  if (d.is_solid()) {
    SolidInfluence& s = d.solid;
    s.extrapolation = r.AttrString("/solid", "extrapolation");
    s.mesh = ReadSolidMeshTable(r, "/solid");
    const long n = s.mesh.n_nodes();
    s.case_node_stress = r.Matrix("/solid/case_node_stress", 6 * n, n_cases);
    s.modal_node_stress = r.Matrix("/solid/modal_node_stress", 6 * n, d.n_modes());
    s.interface_ids = r.Ints("/solid/interface_ids");
    s.case_displacements =
        r.Matrix("/solid/case_displacements", 3 * n + 6 * static_cast<long>(s.interface_ids.size()), n_cases);
  } else {
    d.elements = ReadElementTable(r, "", false);
    n_el = d.n_elements();
    d.case_resultants = r.Matrix("/case_resultants", n_el * 2 * kNumResultants, n_cases);
    d.modal_resultants = r.Matrix("/modal_resultants", n_el * 2 * kNumResultants, d.omega_rad_s.size());
  }
  // Force and moment cases at a node the body has (the reader checked kinds, indices and
  // components): solids list their nodes and interfaces, frames their element ends (files
  // written before element_end_node_ids existed cannot be checked).
  std::vector<std::int64_t> nodes;
  if (d.is_solid()) {
    nodes = d.solid.mesh.node_ids;
    nodes.insert(nodes.end(), d.solid.interface_ids.begin(), d.solid.interface_ids.end());
  } else {
    nodes = d.elements.end_node_ids;
  }
  std::sort(nodes.begin(), nodes.end());
  for (size_t c = 0; c < d.cases.size(); ++c) {
    const LoadCase& lc = d.cases[c];
    if (lc.kind != CaseKind::kNodalForce && lc.kind != CaseKind::kNodalMoment) continue;
    if (nodes.empty() || std::binary_search(nodes.begin(), nodes.end(), lc.node_id)) continue;
    r.Fail("/cases", "row " + std::to_string(c) + ": case '" + lc.Label() + "' is at node " + std::to_string(lc.node_id) +
                         ", which the body does not have");
  }
  for (long i = 0; i < d.omega_rad_s.size(); ++i) {
    if (!(d.omega_rad_s[i] > 0)) {
      r.Fail("/omega_rad_s", "mode " + std::to_string(i + 1) + ": omega = " + FormatNumber(d.omega_rad_s[i]) + " rad/s, must be > 0");
    }
  }
  d.case_reactions = r.Matrix("/case_reactions", -1, n_cases);
  d.case_net_force = r.Matrix("/case_net_force", 3, n_cases);
  if (r.Exists("/mode_shapes")) {
    const std::int64_t dofs = r.AttrInt("/mode_shapes", "dofs_per_node");
    if (dofs != 3 && dofs != 6) r.Fail("/mode_shapes", "dofs_per_node must be 3 or 6, got " + std::to_string(dofs));
    if (version < 2) d.layout = dofs == 3 ? DofLayout::kPlanarFrame : DofLayout::kSpatialFrame;
    if (DofsPerNode(d.layout) != dofs) r.Fail("/mode_shapes", "dofs_per_node disagrees with the layout");
    d.mode_shapes = r.Matrix("/mode_shapes", -1, d.n_modes());
    if (d.mode_shapes.rows() % dofs != 0) r.Fail("/mode_shapes", "rows must be a multiple of dofs_per_node");
  }
  if (r.Exists("/stiffened")) {
    const std::string g = "/stiffened";
    StiffenedRecovery& s = d.stiffened;
    s.tolerance = r.AttrDouble(g, "tolerance");
    s.n_candidates = static_cast<int>(r.AttrInt(g, "n_candidates"));
    for (std::int64_t c : r.Ints(g + "/axial_cases")) {
      if (c < 0 || c >= n_cases) r.Fail(g + "/axial_cases", "case index " + std::to_string(c) + " outside the cases");
      s.axial_cases.push_back(static_cast<int>(c));
    }
    s.K = r.Matrix(g + "/K");
    const long n_v = s.K.rows();
    if (s.K.cols() != n_v) r.Fail(g + "/K", "must be square");
    const Eigen::MatrixXd Ks = r.Matrix(g + "/K_sigma", static_cast<long>(s.axial_cases.size()) * n_v, n_v);
    for (size_t c = 0; c < s.axial_cases.size(); ++c) s.Ks.push_back(Ks.middleRows(static_cast<long>(c) * n_v, n_v));
    s.F = r.Matrix(g + "/F", n_v, n_cases);
    s.D = r.Matrix(g + "/D", n_v, d.n_modes());
    s.resultants = r.Matrix(g + "/resultants", n_el * 2 * kNumResultants, n_v);
  }
  return d;
}

}  // namespace flexstress
