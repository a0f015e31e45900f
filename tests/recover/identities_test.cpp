// METHOD.md §6 identities: (1) superposition equals a per-step direct static solve of the full
// nodal load, (3) with all modes MAM equals MDM, (4) planar and general case sets agree on a
// planar scene, (5) two different determinate supports give the same stress.
#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "common/error.h"
#include "common/influence_file.h"
#include "common/modes_file.h"
#include "common/toml_table.h"
#include "fem/body_model.h"
#include "fea/fea_run.h"
#include "fem/assembly.h"
#include "fem/static_solver.h"
#include "recover/point_weights.h"
#include "recover/superposition.h"
#include "sim/run/sim_run.h"
#include "tests/support/test_support.h"

namespace flexstress {
namespace {

using testing::RandomTrajectory;
using testing::TempDir;

std::string Model(const std::string& kind, int elements, int modes, const std::string& case_set,
                  const std::string& supports, const std::string& load_nodes, const std::string& influence_extra = "") {
  return "[body]\nname = \"link\"\nkind = \"" + kind +
         "\"\n[material]\nE_Pa = 71e9\nrho_kg_m3 = 2711\n[section]\nshape = \"rectangle\"\nb_m = 0.012\nh_m = 0.006\n"
         "[mesh]\nline = { from_m = [0,0,0], to_m = [0.28,0,0], elements = " +
         std::to_string(elements) + " }\n" + supports + "[modes]\ncount = " + std::to_string(modes) +
         "\n[influence]\ncase_set = \"" + case_set + "\"\nload_nodes = " + load_nodes + "\n" + influence_extra;
}

const char* kPinRoller = "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\"]\n[[supports]]\nnode = 9\ndofs = [\"uy\"]\n";

struct Body {
  fem::BodyModel model;
  ModesData modes;
  InfluenceData influence;
};

Body Build(const TempDir& dir, const std::string& name, const std::string& toml,
           const std::string& modes_from = "") {
  const std::string model_path = dir.path(name + ".toml");
  testing::WriteText(model_path, toml);
  Body b;
  b.model = fem::LoadBodyModel(model_path);
  const std::string modes_path = modes_from.empty() ? dir.path(name + "_modes.h5") : modes_from;
  if (modes_from.empty()) fea::RunModes({model_path, modes_path, -1, true, {}});
  fea::RunInfluence({model_path, modes_path, dir.path(name + "_infl.h5"), true, {}});
  b.modes = ReadModesFile(modes_path);
  b.influence = ReadInfluenceFile(dir.path(name + "_infl.h5"));
  return b;
}


// Full nodal load at step t written from the physics (cross products), not from the case tables.
Eigen::VectorXd DirectLoad(const fem::BodyModel& m, const ModesData& modes, const BodyTrajectory& b, long t) {
  const int nd = m.dofs_per_node(), n_trans = m.planar() ? 2 : 3;
  Eigen::VectorXd F = Eigen::VectorXd::Zero(m.n_dofs());
  const Eigen::Vector3d rdd = b.rdd.row(t), g = b.g.row(t), w = b.w.row(t), wd = b.wd.row(t);
  for (int p = 0; p < m.n_nodes(); ++p) {
    const Eigen::Vector3d s0 = m.mesh.node_xyz_m.row(p);
    Eigen::Vector3d acc = rdd - g + wd.cross(s0) + w.cross(w.cross(s0));
    for (int i = 0; i < b.n_modes(); ++i) {
      const Eigen::Vector3d phi = modes.Translation(i, p);
      acc += (w.cross(w.cross(phi)) + wd.cross(phi)) * b.a(t, i) + 2.0 * w.cross(phi) * b.ad(t, i) + phi * b.add(t, i);
    }
    const Eigen::Vector3d f = -modes.node_mass_kg[p] * acc;
    for (int d = 0; d < n_trans; ++d) F[p * nd + d] += f[d];
  }
  for (const auto& a : b.attachments) {
    const int p = m.mesh.NodeIndex(a.node_id);
    for (int d = 0; d < n_trans; ++d) F[p * nd + d] += a.force_N(t, d);
  }
  return F;
}

Eigen::MatrixXd DirectStress(const fem::BodyModel& m, const ModesData& modes, const BodyTrajectory& b,
                             const Eigen::MatrixXd& G) {
  const fem::StaticSolver solver(m);  // factor once
  Eigen::MatrixXd F(m.n_dofs(), b.rdd.rows());
  for (long t = 0; t < b.rdd.rows(); ++t) F.col(t) = DirectLoad(m, modes, b, t);
  return (G * fem::EndResultants(m, solver.Displacements(F))).transpose();
}

std::vector<StressPoint> Points(bool spatial) {
  std::vector<StressPoint> pts;
  int k = 0;
  for (std::int64_t e : {1, 4, 5, 8}) {
    StressPoint p;
    p.name = "p" + std::to_string(k++);
    p.body = "link";
    p.element_id = e;
    p.xi = 0.3;
    p.explicit_offset = true;
    p.y_m = 0.003;
    p.z_m = spatial ? -0.006 : 0.0;
    pts.push_back(p);
  }
  return pts;
}

void ExpectSuperpositionEqualsDirect(const Body& b, const BodyTrajectory& traj, std::vector<StressPoint> pts) {
  const Eigen::MatrixXd G = recover::PointWeights(b.influence.elements, pts, "points");
  const Eigen::MatrixXd mam = recover::Superpose(b.influence, traj, G).mam_Pa;
  const Eigen::MatrixXd direct = DirectStress(b.model, b.modes, traj, G);
  EXPECT_TRUE(testing::MatricesNear(mam, direct, 1e-10, direct.cwiseAbs().maxCoeff()));
}

// Identity 1 on the planar case set (tolerance 1e-10 of the peak stress: both sides are one
// CHOLMOD factorisation and a few hundred flops per entry).
TEST(Identities, SuperpositionEqualsDirectSolvePlanar) {
  TempDir dir;
  const Body b = Build(dir, "planar", Model("planar_frame", 8, 4, "planar", kPinRoller, "[1, 9, 5]"));
  const BodyTrajectory traj = RandomTrajectory(b.modes, true, {0, 1, 2, 3}, {1, 9, 5}, 25, 1);
  ExpectSuperpositionEqualsDirect(b, traj, Points(false));
}

// The stiffened quasi-static problem solved directly on the full mesh, per step: the axial force
// from the linear response to the full load (written from the physics, as DirectLoad), its
// geometric stiffness assembled, and (K + K_sigma) u = F solved densely on the free dofs.
Eigen::MatrixXd DirectStiffenedStress(const fem::BodyModel& m, const ModesData& modes, const BodyTrajectory& b,
                                      const Eigen::MatrixXd& G) {
  const fem::StaticSolver solver(m);
  const fem::DofMap& map = solver.dof_map();
  const Eigen::MatrixXd K = Eigen::MatrixXd(fem::FreeBlock(solver.stiffness(), map));
  Eigen::MatrixXd out(b.rdd.rows(), G.rows());
  for (long t = 0; t < b.rdd.rows(); ++t) {
    const Eigen::VectorXd F = DirectLoad(m, modes, b, t);
    const Eigen::MatrixXd Ks = Eigen::MatrixXd(fem::FreeBlock(fem::AssembleGeometricStiffness(m, solver.Displacements(F)), map));
    const Eigen::VectorXd uf = (K + Ks).ldlt().solve(map.ReduceLoads(F));
    const Eigen::VectorXd u = map.Expand(uf);
    out.row(t) = (G * fem::EndResultants(m, u)).transpose();
  }
  return out;
}

// Stiffened MAM against the direct stiffened solve. With all modes of a small model the Ritz
// basis spans every free dof, so the two agree to round-off (tolerance 1e-6 of the peak, the
// issue's; measured 1.4e-13). On a fine mesh with 4 modes the basis is a true reduction (37
// vectors for 240 free dofs): the error is that of the second-order basis, measured 9.7e-6 of the
// peak against a stiffening effect of 4.4 % (docs/stiffening.md); tolerance 3e-5.
TEST(Identities, StiffenedMamEqualsDirectStiffenedSolve) {
  TempDir dir;
  struct Case {
    int elements, modes;
    double tolerance;
  };
  for (const Case c : {Case{8, 15, 1e-6}, Case{80, 4, 3e-5}}) {
    const std::string last = std::to_string(c.elements + 1);
    const std::string supports = "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\"]\n[[supports]]\nnode = " + last +
                                 "\ndofs = [\"uy\"]\n";
    const Body b = Build(dir, "link" + std::to_string(c.elements),
                         Model("planar_frame", c.elements, c.modes, "planar", supports, "[1, " + last + "]"));
    ASSERT_FALSE(b.influence.stiffened.empty());
    std::vector<int> modes;
    for (int i = 0; i < c.modes; ++i) modes.push_back(i);
    const BodyTrajectory traj = RandomTrajectory(b.modes, true, modes, {1, c.elements + 1}, 15, 7);
    std::vector<StressPoint> pts;
    for (std::int64_t e : {1, c.elements / 2, c.elements}) {
      StressPoint p;
      p.name = "e" + std::to_string(e);
      p.body = "link";
      p.element_id = e;
      p.xi = 0.5;
      p.explicit_offset = true;
      p.y_m = 0.003;
      pts.push_back(p);
    }
    const Eigen::MatrixXd G = recover::PointWeights(b.influence.elements, pts, "points");
    const Eigen::MatrixXd kg = recover::StiffenedMam(b.influence, "i.h5", traj, G, Eigen::VectorXd::LinSpaced(15, 0, 1));
    const Eigen::MatrixXd direct = DirectStiffenedStress(b.model, b.modes, traj, G);
    const Eigen::MatrixXd linear = recover::Superpose(b.influence, traj, G).mam_Pa;
    const double peak = direct.cwiseAbs().maxCoeff();
    std::printf("stiffened MAM, %d elements, %d modes, basis %d of %d candidates: vs direct %.2e, linear MAM vs direct %.2e "
                "of the peak\n", c.elements, c.modes, b.influence.stiffened.size(), b.influence.stiffened.n_candidates,
                (kg - direct).cwiseAbs().maxCoeff() / peak, (linear - direct).cwiseAbs().maxCoeff() / peak);
    EXPECT_TRUE(testing::MatricesNear(kg, direct, c.tolerance, peak)) << c.elements << " elements";
    EXPECT_GT((linear - direct).cwiseAbs().maxCoeff() / peak, 100 * c.tolerance);  // the stiffening is not negligible
  }
}

// Identity 1 on the general (12 + 9 per mode) case set of a spatial frame.
TEST(Identities, SuperpositionEqualsDirectSolveGeneral) {
  TempDir dir;
  const std::string supports =
      "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\", \"uz\", \"rx\"]\n[[supports]]\nnode = 9\ndofs = [\"uy\", \"uz\"]\n";
  const Body b = Build(dir, "spatial", Model("spatial_frame", 8, 6, "general", supports, "[1, 9, 3]"));
  const BodyTrajectory traj = RandomTrajectory(b.modes, false, {0, 1, 2, 3, 4, 5}, {1, 9, 3}, 20, 2);
  ExpectSuperpositionEqualsDirect(b, traj, Points(true));
}

// Identity 4: the planar set (4 + 2 per mode) and the general set (12 + 9 per mode) of the same
// spatial model give the same stress on a planar motion with in-plane modes (1e-9 relative).
TEST(Identities, PlanarAndGeneralCaseSetsAgreeOnPlanarScene) {
  TempDir dir;
  const std::string supports =
      "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\", \"uz\", \"rx\"]\n[[supports]]\nnode = 9\ndofs = [\"uy\", \"uz\"]\n";
  const Body general = Build(dir, "general", Model("spatial_frame", 8, 8, "general", supports, "[1, 9]"));
  const Body planar = Build(dir, "planar", Model("spatial_frame", 8, 8, "planar", supports, "[1, 9]"),
                            dir.path("general_modes.h5"));
  std::vector<int> in_plane;
  for (int i = 0; i < general.modes.n_modes(); ++i) {
    double out = 0;
    for (int p = 0; p < general.modes.n_nodes(); ++p) out = std::max(out, std::abs(general.modes.Translation(i, p).z()));
    if (out < 1e-12) in_plane.push_back(i);
  }
  ASSERT_GE(in_plane.size(), 3u);
  const BodyTrajectory traj = RandomTrajectory(general.modes, true, in_plane, {1, 9}, 20, 3);
  auto pts = Points(false);
  const Eigen::MatrixXd G = recover::PointWeights(general.influence.elements, pts, "points");
  const Eigen::MatrixXd a = recover::Superpose(general.influence, traj, G).mam_Pa;
  const Eigen::MatrixXd b = recover::Superpose(planar.influence, traj, G).mam_Pa;
  EXPECT_EQ(general.influence.cases.size(), 12u + 9u * 8u + 2u * 3u);
  // A third planar case for each mode bent out of the plane (zero in this in-plane trajectory).
  EXPECT_EQ(planar.influence.cases.size(), 4u + 2u * 8u + (8u - in_plane.size()) + 2u * 2u);
  EXPECT_TRUE(testing::MatricesNear(a, b, 1e-9, a.cwiseAbs().maxCoeff()));
}

// Identity 5: with a self-equilibrated load (joint forces chosen to balance the inertia loads),
// pin + roller and a clamp at one end give the same stress (1e-9 relative), and the equilibrium
// residual of METHOD.md §4 vanishes for both.
TEST(Identities, DeterminateSupportsGiveSameStress) {
  TempDir dir;
  const Body pin = Build(dir, "pin", Model("planar_frame", 8, 4, "planar", kPinRoller, "[1, 9]"));
  // Same modes (pinned-pinned); static cases clamped at node 1 instead of pin + roller.
  const Body clamp = Build(dir, "clamp",
                           Model("planar_frame", 8, 4, "planar", kPinRoller, "[1, 9]",
                                 "[[influence.supports]]\nnode = 1\ndofs = [\"ux\", \"uy\", \"rz\"]\n"),
                           dir.path("pin_modes.h5"));
  BodyTrajectory traj = RandomTrajectory(pin.modes, true, {0, 1, 2, 3}, {1, 9}, 15, 4);
  // Balance: sum of forces and moment about node 1 (the origin) of inertia loads + joint forces = 0.
  for (auto& a : traj.attachments) a.force_N.setZero();
  const double x9 = pin.model.mesh.node_xyz_m(8, 0);
  for (long t = 0; t < traj.rdd.rows(); ++t) {
    const Eigen::VectorXd F = DirectLoad(pin.model, pin.modes, traj, t);
    Eigen::Vector2d net = Eigen::Vector2d::Zero();
    double moment = 0;
    for (int p = 0; p < pin.model.n_nodes(); ++p) {
      net += F.segment<2>(3 * p);
      moment += pin.model.mesh.node_xyz_m(p, 0) * F[3 * p + 1] - pin.model.mesh.node_xyz_m(p, 1) * F[3 * p];
    }
    const Eigen::Vector2d f9(0.0, -moment / x9);
    traj.attachments[1].force_N.row(t).head<2>() = f9;
    traj.attachments[0].force_N.row(t).head<2>() = -net - f9;
  }
  auto pts = Points(false);
  const Eigen::MatrixXd G = recover::PointWeights(pin.influence.elements, pts, "points");
  const recover::BodyStress a = recover::Superpose(pin.influence, traj, G);
  const recover::BodyStress b = recover::Superpose(clamp.influence, traj, G);
  EXPECT_TRUE(testing::MatricesNear(a.mam_Pa, b.mam_Pa, 1e-9, a.mam_Pa.cwiseAbs().maxCoeff()));
  EXPECT_LT(a.equilibrium_residual, 1e-10);
  EXPECT_LT(b.equilibrium_residual, 1e-10);
  // A load that is not balanced shows up in the residual.
  traj.attachments[1].force_N.col(1).array() += 50.0;
  EXPECT_GT(recover::Superpose(pin.influence, traj, G).equilibrium_residual, 1e-3);
}

// recover refuses a trajectory whose terms the influence cannot carry, instead of dropping them.
TEST(Compatibility, UncoveredForcesAndOutOfPlaneMotionAreRejected) {
  TempDir dir;
  const Body b = Build(dir, "planar", Model("planar_frame", 8, 2, "planar", kPinRoller, "[1, 9]"));
  auto message = [&](const BodyTrajectory& traj) {
    try {
      recover::CheckCompatible(traj, "t.h5", b.influence, "i.h5");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message(RandomTrajectory(b.modes, true, {0, 1}, {1, 9}, 5, 5)), "(accepted)");
  const std::string spatial = message(RandomTrajectory(b.modes, false, {0, 1}, {1, 9}, 5, 5));
  EXPECT_NE(spatial.find("t.h5: body 'link': w_x reaches"), std::string::npos) << spatial;
  EXPECT_NE(spatial.find("'planar' case set"), std::string::npos) << spatial;
  const std::string node5 = message(RandomTrajectory(b.modes, true, {0, 1}, {1, 9, 5}, 5, 5));
  EXPECT_EQ(node5, "t.h5: body 'link' attachment 'n5' applies a force at node 5, but i.h5 has no load cases there "
                   "(add the node to [influence] load_nodes)");
  BodyTrajectory other = RandomTrajectory(b.modes, true, {0, 1}, {1, 9}, 5, 5);
  other.fingerprint = "ffffffffffffffff";
  EXPECT_NE(message(other).find("fingerprint mismatch for body 'link'"), std::string::npos);
}

// Identity 3: with every finite mode of a small lumped-mass model, MAM equals MDM. The
// simulation's add is computed from the modal equations, so they agree to round-off whatever
// the integration error (tolerance 1e-9 of the peak stress).
TEST(Identities, AllModesMamEqualsMdm) {
  TempDir dir;
  // 6 elements: 11 finite lumped-mass modes; gravity acts both in the simulation and in the cases.
  const std::string toml = testing::BeamModelToml(6, 11, "gravity = true\n");
  testing::WriteText(dir.path("b.toml"), toml);
  fea::RunModes({dir.path("b.toml"), dir.path("m.h5"), -1, true, {}});
  fea::RunInfluence({dir.path("b.toml"), dir.path("m.h5"), dir.path("i.h5"), true, {}});
  testing::WriteText(dir.path("s.toml"),
                     "[scene]\ngravity_m_s2 = [0.0, -9.81, 0.0]\n[time]\nt_end_cycles = 2\noutputs_per_cycle = 50\nrtol = 1e-8\natol = 1e-12\nmax_order = 5\n"
                     "[[bodies]]\nname = \"beam\"\ntype = \"flexible\"\nground_fixed = true\nmodes_file = \"m.h5\"\ndamping_ratio = 0.05\n"
                     "[[loads]]\nname = \"P\"\nbody = \"beam\"\nnode = 4\ndirection = [0.3, -1.0, 0.0]\n"
                     "amplitude_N = 100.0\nhistory = \"harmonic\"\nomega_ratio = 1.3\n");
  sim::SimOptions so;
  so.scene_path = dir.path("s.toml");
  so.output_path = dir.path("t.h5");
  so.quiet = true;
  sim::RunSim(so);
  const InfluenceData inf = ReadInfluenceFile(dir.path("i.h5"));
  const TrajectoryData traj = ReadTrajectoryFile(dir.path("t.h5"));
  std::vector<StressPoint> pts;
  for (std::int64_t e : {1, 3, 4}) {
    StressPoint p;
    p.name = "e" + std::to_string(e);
    p.body = "beam";
    p.element_id = e;
    p.xi = 0.0;
    p.fibre = "top";
    pts.push_back(p);
  }
  const Eigen::MatrixXd G = recover::PointWeights(inf.elements, pts, "points");
  const recover::BodyStress s = recover::Superpose(inf, traj.bodies[0], G);
  EXPECT_TRUE(testing::MatricesNear(s.mam_Pa, s.mdm_Pa, 1e-9, s.mam_Pa.cwiseAbs().maxCoeff()));
}

}  // namespace
}  // namespace flexstress
