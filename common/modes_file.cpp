// Modes file reading and writing.
#include "common/modes_file.h"

#include "common/atomic_output.h"
#include "common/case_table.h"
#include "common/error.h"
#include "common/format.h"
#include "common/h5_file.h"
#include "common/id_index.h"

namespace flexstress {
namespace {

DofLayout ReadLayout(const H5Reader& r, const std::string& object) {
  try {
    return ParseLayout(r.AttrString(object, "layout"));
  } catch (const InputError& e) {
    r.Fail(object, e.what());
  }
}

}  // namespace

const char* MassKindName(MassKind k) { return k == MassKind::kLumped ? "lumped" : "consistent"; }

int ModesData::NodeIndex(std::int64_t id) const { return IndexOfId(node_ids, id); }

int ModesData::PointIndex(std::int64_t id) const {
  const int p = NodeIndex(id);
  if (p >= 0) return p;
  const int k = IndexOfId(interfaces.ids, id);
  return k >= 0 ? n_nodes() + k : -1;
}

std::int64_t ModesData::PointId(int point) const {
  return point < n_nodes() ? node_ids[static_cast<size_t>(point)] : interfaces.ids[static_cast<size_t>(point - n_nodes())];
}

Eigen::Vector3d ModesData::PointPosition(int point) const {
  return point < n_nodes() ? Eigen::Vector3d(node_xyz_m.row(point).transpose())
                           : Eigen::Vector3d(interfaces.xyz_m.row(point - n_nodes()).transpose());
}

int ModalStiffening::ForceCase(std::int64_t node_id, int component) const {
  for (size_t c = 0; c < cases.size(); ++c) {
    if (cases[c].kind == CaseKind::kNodalForce && cases[c].node_id == node_id && cases[c].component == component) {
      return static_cast<int>(c);
    }
  }
  return -1;
}

Eigen::Vector3d ModesData::Translation(int mode, int point) const {
  if (point >= n_nodes()) return interfaces.shapes.block<3, 1>(6 * (point - n_nodes()), mode);
  const int r = point * dofs_per_node();
  if (layout == DofLayout::kPlanarFrame) return {shapes(r, mode), shapes(r + 1, mode), 0.0};
  return {shapes(r, mode), shapes(r + 1, mode), shapes(r + 2, mode)};
}

Eigen::Vector3d ModesData::Rotation(int mode, int point) const {
  if (point >= n_nodes()) return interfaces.shapes.block<3, 1>(6 * (point - n_nodes()) + 3, mode);
  const int r = point * dofs_per_node();
  if (layout == DofLayout::kPlanarFrame) return {0.0, 0.0, shapes(r + 2, mode)};
  if (layout == DofLayout::kSolid) return Eigen::Vector3d::Zero();
  return {shapes(r + 3, mode), shapes(r + 4, mode), shapes(r + 5, mode)};
}

std::string ModalFingerprint(const ModesData& d) {
  std::string h = HashBytes(d.shapes.data(), sizeof(double) * d.shapes.size());
  h = HashBytes(d.omega_rad_s.data(), sizeof(double) * d.omega_rad_s.size(), h);
  h = HashBytes(d.node_mass_kg.data(), sizeof(double) * d.node_mass_kg.size(), h);
  h = HashBytes(d.node_xyz_m.data(), sizeof(double) * d.node_xyz_m.size(), h);
  if (d.interfaces.size() > 0) {  // frames (no interfaces) keep the fingerprint of version 1
    h = HashBytes(d.interfaces.shapes.data(), sizeof(double) * d.interfaces.shapes.size(), h);
    h = HashBytes(d.interfaces.xyz_m.data(), sizeof(double) * d.interfaces.xyz_m.size(), h);
  }
  return h;
}

void WriteModesFile(const std::string& path, const ModesData& d, const Provenance& p) {
  AtomicOutput out(path);
  {
    H5Writer w(out.temp_path());
    WriteHeader(w, kModesSchema, kModesSchemaVersion, p);
    w.Attr("/", "body", d.body);
    w.Attr("/", "model_hash", d.model_hash);
    w.Attr("/", "fingerprint", d.fingerprint);
    w.Attr("/", "mass_kind", MassKindName(d.mass_kind));
    // The dof count (3: planar frame ux, uy, rz, or solid ux, uy, uz; 6: spatial frame), and the
    // layout by name since version 2.
    w.AttrInt("/", "dofs_per_node", d.dofs_per_node());
    w.Attr("/", "layout", LayoutName(d.layout));
    w.Attr("/", "frame", "body reference frame of the undeformed body (see docs/file-formats.md)");
    w.Ints("/node_ids", d.node_ids);
    w.Matrix("/node_xyz_m", d.node_xyz_m, "m");
    w.Vector("/node_mass_kg", d.node_mass_kg, "kg");
    w.Vector("/omega_rad_s", d.omega_rad_s, "rad/s");
    w.Matrix("/shapes", d.shapes, "1/sqrt(kg) (translations m, rotations rad, per unit modal coordinate)",
             H5Writer::Compression::kNone);
    if (d.effective_mass.size() > 0) {
      w.Matrix("/effective_mass", d.effective_mass, "kg (translations x, y, z), kg m^2 (rotations about the body axes)");
    }
    if (d.modal_node_stress.size() > 0) {
      w.Matrix("/modal_node_stress", d.modal_node_stress, "Pa per unit modal coordinate", H5Writer::Compression::kNone);
      w.Attr("/modal_node_stress", "rows", "node*6 + component, components xx, yy, zz, xy, yz, zx");
    }
    const ModesInterfaces& it = d.interfaces;
    if (it.size() > 0) {
      w.Group("/interfaces");
      w.Ints("/interfaces/ids", it.ids);
      w.Strings("/interfaces/names", it.names);
      w.Strings("/interfaces/couplings", it.couplings);
      w.Matrix("/interfaces/xyz_m", it.xyz_m, "m");
      w.Matrix("/interfaces/shapes", it.shapes, "1/sqrt(kg) per unit modal coordinate; rows: node*6 + ux, uy, uz, rx, ry, rz");
    }
    const ModalStiffening& st = d.stiffening;
    if (!st.empty()) {
      w.Group("/stiffening");
      w.Attr("/stiffening", "case_set", CaseSetName(st.case_set));
      WriteCaseTable(w, "/stiffening/cases", "/stiffening/case_labels", st.cases);
      Eigen::MatrixXd G(static_cast<long>(st.G.size()) * d.n_modes(), d.n_modes());
      for (size_t c = 0; c < st.G.size(); ++c) G.middleRows(static_cast<long>(c) * d.n_modes(), d.n_modes()) = st.G[c];
      w.Matrix("/stiffening/G", G, "1/s^2 per unit case coefficient");
      w.Attr("/stiffening/G", "rows", "case c, mode i: row c*m + i; column: mode j");
      w.Matrix("/stiffening/axial_force_N", st.axial_force_N, "N per unit case coefficient");
      WriteElementTable(w, "/stiffening", st.elements);
      w.Ints("/stiffening/load_nodes", st.load_nodes);
    }
    w.Close();
  }
  out.Commit();
}

ModesData ReadModesFile(const std::string& path) {
  H5Reader r(path);
  const std::int64_t version = r.RequireSchema(kModesSchema, kModesSchemaVersion, 1);
  ModesData d;
  d.body = r.AttrString("/", "body");
  d.model_hash = r.AttrString("/", "model_hash");
  d.fingerprint = r.AttrString("/", "fingerprint");
  const std::string mass = r.AttrString("/", "mass_kind");
  if (mass != "lumped" && mass != "consistent") r.Fail("/", "mass_kind must be 'lumped' or 'consistent', got '" + mass + "'");
  d.mass_kind = mass == "lumped" ? MassKind::kLumped : MassKind::kConsistent;
  const std::int64_t dofs = r.AttrInt("/", "dofs_per_node");
  if (dofs != 3 && dofs != 6) r.Fail("/", "dofs_per_node must be 3 or 6, got " + std::to_string(dofs));
  d.layout = dofs == 3 ? DofLayout::kPlanarFrame : DofLayout::kSpatialFrame;
  if (version >= 2) {
    d.layout = ReadLayout(r, "/");
    if (DofsPerNode(d.layout) != dofs) r.Fail("/", "layout and dofs_per_node disagree");
  }
  d.node_ids = r.Ints("/node_ids");
  const long n = static_cast<long>(d.node_ids.size());
  d.node_xyz_m = r.Matrix("/node_xyz_m", n, 3);
  d.node_mass_kg = r.Vector("/node_mass_kg", n);
  d.omega_rad_s = r.Vector("/omega_rad_s");
  d.shapes = r.Matrix("/shapes", n * d.dofs_per_node(), d.omega_rad_s.size());
  for (long i = 0; i < d.omega_rad_s.size(); ++i) {
    if (!(d.omega_rad_s[i] > 0)) {
      r.Fail("/omega_rad_s", "mode " + std::to_string(i + 1) + ": omega = " + FormatNumber(d.omega_rad_s[i]) + " rad/s, must be > 0");
    }
  }
  for (long k = 0; k < n; ++k) {
    if (!(d.node_mass_kg[k] >= 0)) {
      r.Fail("/node_mass_kg", "node " + std::to_string(d.node_ids[static_cast<size_t>(k)]) + ": mass " +
                                  FormatNumber(d.node_mass_kg[k]) + " kg, must be >= 0");
    }
  }
  if (r.Exists("/effective_mass")) d.effective_mass = r.Matrix("/effective_mass", d.n_modes(), -1);
  if (r.Exists("/modal_node_stress")) d.modal_node_stress = r.Matrix("/modal_node_stress", 6 * n, d.n_modes());
  if (r.Exists("/interfaces")) {
    ModesInterfaces& it = d.interfaces;
    it.ids = r.Ints("/interfaces/ids");
    const long k = it.size();
    it.names = r.Strings("/interfaces/names");
    it.couplings = r.Strings("/interfaces/couplings");
    if (static_cast<long>(it.names.size()) != k || static_cast<long>(it.couplings.size()) != k) {
      r.Fail("/interfaces", "ids, names and couplings differ in length");
    }
    it.xyz_m = r.Matrix("/interfaces/xyz_m", k, 3);
    it.shapes = r.Matrix("/interfaces/shapes", 6 * k, d.n_modes());
    for (auto id : it.ids) {
      if (d.NodeIndex(id) >= 0) r.Fail("/interfaces/ids", "id " + std::to_string(id) + " is also a mesh node");
    }
  }
  if (ModalFingerprint(d) != d.fingerprint) {
    r.Fail("/shapes", "data do not match the stored fingerprint " + d.fingerprint + " (file edited or corrupt)");
  }
  if (r.Exists("/stiffening")) {
    ModalStiffening& st = d.stiffening;
    try {
      st.case_set = ParseCaseSet(r.AttrString("/stiffening", "case_set"));
    } catch (const InputError& e) {
      r.Fail("/stiffening", e.what());
    }
    st.cases = ReadCaseTable(r, "/stiffening/cases", d.n_modes());
    const long n_c = static_cast<long>(st.cases.size()), m = d.n_modes();
    const Eigen::MatrixXd G = r.Matrix("/stiffening/G", n_c * m, m);
    for (long c = 0; c < n_c; ++c) st.G.push_back(G.middleRows(c * m, m));
    st.elements = ReadElementTable(r, "/stiffening", true);
    st.axial_force_N = r.Matrix("/stiffening/axial_force_N", st.elements.size(), n_c);
    st.load_nodes = r.Ints("/stiffening/load_nodes");
    for (std::int64_t id : st.load_nodes) {
      if (d.PointIndex(id) < 0) r.Fail("/stiffening/load_nodes", "node " + std::to_string(id) + " is not a node of the body");
    }
    for (const LoadCase& c : st.cases) {
      if ((c.kind == CaseKind::kNodalForce || c.kind == CaseKind::kNodalMoment) && d.PointIndex(c.node_id) < 0) {
        r.Fail("/stiffening/cases", "case '" + c.Label() + "' is at a node the body does not have");
      }
    }
  }
  return d;
}

}  // namespace flexstress
