// The quasi-static load cases of METHOD.md §3 and their time coefficients. fea builds the nodal
// load of each case from its descriptor; recover evaluates the coefficient of each case from a
// trajectory. Both sides use the definitions in this one file.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/trajectory_file.h"

namespace flexstress {

/// The case sets of METHOD.md §3.
enum class CaseSet {
  kFixed,    ///< ground-fixed body: deformation inertia add_i (and gravity), forces
  kPlanar,   ///< motion in x-y: 4 rigid, 2 per mode, in-plane forces
  kGeneral,  ///< 12 rigid, 9 per mode, 3 forces (and moments) per node
};
const char* CaseSetName(CaseSet s);  ///< "fixed", "planar", "general"
/// @throws InputError for a name that is none of them.
CaseSet ParseCaseSet(const std::string& name);

enum class CaseKind : int {
  kRigid = 0,             ///< rigid inertia term k (0..11) of METHOD.md §3, load -m_p R(s0_p)[:,k]
  kDeformation = 1,       ///< general deformation inertia (mode i, direction j, shape component k)
  kDeformationInPlane = 2,  ///< planar: load -m_p phi_i(p), coefficient add_i - w_z^2 a_i
  kDeformationCross = 3,    ///< planar: load -m_p J phi_i(p), coefficient wd_z a_i + 2 w_z ad_i
  kDeformationFixed = 4,    ///< ground-fixed body: load -m_p phi_i(p), coefficient add_i
  kNodalForce = 5,        ///< unit force at a node in body-frame direction `component` (0..2)
  kNodalMoment = 6,       ///< unit moment at a node about body-frame axis `component` (0..2)
  /// planar, solids: load -m_p (0, 0, phi_i(p)_z), coefficient add_i: the inertia of the motion
  /// across the plane that in-plane modes of a solid carry (Poisson contraction of its thickness)
  kDeformationOutOfPlane = 7,
};
inline constexpr int kLastCaseKind = 7;

struct LoadCase {
  CaseKind kind = CaseKind::kRigid;
  int mode = -1;                 ///< deformation cases: mode index (0-based)
  int j = -1;                    ///< rigid: term index 0..11; general deformation: load direction
  int k = -1;                    ///< general deformation: mode-shape component
  std::int64_t node_id = -1;     ///< force/moment cases
  int component = -1;            ///< force/moment cases: 0, 1, 2 = x, y, z

  /// Human-readable, e.g. "rigid wd_z", "deform mode 2 (B)_xy", "force node 11 fy".
  std::string Label() const;
};

/// Names of the 12 rigid terms c_k of METHOD.md §3.
extern const char* const kRigidTermNames[12];

/// R(s0) of METHOD.md §3: rigid inertia plus gravity on a node is -m_p R(s0) c(t).
Eigen::Matrix<double, 3, 12> RigidInertiaShape(const Eigen::Vector3d& s0_m);

/// The 12 coefficients c = [rdd-g, wd, w_x^2, w_y^2, w_z^2, w_x w_y, w_y w_z, w_z w_x].
Eigen::Matrix<double, 12, 1> RigidInertiaCoefficients(const Eigen::Vector3d& rdd, const Eigen::Vector3d& g,
                                                      const Eigen::Vector3d& w, const Eigen::Vector3d& wd);

/// B_i = (W W + Wd) a_i + 2 W ad_i + add_i I (METHOD.md §3).
Eigen::Matrix3d DeformationInertiaMatrix(const Eigen::Vector3d& w, const Eigen::Vector3d& wd, double a, double ad,
                                         double add);

/// The METHOD.md §3 terms of one body at one instant, body frame (the units of BodyTrajectory).
struct FrameTerms {
  Eigen::Vector3d rdd = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero(), wd = Eigen::Vector3d::Zero(),
                  g = Eigen::Vector3d::Zero();
  Eigen::VectorXd a, ad, add;  ///< (m) modal coordinates and rates
};

/// The time coefficient l_c of an inertia case (rigid or deformation) at one instant; 0 for a
/// force or moment case (its coefficient is the attachment force, which the caller has) and for a
/// deformation case of a mode beyond the m of `x`. The one definition that recover (over a
/// trajectory) and sim (inside its residual, for stiffened bodies) both call.
double InertiaCaseCoefficient(const LoadCase& c, const FrameTerms& x);

/// Coefficients of all `cases` at all steps of `body`: (n_cases x n_t). Cases whose mode index
/// is >= the body's modes get coefficient 0 (the simulation did not use that mode).
Eigen::MatrixXd CaseCoefficients(const std::vector<LoadCase>& cases, const BodyTrajectory& body);
/// The same for the steps [first_step, first_step + n_steps) into `L` (n_cases x n_steps), which
/// is resized only when its shape changes (recover reuses it chunk after chunk).
void CaseCoefficients(const std::vector<LoadCase>& cases, const BodyTrajectory& body, long first_step, long n_steps,
                      Eigen::MatrixXd& L);

/// The cases of `set`: `gravity` adds the translational rigid cases to the fixed set; force (and
/// with `moments`, moment) cases for each load node. `planar_model`: the body model has in-plane
/// DOFs only (x, y, rz), so the fixed set keeps in-plane directions only, and the general set is
/// refused. `out_of_plane_modes` (one flag per mode, or empty): the modes that move across the
/// plane too (solids, spatial frames bent out of it: fea::ModesLeaveThePlane); the planar set has
/// a third case for each of them, for that motion's inertia (kDeformationOutOfPlane).
/// @throws InputError for a general set on a planar model.
std::vector<LoadCase> BuildCaseSet(CaseSet set, int n_modes, bool gravity, const std::vector<std::int64_t>& load_nodes,
                                   bool moments, bool planar_model, const std::vector<bool>& out_of_plane_modes = {});

}  // namespace flexstress
