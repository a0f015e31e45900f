// Trajectory file reading and writing.
#include "common/trajectory_file.h"

#include <cmath>

#include <Eigen/Dense>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/format.h"
#include "common/h5_file.h"
#include "common/id_index.h"
#include "common/trajectory_csv.h"

namespace flexstress {

const char* BodyTrajectory::kind() const { return nodal_beam() ? "nodal_beam" : n_modes() > 0 ? "flexible" : "rigid"; }

const BodyTrajectory& TrajectoryData::Body(const std::string& name, const std::string& file) const {
  std::string names;
  for (const auto& b : bodies) {
    if (b.name == name) return b;
    names += (names.empty() ? "" : ", ") + b.name;
  }
  throw InputError(file + ": no body '" + name + "' in the trajectory (bodies: " + names + ")");
}

namespace {

// A spatial nodal beam's rotations: unit node quaternions at every step (sim writes them
// normalised; a zero or damaged one would silently become some rotation) and element axes that
// are rotations, and a positive torsional stiffness.
void ValidateSpatialNodalBeam(const NodalBeamStates& nb, const Eigen::VectorXd& time_s, const std::string& where) {
  for (long k = 0; k < nb.q.rows(); ++k) {
    for (int i = 0; i < nb.n_nodes(); ++i) {
      const double norm = nb.q.row(k).segment<4>(7 * i + 3).norm();
      if (std::abs(norm - 1.0) > 1e-6) {
        throw InputError(where + "node_q: the quaternion of node " + std::to_string(nb.node_ids[static_cast<size_t>(i)]) +
                         " at step " + std::to_string(k) + " (t = " + FormatNumber(time_s[k], "%.9g") + " s) has length " +
                         FormatNumber(norm, "%.9g") + ", expected a unit quaternion");
      }
    }
  }
  for (long e = 0; e < nb.element_axes.rows(); ++e) {
    const std::string id = std::to_string(nb.elements.ids[static_cast<size_t>(e)]);
    for (int end = 0; end < 2; ++end) {
      Eigen::Matrix3d A;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) A(r, c) = nb.element_axes(e, 9 * end + 3 * r + c);
      }
      if (!A.allFinite() || (A.transpose() * A - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
          A.determinant() < 0) {
        throw InputError(where + "element_axes of element " + id + " (" + (end == 0 ? "node a" : "node b") +
                         "): not a rotation (orthonormal, right-handed)");
      }
    }
    if (!(nb.element_GJ_Nm2[e] > 0) || !std::isfinite(nb.element_GJ_Nm2[e])) {
      throw InputError(where + "element_GJ_Nm2 of element " + id + " must be > 0 and finite, got " +
                       FormatNumber(nb.element_GJ_Nm2[e], "%g"));
    }
  }
}

}  // namespace

void ValidateTrajectory(const TrajectoryData& t, const std::string& file) {
  const long n = t.time_s.size();
  if (n < 1) throw InputError(file + ": trajectory has no time steps");
  for (long k = 1; k < n; ++k) {
    if (!(t.time_s[k] > t.time_s[k - 1])) {
      throw InputError(file + ": time_s must increase strictly (step " + std::to_string(k) + ")");
    }
  }
  auto check = [&](const Eigen::MatrixXd& m, long cols, const std::string& what) {
    if (m.rows() != n || m.cols() != cols) {
      throw InputError(file + ": " + what + ": expected shape (" + std::to_string(n) + " x " + std::to_string(cols) +
                       "), got (" + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) + ")");
    }
    if (!m.allFinite()) {
      for (long k = 0; k < m.rows(); ++k) {
        for (long c = 0; c < m.cols(); ++c) {
          if (!std::isfinite(m(k, c))) {
            throw InputError(file + ": " + what + ": non-finite value " + FormatNumber(m(k, c), "%g") + " at step " +
                             std::to_string(k) + " (t = " + FormatNumber(t.time_s[k], "%.9g") + " s), column " +
                             std::to_string(c));
          }
        }
      }
    }
  };
  for (const auto& b : t.bodies) {
    const std::string p = "body '" + b.name + "' ";
    for (const auto& a : b.attachments) {
      check(a.force_N, 3, p + "attachment '" + a.name + "' force_N");
      check(a.moment_Nm, 3, p + "attachment '" + a.name + "' moment_Nm");
    }
    if (b.nodal_beam()) {
      const NodalBeamStates& nb = b.nodal;
      check(nb.q, static_cast<long>(nb.coordinates_per_node()) * nb.n_nodes(), p + "node_q");
      check(nb.v, static_cast<long>(nb.velocities_per_node()) * nb.n_nodes(), p + "node_v");
      const long n_el = nb.elements.size();
      const Eigen::MatrixXd& frames = nb.spatial ? nb.element_axes : nb.element_angles_rad;
      if (nb.elements.length_m.size() != n_el || nb.element_node_a.size() != static_cast<size_t>(n_el) ||
          nb.element_node_b.size() != static_cast<size_t>(n_el) || frames.rows() != n_el ||
          frames.cols() != (nb.spatial ? 18 : 2) || (nb.spatial && nb.element_GJ_Nm2.size() != n_el)) {
        throw InputError(file + ": " + p + "element tables need " + std::to_string(n_el) + " rows each" +
                         (nb.spatial ? " (element_axes 18 columns, element_GJ_Nm2 one value per element)"
                                     : " (element_angles_rad 2 columns)"));
      }
      if (nb.spatial) ValidateSpatialNodalBeam(nb, t.time_s, file + ": " + p);
      for (long e = 0; e < n_el; ++e) {
        for (std::int64_t id : {nb.element_node_a[static_cast<size_t>(e)], nb.element_node_b[static_cast<size_t>(e)]}) {
          if (IndexOfId(nb.node_ids, id) < 0) {
            throw InputError(file + ": " + p + "element " + std::to_string(nb.elements.ids[static_cast<size_t>(e)]) +
                             " names node " + std::to_string(id) + ", which the body does not have");
          }
        }
        if (!(nb.elements.length_m[e] > 0)) throw InputError(file + ": " + p + "element lengths must be > 0");
      }
      for (const auto& a : b.attachments) {
        if (IndexOfId(nb.node_ids, a.node_id) < 0) {
          throw InputError(file + ": " + p + "attachment '" + a.name + "' is at node " + std::to_string(a.node_id) +
                           ", which the body does not have");
        }
      }
      continue;
    }
    for (auto [m, what] : {std::pair{&b.rdd, "rdd"}, {&b.w, "w"}, {&b.wd, "wd"}, {&b.g, "g"}}) check(*m, 3, p + what);
    const long m = b.a.cols();
    check(b.a, m, p + "a");
    check(b.ad, m, p + "ad");
    check(b.add, m, p + "add");
    if (b.damping_ratio.size() != m || b.omega_rad_s.size() != m) {
      throw InputError(file + ": " + p + "damping_ratio and omega_rad_s need " + std::to_string(m) + " entries");
    }
    if (b.rd.size()) check(b.rd, 3, p + "rd");
    if (b.position_m.size()) check(b.position_m, 3, p + "position_m");
    if (b.orientation.size()) check(b.orientation, 4, p + "orientation");
  }
}

void WriteTrajectoryFile(const std::string& path, const TrajectoryData& t, const Provenance& p) {
  ValidateTrajectory(t, path);
  AtomicOutput out(path);
  {
    H5Writer w(out.temp_path());
    WriteHeader(w, kTrajectorySchema, kTrajectorySchemaVersion, p);
    w.Attr("/", "motion", t.motion);
    w.Vector("/time_s", t.time_s, "s");
    w.Group("/bodies");
    for (const auto& b : t.bodies) {
      const std::string g = "/bodies/" + b.name;
      w.Group(g);
      w.Attr(g, "kind", b.kind());
      w.Attr(g, "fingerprint", b.fingerprint);
      w.AttrInt(g, "stiffened", b.stiffened ? 1 : 0);
      if (b.nodal_beam()) {
        const NodalBeamStates& nb = b.nodal;
        w.Attr(g, "model_hash", nb.model_hash);
        w.Ints(g + "/node_ids", nb.node_ids);
        w.Attr(g, "layout", nb.spatial ? "spatial" : "planar");
        if (nb.spatial) {
          w.Matrix(g + "/node_q", nb.q, "m, m, m, unit quaternion w, x, y, z (node frame -> inertial) per node");
          w.Matrix(g + "/node_v", nb.v, "m/s (inertial), rad/s (node frame) per node");
        } else {
          w.Matrix(g + "/node_q", nb.q, "m, m, rad per node (x, y, frame angle), inertial");
          w.Matrix(g + "/node_v", nb.v, "m/s, m/s, rad/s per node");
        }
        WriteElementTable(w, g, nb.elements);
        w.Ints(g + "/element_node_a", nb.element_node_a);
        w.Ints(g + "/element_node_b", nb.element_node_b);
        if (nb.spatial) {
          w.Matrix(g + "/element_axes", nb.element_axes, "element axes at rest in node a's then b's frame, row-major");
          w.Vector(g + "/element_GJ_Nm2", nb.element_GJ_Nm2, "N m^2");
        } else {
          w.Matrix(g + "/element_angles_rad", nb.element_angles_rad, "rad");
        }
      } else {
        if (b.rd.size()) w.Matrix(g + "/rd", b.rd, "m/s");
        w.Matrix(g + "/rdd", b.rdd, "m/s^2");
        w.Matrix(g + "/w", b.w, "rad/s");
        w.Matrix(g + "/wd", b.wd, "rad/s^2");
        w.Matrix(g + "/g", b.g, "m/s^2");
        w.Matrix(g + "/a", b.a, "sqrt(kg) m");
        w.Matrix(g + "/ad", b.ad, "sqrt(kg) m/s");
        w.Matrix(g + "/add", b.add, "sqrt(kg) m/s^2");
        w.Vector(g + "/damping_ratio", b.damping_ratio, "1");
        w.Vector(g + "/omega_rad_s", b.omega_rad_s, "rad/s");
      }
      w.Group(g + "/attachments");
      for (const auto& a : b.attachments) {
        const std::string ag = g + "/attachments/" + a.name;
        w.Group(ag);
        w.AttrInt(ag, "node_id", a.node_id);
        w.Matrix(ag + "/force_N", a.force_N, "N");
        w.Matrix(ag + "/moment_Nm", a.moment_Nm, "N m");
      }
      if (b.position_m.size()) w.Matrix(g + "/position_m", b.position_m, "m");
      if (b.orientation.size()) w.Matrix(g + "/orientation", b.orientation, "1");
    }
    if (t.position_residual.size() || t.energy_J.size()) {
      w.Group("/diagnostics");
      if (t.position_residual.size()) w.Vector("/diagnostics/position_residual", t.position_residual, "m or rad");
      if (t.velocity_residual.size()) w.Vector("/diagnostics/velocity_residual", t.velocity_residual, "m/s or rad/s");
      if (t.energy_J.size()) w.Matrix("/diagnostics/energy_J", t.energy_J, "J");
    }
    w.Close();
  }
  out.Commit();
}

TrajectoryData ReadTrajectoryFile(const std::string& path) {
  H5Reader r(path);
  r.RequireSchema(kTrajectorySchema, kTrajectorySchemaVersion);
  TrajectoryData t;
  t.motion = r.AttrString("/", "motion");
  t.time_s = r.Vector("/time_s");
  const long n = t.time_s.size();
  for (const auto& name : r.Members("/bodies")) {
    const std::string g = "/bodies/" + name;
    BodyTrajectory b;
    b.name = name;
    b.fingerprint = r.AttrString(g, "fingerprint");
    b.stiffened = r.HasAttr(g, "stiffened") && r.AttrInt(g, "stiffened") != 0;
    const std::string kind = r.AttrString(g, "kind");
    if (kind == "nodal_beam") {
      NodalBeamStates& nb = b.nodal;
      nb.model_hash = r.AttrString(g, "model_hash");
      nb.node_ids = r.Ints(g + "/node_ids");
      if (nb.node_ids.empty()) r.Fail(g + "/node_ids", "a nodal beam needs nodes");
      // Files written before spatial nodal beams have no layout: planar.
      const std::string layout = r.HasAttr(g, "layout") ? r.AttrString(g, "layout") : "planar";
      if (layout != "planar" && layout != "spatial") r.Fail(g, "layout is '" + layout + "', expected planar or spatial");
      nb.spatial = layout == "spatial";
      nb.q = r.Matrix(g + "/node_q", n, static_cast<long>(nb.coordinates_per_node()) * nb.n_nodes());
      nb.v = r.Matrix(g + "/node_v", n, static_cast<long>(nb.velocities_per_node()) * nb.n_nodes());
      nb.elements = ReadElementTable(r, g, true);
      const long n_el = nb.elements.size();
      nb.element_node_a = r.Ints(g + "/element_node_a", n_el);
      nb.element_node_b = r.Ints(g + "/element_node_b", n_el);
      if (nb.spatial) {
        nb.element_axes = r.Matrix(g + "/element_axes", n_el, 18);
        nb.element_GJ_Nm2 = r.Vector(g + "/element_GJ_Nm2", n_el);
      } else {
        nb.element_angles_rad = r.Matrix(g + "/element_angles_rad", n_el, 2);
      }
    } else if (kind == "rigid" || kind == "flexible") {
      if (r.Exists(g + "/rd")) b.rd = r.Matrix(g + "/rd", n, 3);  // optional: absent before it was stored
      b.rdd = r.Matrix(g + "/rdd", n, 3);
      b.w = r.Matrix(g + "/w", n, 3);
      b.g = r.Matrix(g + "/g", n, 3);
      b.a = r.Matrix(g + "/a", n);
      const long m = b.a.cols();
      if (m > 0 && b.fingerprint.empty()) {
        r.Fail(g, "attribute 'fingerprint' is empty, but the body has " + std::to_string(m) +
                      " modal coordinates: copy the fingerprint of the modes file (h5dump -a /fingerprint modes.h5)");
      }
      // wd, ad and add may be left out by other programs: derived from w and a below, with a warning.
      const bool have_wd = r.Exists(g + "/wd"), have_ad = m == 0 || r.Exists(g + "/ad");
      const bool have_add = m == 0 || r.Exists(g + "/add");
      if (have_wd) b.wd = r.Matrix(g + "/wd", n, 3);
      b.ad = have_ad && m > 0 ? r.Matrix(g + "/ad", n, m) : Eigen::MatrixXd(n, m);
      b.add = have_add && m > 0 ? r.Matrix(g + "/add", n, m) : Eigen::MatrixXd(n, m);
      b.damping_ratio = r.Vector(g + "/damping_ratio", m);
      b.omega_rad_s = r.Vector(g + "/omega_rad_s", m);
      DeriveMissingRates(t.time_s, path, "datasets", !have_wd, !have_ad, !have_add, &b);
    } else {
      r.Fail(g, "kind is '" + kind + "', expected rigid, flexible or nodal_beam");
    }
    for (const auto& an : r.Members(g + "/attachments")) {
      const std::string ag = g + "/attachments/" + an;
      Attachment a;
      a.name = an;
      a.node_id = r.AttrInt(ag, "node_id");
      a.force_N = r.Matrix(ag + "/force_N", n, 3);
      a.moment_Nm = r.Matrix(ag + "/moment_Nm", n, 3);
      b.attachments.push_back(std::move(a));
    }
    if (r.Exists(g + "/position_m")) b.position_m = r.Matrix(g + "/position_m", n, 3);
    if (r.Exists(g + "/orientation")) b.orientation = r.Matrix(g + "/orientation", n, 4);
    t.bodies.push_back(std::move(b));
  }
  if (r.Exists("/diagnostics/position_residual")) t.position_residual = r.Vector("/diagnostics/position_residual", n);
  if (r.Exists("/diagnostics/velocity_residual")) t.velocity_residual = r.Vector("/diagnostics/velocity_residual", n);
  if (r.Exists("/diagnostics/energy_J")) t.energy_J = r.Matrix("/diagnostics/energy_J", n, 3);
  ValidateTrajectory(t, path);
  return t;
}

}  // namespace flexstress
