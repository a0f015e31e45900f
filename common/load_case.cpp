// Load case descriptors, case sets and time coefficients (METHOD.md §3).
#include "common/load_case.h"

#include <sstream>

#include "common/error.h"
#include "common/skew.h"

namespace flexstress {

const char* CaseSetName(CaseSet s) {
  switch (s) {
    case CaseSet::kFixed: return "fixed";
    case CaseSet::kPlanar: return "planar";
    case CaseSet::kGeneral: return "general";
  }
  return "?";
}

CaseSet ParseCaseSet(const std::string& name) {
  for (CaseSet s : {CaseSet::kFixed, CaseSet::kPlanar, CaseSet::kGeneral}) {
    if (name == CaseSetName(s)) return s;
  }
  throw InputError("unknown case set '" + name + "' (expected 'fixed', 'planar' or 'general')");
}

const char* const kRigidTermNames[12] = {"rdd_x-g_x", "rdd_y-g_y", "rdd_z-g_z", "wd_x",    "wd_y",    "wd_z",
                                         "w_x^2",     "w_y^2",     "w_z^2",     "w_x*w_y", "w_y*w_z", "w_z*w_x"};

std::string LoadCase::Label() const {
  static const char* axis = "xyz";
  // Labels name cases of files being refused too: an index out of range is named, not read past.
  const auto in = [](int i, int n) { return i >= 0 && i < n; };
  std::ostringstream out;
  const bool valid = (kind != CaseKind::kRigid || in(j, 12)) && (kind != CaseKind::kDeformation || (in(j, 3) && in(k, 3))) &&
                     ((kind != CaseKind::kNodalForce && kind != CaseKind::kNodalMoment) || in(component, 3));
  if (!valid) {
    out << "case of kind " << static_cast<int>(kind) << " with indices j = " << j << ", k = " << k << ", component = "
        << component << " (out of range)";
    return out.str();
  }
  switch (kind) {
    case CaseKind::kRigid: out << "rigid " << kRigidTermNames[j]; break;
    case CaseKind::kDeformation: out << "deform mode " << mode + 1 << " (B)_" << axis[j] << axis[k]; break;
    case CaseKind::kDeformationInPlane: out << "deform mode " << mode + 1 << " in-plane"; break;
    case CaseKind::kDeformationCross: out << "deform mode " << mode + 1 << " cross"; break;
    case CaseKind::kDeformationFixed: out << "deform mode " << mode + 1 << " fixed"; break;
    case CaseKind::kDeformationOutOfPlane: out << "deform mode " << mode + 1 << " out-of-plane"; break;
    case CaseKind::kNodalForce: out << "force node " << node_id << " f" << axis[component]; break;
    case CaseKind::kNodalMoment: out << "moment node " << node_id << " m" << axis[component]; break;
  }
  return out.str();
}

Eigen::Matrix<double, 3, 12> RigidInertiaShape(const Eigen::Vector3d& s0) {
  const double x = s0.x(), y = s0.y(), z = s0.z();
  Eigen::Matrix<double, 3, 12> R;
  R << 1, 0, 0, 0, z, -y, 0, -x, -x, y, 0, z,
       0, 1, 0, -z, 0, x, -y, 0, -y, x, z, 0,
       0, 0, 1, y, -x, 0, -z, -z, 0, 0, y, x;
  return R;
}

Eigen::Matrix<double, 12, 1> RigidInertiaCoefficients(const Eigen::Vector3d& rdd, const Eigen::Vector3d& g,
                                                      const Eigen::Vector3d& w, const Eigen::Vector3d& wd) {
  Eigen::Matrix<double, 12, 1> c;
  c << rdd - g, wd, w.x() * w.x(), w.y() * w.y(), w.z() * w.z(), w.x() * w.y(), w.y() * w.z(), w.z() * w.x();
  return c;
}

Eigen::Matrix3d DeformationInertiaMatrix(const Eigen::Vector3d& w, const Eigen::Vector3d& wd, double a, double ad,
                                         double add) {
  const Eigen::Matrix3d W = Skew(w);
  return (W * W + Skew(wd)) * a + 2.0 * W * ad + add * Eigen::Matrix3d::Identity();
}

double InertiaCaseCoefficient(const LoadCase& lc, const FrameTerms& x) {
  const bool has_mode = lc.mode >= 0 && lc.mode < x.a.size();
  const Eigen::Vector3d& w = x.w;
  switch (lc.kind) {
    case CaseKind::kRigid: return RigidInertiaCoefficients(x.rdd, x.g, w, x.wd)[lc.j];
    case CaseKind::kDeformation:
      return has_mode ? DeformationInertiaMatrix(w, x.wd, x.a[lc.mode], x.ad[lc.mode], x.add[lc.mode])(lc.j, lc.k) : 0.0;
    case CaseKind::kDeformationInPlane: return has_mode ? x.add[lc.mode] - w.z() * w.z() * x.a[lc.mode] : 0.0;
    case CaseKind::kDeformationCross: return has_mode ? x.wd.z() * x.a[lc.mode] + 2.0 * w.z() * x.ad[lc.mode] : 0.0;
    case CaseKind::kDeformationFixed:
    case CaseKind::kDeformationOutOfPlane: return has_mode ? x.add[lc.mode] : 0.0;
    case CaseKind::kNodalForce:
    case CaseKind::kNodalMoment: return 0.0;
  }
  return 0.0;
}

Eigen::MatrixXd CaseCoefficients(const std::vector<LoadCase>& cases, const BodyTrajectory& body) {
  Eigen::MatrixXd L;
  CaseCoefficients(cases, body, 0, body.rdd.rows(), L);
  return L;
}

void CaseCoefficients(const std::vector<LoadCase>& cases, const BodyTrajectory& body, long first_step, long n_steps,
                      Eigen::MatrixXd& L) {
  L.resize(static_cast<long>(cases.size()), n_steps);
  FrameTerms x;
  for (long t = first_step; t < first_step + n_steps; ++t) {
    x.rdd = body.rdd.row(t).transpose();
    x.w = body.w.row(t).transpose();
    x.wd = body.wd.row(t).transpose();
    x.g = body.g.row(t).transpose();
    x.a = body.a.row(t).transpose();
    x.ad = body.ad.row(t).transpose();
    x.add = body.add.row(t).transpose();
    for (size_t ci = 0; ci < cases.size(); ++ci) {
      const LoadCase& lc = cases[ci];
      double value = InertiaCaseCoefficient(lc, x);
      if (lc.kind == CaseKind::kNodalForce || lc.kind == CaseKind::kNodalMoment) {
        // Several joints may act on one node: their forces add.
        for (const auto& a : body.attachments) {
          if (a.node_id != lc.node_id) continue;
          value += lc.kind == CaseKind::kNodalForce ? a.force_N(t, lc.component) : a.moment_Nm(t, lc.component);
        }
      }
      L(static_cast<long>(ci), t - first_step) = value;
    }
  }
}

std::vector<LoadCase> BuildCaseSet(CaseSet set, int n_modes, bool gravity, const std::vector<std::int64_t>& load_nodes,
                                   bool moments, bool planar_model, const std::vector<bool>& out_of_plane_modes) {
  std::vector<LoadCase> cases;
  auto rigid = [&](int term) {
    LoadCase c;
    c.kind = CaseKind::kRigid;
    c.j = term;
    cases.push_back(c);
  };
  auto deform = [&](CaseKind kind, int i, int j = -1, int k = -1) {
    LoadCase c;
    c.kind = kind;
    c.mode = i;
    c.j = j;
    c.k = k;
    cases.push_back(c);
  };
  int n_dir = planar_model ? 2 : 3;
  std::vector<int> moment_axes = planar_model ? std::vector<int>{2} : std::vector<int>{0, 1, 2};
  if (set == CaseSet::kFixed) {
    if (gravity) {
      for (int k = 0; k < n_dir; ++k) rigid(k);
    }
    for (int i = 0; i < n_modes; ++i) deform(CaseKind::kDeformationFixed, i);
  } else if (set == CaseSet::kPlanar) {
    for (int k : {0, 1, 5, 8}) rigid(k);  // rdd_x-g_x, rdd_y-g_y, wd_z, w_z^2
    for (int i = 0; i < n_modes; ++i) {
      deform(CaseKind::kDeformationInPlane, i);
      deform(CaseKind::kDeformationCross, i);
      if (static_cast<size_t>(i) < out_of_plane_modes.size() && out_of_plane_modes[static_cast<size_t>(i)]) {
        deform(CaseKind::kDeformationOutOfPlane, i);
      }
    }
    n_dir = 2;
    moment_axes = {2};
  } else {
    if (planar_model) {
      throw InputError("case set 'general' needs a spatial body model (kind = 'spatial_frame'); this model is planar");
    }
    for (int k = 0; k < 12; ++k) rigid(k);
    for (int i = 0; i < n_modes; ++i) {
      for (int j = 0; j < 3; ++j) {
        for (int k = 0; k < 3; ++k) deform(CaseKind::kDeformation, i, j, k);
      }
    }
  }
  for (std::int64_t node : load_nodes) {
    for (int d = 0; d < n_dir; ++d) {
      LoadCase c;
      c.kind = CaseKind::kNodalForce;
      c.node_id = node;
      c.component = d;
      cases.push_back(c);
    }
    if (moments) {
      for (int d : moment_axes) {
        LoadCase c;
        c.kind = CaseKind::kNodalMoment;
        c.node_id = node;
        c.component = d;
        cases.push_back(c);
      }
    }
  }
  return cases;
}

}  // namespace flexstress
