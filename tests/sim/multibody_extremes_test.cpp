// The simulator at the extremes a user will push it to (very stiff, many modes, fast, near a
// toggle position) and its answers to bad scenes.
#include <cmath>

#include <gtest/gtest.h>

#include "common/error.h"
#include "common/modes_file.h"
#include "fea/fea_run.h"
#include "tests/sim/multibody_fixtures.h"
#include "tests/support/fourbar_reference.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {

FourBarSpec FlexibleSpec(const TempDir& dir, double E_factor, int elements, int modes) {
  FourBarSpec spec;
  for (const std::string name : {"coupler", "follower"}) {
    LinkSpec l;
    l.name = name;
    l.E_Pa *= E_factor;
    l.elements = elements;
    l.modes = modes;
    if (name == "coupler") {
      l.end_mass_1_kg = 0.045158;
      l.end_mass_2_kg = 0.037513;
    }
    (name == "coupler" ? spec.coupler_modes : spec.follower_modes) = MakeLinkModes(dir, l);
  }
  spec.flexible = true;
  spec.link_last_node = elements + 1;
  spec.damping_ratio = 0.03;
  spec.rtol = 1e-8;
  spec.atol = 1e-10;
  return spec;
}

// E x 1e6 puts the first link frequency above 1e5 rad/s: the run must not collapse, and the
// modal coordinates scale like 1/E (they tend to zero, the rigid-link limit).
TEST(Extremes, VeryStiffLinksIntegrateAndModalCoordinatesVanish) {
  TempDir dir;
  double a_max[2] = {0, 0};
  long steps[2] = {0, 0};
  const double factor[2] = {1.0, 1.0e6};
  for (int k = 0; k < 2; ++k) {
    FourBarSpec spec = FlexibleSpec(dir, factor[k], 20, 2);
    WriteText(dir.path("s.toml"), FourBarSceneToml(spec));
    const sim::MultibodyResult r = SimulateSceneFile(dir.path("s.toml"));
    const BodyTrajectory& c = r.trajectory.Body("coupler", "");
    if (k == 1) EXPECT_GT(c.omega_rad_s[0], 1e5);
    a_max[k] = c.a.cwiseAbs().maxCoeff();
    steps[k] = r.stats.steps;
  }
  EXPECT_GT(a_max[1], 0.0);
  EXPECT_LT(a_max[1] / a_max[0], 3e-6);  // 1/E = 1e-6, times the dynamic amplification of the soft run
  EXPECT_LT(steps[1], 10 * steps[0] + 1000) << "step size collapsed";
  std::printf("stiff x1e6: max|a| ratio %.3g, steps %ld vs %ld\n", a_max[1] / a_max[0], steps[1], steps[0]);
}

// 20 modes per link: runs, holds the constraints, and the coupler's midspan deflection agrees
// with the 4-mode run to 0.5 % of its peak (displacements converge fast in the modes).
TEST(Extremes, TwentyModesPerLink) {
  TempDir dir;
  double peak[2] = {0, 0}, diff = 0;
  Eigen::VectorXd mid[2];
  const int used[2] = {4, 20};
  for (int k = 0; k < 2; ++k) {
    FourBarSpec spec = FlexibleSpec(dir, 1.0, 30, 20);
    spec.modes_used = used[k];
    spec.cycles = 0.5;
    WriteText(dir.path("s.toml"), FourBarSceneToml(spec));
    const sim::MultibodyResult r = SimulateSceneFile(dir.path("s.toml"));
    EXPECT_LT(r.trajectory.position_residual.maxCoeff(), 1e-8);
    const BodyTrajectory& c = r.trajectory.Body("coupler", "");
    const ModesData md = ReadModesFile(spec.coupler_modes);
    const int p = md.NodeIndex(16);
    mid[k] = Eigen::VectorXd::Zero(c.a.rows());
    for (int i = 0; i < c.n_modes(); ++i) mid[k] += c.a.col(i) * md.Translation(i, p).y();
    peak[k] = mid[k].cwiseAbs().maxCoeff();
  }
  diff = (mid[1] - mid[0]).cwiseAbs().maxCoeff();
  EXPECT_GT(peak[0], 1e-6);
  EXPECT_LT(diff / peak[0], 5e-3);
  std::printf("20 modes: midspan deflection peak %.3g m, differs from 4 modes by %.2e of peak\n", peak[1], diff / peak[0]);
}

// A crank at 3000 rpm: the rigid mechanism still matches the closed-form loop closure and the
// Newton-Euler driver torque; the flexible one runs through a cycle.
TEST(Extremes, CrankAt3000Rpm) {
  TempDir dir;
  FourBarSpec spec;
  spec.rpm = 3000;
  WriteText(dir.path("r.toml"), FourBarSceneToml(spec));
  const sim::MultibodyResult r = SimulateSceneFile(dir.path("r.toml"));
  const double w = 3000 * 2 * M_PI / 60;
  test::FourBarGeometry g;
  test::FourBarMasses m;
  const double L[3] = {0.1080, 0.2794, 0.2794}, mass[3] = {spec.crank_kg, spec.coupler_kg, spec.follower_kg};
  for (int i = 0; i < 3; ++i) {
    m.link[i].mass_kg = mass[i];
    m.link[i].inertia_com_kg_m2 = test::UniformRodInertia(mass[i], L[i]);
  }
  m.pin_mass_B_kg = spec.pin_B_kg;
  m.pin_mass_C_kg = spec.pin_C_kg;
  const BodyTrajectory& coupler = r.trajectory.Body("coupler", "");
  const BodyTrajectory& crank = r.trajectory.Body("crank", "");
  double pos_err = 0, tq_err = 0, tq_max = 0;
  for (long k = 0; k < r.trajectory.time_s.size(); ++k) {
    const auto ref = test::SolveFourBar(g, w * r.trajectory.time_s[k], w, 0);
    const auto f = test::InverseDynamics(g, m, ref, {0, -9.81});
    pos_err = std::max(pos_err, (coupler.position_m.row(k).head<2>().transpose() - ref.B).norm());
    double tq = 0;
    for (const auto& a : crank.attachments) {
      if (a.name == "A") tq = a.moment_Nm(k, 2);
    }
    tq_err = std::max(tq_err, std::abs(tq - f.driver_torque_on_crank_Nm));
    tq_max = std::max(tq_max, std::abs(f.driver_torque_on_crank_Nm));
  }
  EXPECT_LT(pos_err, 1e-9);
  EXPECT_LT(tq_err / tq_max, 1e-6);
  FourBarSpec flex = FlexibleSpec(dir, 1.0, 20, 2);
  flex.rpm = 3000;
  WriteText(dir.path("f.toml"), FourBarSceneToml(flex));
  const sim::MultibodyResult rf = SimulateSceneFile(dir.path("f.toml"));
  EXPECT_LT(rf.trajectory.position_residual.maxCoeff(), 1e-8);
  EXPECT_GT(rf.trajectory.Body("coupler", "").a.cwiseAbs().maxCoeff(), 0.0);
}

// A crank too long for the loop: driven from 90 degrees towards 180, the coupler and follower
// reach a straight line (the toggle) and the loop cannot go on. The run must stop there with an
// error that names the time, a joint and the cause.
TEST(Extremes, ToggleStopsWithAClearError) {
  TempDir dir;
  FourBarSpec spec;
  spec.crank_m = 0.2;
  spec.follower_kg = 0.0165;
  spec.initial_crank_deg = 90;
  spec.follower_m = 0.15;  // coupler + follower = 0.4294 m < max |BD| = 0.454 m
  WriteText(dir.path("t.toml"), FourBarSceneToml(spec));
  try {
    SimulateSceneFile(dir.path("t.toml"));
    FAIL() << "expected a NumericalError";
  } catch (const NumericalError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("toggle"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint '"), std::string::npos) << msg;
    EXPECT_NE(msg.find("t = "), std::string::npos) << msg;
    // The toggle is reached where |BD| = 0.4294 m: crank angle acos((0.2^2 + 0.254^2 - 0.4294^2) / (2 0.2 0.254)).
    const double theta = std::acos((0.04 + 0.254 * 0.254 - 0.4294 * 0.4294) / (2 * 0.2 * 0.254));
    const double t_toggle = (theta - M_PI / 2) / (340 * 2 * M_PI / 60);
    const auto at = msg.find("At t = ");
    ASSERT_NE(at, std::string::npos) << msg;
    EXPECT_NEAR(std::stod(msg.substr(at + 7)), t_toggle, 2e-3 * t_toggle) << msg;
    std::printf("toggle: %s\n", msg.c_str());
  }
}

struct BadScene {
  const char* what;
  std::string (*edit)(std::string);
  const char* message;
};

TEST(BadInput, SceneErrorsNameTheItemAndLeaveNoOutput) {
  const BadScene cases[] = {
      {"unknown body in a joint",
       [](std::string s) { return s.replace(s.find("body2 = \"coupler\""), 17, "body2 = \"couplr\""); }, "no body named 'couplr'"},
      {"joint on a node that does not exist",
       [](std::string s) { return s.replace(s.find("node1 = 21"), 10, "node1 = 99"); }, "has no node 99"},
      {"driver on a non-drivable joint",
       [](std::string s) {
         const auto p = s.find("type = \"revolute\"");  // joint A becomes a fixed joint
         return s.replace(p, 17, "type = \"fixed\"");
       },
       "only revolute (angle) and prismatic (slide) joints can be driven"},
      {"planar formulation asked for a spatial joint",
       [](std::string s) {
         const std::string joint_d = "name = \"D\"\ntype = \"revolute\"";
         s.replace(s.find("formulation = \"auto\""), std::string("formulation = \"auto\"").size(), "formulation = \"planar\"");
         return s.replace(s.find(joint_d), joint_d.size(), "name = \"D\"\ntype = \"spherical\"");
       },
       "formulation = \"planar\" but joint 'D' is spherical"},
      {"a slide speed on a revolute driver",
       [](std::string s) { return s.replace(s.find("speed_rpm"), 9, "speed_m_s"); }, "give exactly one of speed_rpm or speed_rad_s"},
      {"an impossible inertia tensor",
       [](std::string s) { return s.replace(s.find("inertia_kg_m2 = [0,"), 19, "inertia_kg_m2 = [1,"); },
       "no mass distribution has these principal moments"},
      {"a loop that cannot close",
       [](std::string s) { return s.replace(s.find("point1_m = [0.254"), 17, "point1_m = [1.254"); }, "cannot be assembled"},
  };
  for (const auto& c : cases) {
    TempDir dir;
    WriteText(dir.path("s.toml"), c.edit(FourBarSceneToml(FourBarSpec{})));
    const CommandResult r = RunTool("flexstress-sim", "--scene " + dir.path("s.toml") + " -o " + dir.path("t.h5") + " -q");
    EXPECT_EQ(r.exit_code, 1) << c.what << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.what << ": " << r.output;
    EXPECT_NE(r.output.find("s.toml"), std::string::npos) << c.what << ": names the file: " << r.output;
    EXPECT_FALSE(FileExists(dir.path("t.h5"))) << c.what;
  }
  // A misspelt --modes body is refused instead of silently leaving the scene's modes file in use.
  TempDir dir;
  WriteText(dir.path("s.toml"), FourBarSceneToml(FourBarSpec{}));
  const CommandResult r = RunTool("flexstress-sim", "--scene " + dir.path("s.toml") + " --modes couplr=x.h5 -o " +
                                                        dir.path("t.h5") + " -q");
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("has no body named 'couplr'"), std::string::npos) << r.output;
}

// Refusals that keep a flexible body consistent with its load cases: a point mass added in the
// scene (it must be in the body model, or the modes and the inertia cases miss it), and modes of
// a consistent mass matrix (the floating-frame terms and METHOD §3 use the lumped masses).
TEST(BadInput, FlexibleBodiesKeepTheirModelsMasses) {
  TempDir dir;
  FourBarSpec spec = FlexibleSpec(dir, 1.0, 20, 2);
  const std::string scene = FourBarSceneToml(spec);
  const std::string follower = "[[bodies]]\nname = \"follower\"";
  WriteText(dir.path("pm.toml"), ReplaceFirst(scene, follower, "[[bodies.point_masses]]\nnode = 11\nmass_kg = 0.01\n" + follower));
  CommandResult r = RunTool("flexstress-sim", "-q --scene " + dir.path("pm.toml") + " -o " + dir.path("t.h5"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("belongs in its body model"), std::string::npos) << r.output;
  LinkSpec consistent;
  consistent.name = "consistent";
  WriteText(dir.path("consistent.toml"), ReplaceFirst(LinkModelToml(consistent), "mass = \"lumped\"", "mass = \"consistent\""));
  ASSERT_EQ(RunTool("flexstress-fea", "modes -q --model " + dir.path("consistent.toml") + " -o " + dir.path("cm.h5")).exit_code, 0);
  WriteText(dir.path("cm.toml"), ReplaceFirst(scene, spec.coupler_modes, dir.path("cm.h5")));
  r = RunTool("flexstress-sim", "-q --scene " + dir.path("cm.toml") + " -o " + dir.path("t.h5"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("needs lumped-mass modes"), std::string::npos) << r.output;
  EXPECT_FALSE(FileExists(dir.path("t.h5")));
}

}  // namespace
}  // namespace flexstress::testing
