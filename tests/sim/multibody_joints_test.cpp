// Joint types, drivers and applied loads against closed forms: a slider-crank (prismatic),
// a driven slide, a spherical (conical) pendulum, a fixed joint, a tabulated driver and a torque
// that holds a pendulum still.
#include <cmath>

#include <gtest/gtest.h>

#include "common/error.h"
#include "tests/sim/multibody_fixtures.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A rigid rod along x with points 1 (x = 0) and 2 (x = length); axial inertia 1 % of the transverse.
std::string Rod(const std::string& name, double mass, double length, const std::string& pose = "") {
  const double I = mass * length * length / 12;
  return "[[bodies]]\nname = \"" + name + "\"\ntype = \"rigid\"\nmass_kg = " + Num(mass) + "\ncom_m = [" + Num(length / 2) +
         ", 0, 0]\ninertia_kg_m2 = [" + Num(I / 100) + ", " + Num(I) + ", " + Num(I) + "]\n" + pose +
         "[[bodies.points]]\nid = 1\nxyz_m = [0, 0, 0]\n[[bodies.points]]\nid = 2\nxyz_m = [" + Num(length) + ", 0, 0]\n";
}

std::string Joint(const std::string& name, const std::string& type, const std::string& b1, const std::string& b2,
                  const std::string& extra = "") {
  std::string s = "[[joints]]\nname = \"" + name + "\"\ntype = \"" + type + "\"\n";
  s += b1 == "ground" ? "body1 = \"ground\"\n" : "body1 = \"" + b1.substr(0, b1.find(':')) + "\"\nnode1 = " + b1.substr(b1.find(':') + 1) + "\n";
  s += "body2 = \"" + b2.substr(0, b2.find(':')) + "\"\nnode2 = " + b2.substr(b2.find(':') + 1) + "\n";
  return s + extra;
}

std::string Header(double t_end_s, double dt_s, const std::string& extra = "") {
  return "[scene]\nkind = \"multibody\"\n" + extra + "[time]\nt_end_s = " + std::to_string(t_end_s) + "\noutput_step_s = " +
         std::to_string(dt_s) + "\nrtol = 1e-10\natol = 1e-12\n";
}

// Crank r = 0.1 m at 600 rpm from 30 degrees, rod l = 0.3 m, slider on the x axis:
// x = r cos(th) + sqrt(l^2 - r^2 sin^2 th). (The spatial model of this planar mechanism has
// redundant rows; at a dead-centre start, th = 0, more rows look redundant than elsewhere.)
TEST(Joints, SliderCrankFollowsTheClosedForm) {
  for (const std::string f : {"planar", "spatial"}) {
    TempDir dir;
    const std::string scene =
        Header(0.1, 0.001, "formulation = \"" + f + "\"\ngravity_m_s2 = [0, -9.81, 0]\n") + Rod("crank", 0.2, 0.1) +
        Rod("rod", 0.3, 0.3, "position_m = [0.09, 0.05, 0]\nangle_deg = -10\n") + Rod("slider", 0.5, 0.05, "position_m = [0.37, 0, 0]\n") +
        Joint("A", "revolute", "ground", "crank:1") + Joint("B", "revolute", "crank:2", "rod:1") +
        Joint("C", "revolute", "rod:2", "slider:1") + Joint("S", "prismatic", "ground", "slider:1") +
        "[[drivers]]\nname = \"motor\"\njoint = \"A\"\nmotion = \"constant_speed\"\nspeed_rpm = 600\ninitial_deg = 30\n";
    WriteText(dir.path("s.toml"), scene);
    const sim::MultibodyResult r = SimulateSceneFile(dir.path("s.toml"));
    const BodyTrajectory& slider = r.trajectory.Body("slider", "");
    double err = 0, off_axis = 0;
    const double w = 600 * 2 * M_PI / 60;
    for (long k = 0; k < r.trajectory.time_s.size(); ++k) {
      const double th = M_PI / 6 + w * r.trajectory.time_s[k];
      const double x = 0.1 * std::cos(th) + std::sqrt(0.09 - 0.01 * std::sin(th) * std::sin(th));
      err = std::max(err, std::abs(slider.position_m(k, 0) - x));
      off_axis = std::max({off_axis, std::abs(slider.position_m(k, 1)), std::abs(slider.orientation(k, 3))});
    }
    EXPECT_LT(err, 1e-9) << f;      // m
    EXPECT_LT(off_axis, 1e-9) << f;  // on the axis, not turned
  }
}

// A slide driven by s(t) = 0.1 + 0.05 t + 0.2 t^2 m (no gravity): the driver's force on the
// slider is m s'' = 0.5 kg * 0.4 m/s^2 along the slide.
TEST(Joints, DrivenSlideAndItsForce) {
  TempDir dir;
  const std::string scene = Header(1.0, 0.05) + Rod("slider", 0.5, 0.05, "position_m = [0.1, 0, 0]\n") +
                            Joint("S", "prismatic", "ground", "slider:1") +
                            "[[drivers]]\nname = \"ram\"\njoint = \"S\"\nmotion = \"polynomial\"\ncoefficients = [0.1, 0.05, 0.2]\n";
  WriteText(dir.path("s.toml"), scene);
  const sim::MultibodyResult r = SimulateSceneFile(dir.path("s.toml"));
  const BodyTrajectory& b = r.trajectory.Body("slider", "");
  for (long k = 0; k < r.trajectory.time_s.size(); ++k) {
    const double t = r.trajectory.time_s[k];
    EXPECT_NEAR(b.position_m(k, 0), 0.1 + 0.05 * t + 0.2 * t * t, 1e-10);
    EXPECT_NEAR(b.rdd(k, 0), 0.4, 1e-8);
    EXPECT_NEAR(b.attachments[0].force_N(k, 0), 0.5 * 0.4, 1e-8);
  }
}

// A conical pendulum on a spherical joint: a rod of length 1 m at 30 degrees from the vertical,
// spun about the vertical at the conical-pendulum rate, keeps its cone; energy is conserved.
TEST(Joints, SphericalPendulumConservesEnergyAndKeepsItsCone) {
  TempDir dir;
  const double beta = M_PI / 6, m = 1.0, L = 1.0, g = 9.81;
  // Rod about the pivot: I = m L^2 / 3 perpendicular, I_a = m L^2 / 1200 about its axis; the
  // steady cone needs Omega^2 = m g (L/2) / ((I - I_a) cos beta).
  const double Omega = std::sqrt(m * g * L / 2 / ((m * L * L / 3 - m * L * L / 1200) * std::cos(beta)));
  // The rod's x axis points down the cone: rotate x by -(90 - 30) degrees about z.
  const std::string pose = "angle_deg = -60\nangular_velocity_rad_s = [0, " + std::to_string(Omega) + ", 0]\n";
  const std::string scene = Header(3.0, 0.01, "gravity_m_s2 = [0, -9.81, 0]\n") + Rod("rod", m, L, pose) +
                            Joint("ball", "spherical", "ground", "rod:1");
  WriteText(dir.path("s.toml"), scene);
  const sim::MultibodyResult r = SimulateSceneFile(dir.path("s.toml"));
  EXPECT_EQ(r.trajectory.motion, "spatial");
  const Eigen::VectorXd E = r.trajectory.energy_J.rowwise().sum();
  EXPECT_LT((E.array() - E[0]).abs().maxCoeff() / (m * g * L), 1e-7);
  // The rod's axis stays at 30 degrees from the downward vertical (steady cone).
  double cone_err = 0;
  const BodyTrajectory& b = r.trajectory.Body("rod", "");
  for (long k = 0; k < b.orientation.rows(); ++k) {
    const Eigen::Quaterniond q(b.orientation(k, 0), b.orientation(k, 1), b.orientation(k, 2), b.orientation(k, 3));
    const Eigen::Vector3d axis = q * Eigen::Vector3d::UnitX();
    cone_err = std::max(cone_err, std::abs(std::acos(-axis.y()) - beta));
  }
  EXPECT_LT(cone_err, 1e-6);
  EXPECT_LT(r.trajectory.position_residual.maxCoeff(), 1e-9);
}

// Two half rods welded by a fixed joint swing exactly like the whole rod.
TEST(Joints, FixedJointActsAsOneBody) {
  TempDir dir;
  const std::string g = "gravity_m_s2 = [0, -9.81, 0]\n";
  WriteText(dir.path("one.toml"), Header(2.0, 0.01, g) + Rod("rod", 1.0, 1.0) + Joint("pin", "revolute", "ground", "rod:1"));
  WriteText(dir.path("two.toml"), Header(2.0, 0.01, g) + Rod("rod", 0.5, 0.5) +
                                      Rod("tip", 0.5, 0.5, "position_m = [0.5, 0, 0]\n") +
                                      Joint("pin", "revolute", "ground", "rod:1") + Joint("weld", "fixed", "rod:2", "tip:1"));
  const sim::MultibodyResult one = SimulateSceneFile(dir.path("one.toml"));
  const sim::MultibodyResult two = SimulateSceneFile(dir.path("two.toml"));
  EXPECT_TRUE(MatricesNear(two.trajectory.Body("rod", "").orientation, one.trajectory.Body("rod", "").orientation, 1e-7));
  EXPECT_TRUE(MatricesNear(two.trajectory.Body("tip", "").orientation, one.trajectory.Body("rod", "").orientation, 1e-7));
}

// A fixed joint whose frames are given opposite ways (ref2 = -x) would close turned over: x0 . y1 = 0
// holds at 180 degrees too. The assembly refuses it and names the joint.
TEST(Joints, TurnedOverFixedJointIsRefused) {
  TempDir dir;
  WriteText(dir.path("s.toml"), Header(0.1, 0.01) + Rod("rod", 0.5, 0.5) + Rod("tip", 0.5, 0.5, "position_m = [0.5, 0, 0]\n") +
                                    Joint("pin", "revolute", "ground", "rod:1") +
                                    Joint("weld", "fixed", "rod:2", "tip:1", "ref2 = [-1, 0, 0]\n"));
  try {
    SimulateSceneFile(dir.path("s.toml"));
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'weld'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("pointing opposite ways"), std::string::npos) << e.what();
  }
}

// A crank driven through a table of (t, 0.5 t): the natural spline reproduces the line exactly.
TEST(Drivers, TableDriverThroughASpline) {
  TempDir dir;
  std::string csv = "t_s,value\n";
  for (int k = 0; k <= 20; ++k) csv += std::to_string(0.1 * k) + "," + std::to_string(0.05 * k) + "\n";
  WriteText(dir.path("angle.csv"), csv);
  WriteText(dir.path("s.toml"), Header(1.5, 0.05) + Rod("crank", 0.2, 0.1) + Joint("A", "revolute", "ground", "crank:1") +
                                    "[[drivers]]\nname = \"d\"\njoint = \"A\"\nmotion = \"table\"\ntable_file = \"angle.csv\"\n");
  const sim::MultibodyResult r = SimulateSceneFile(dir.path("s.toml"));
  const BodyTrajectory& b = r.trajectory.Body("crank", "");
  for (long k = 0; k < r.trajectory.time_s.size(); ++k) {
    EXPECT_NEAR(2 * std::atan2(b.orientation(k, 3), b.orientation(k, 0)), 0.5 * r.trajectory.time_s[k], 1e-9);
    EXPECT_NEAR(b.w(k, 2), 0.5, 1e-9);
  }
}

// A horizontal rod held by a torque m g L / 2 at its pivot stays still; the torque is reported as
// an attachment of the rod.
TEST(Loads, TorqueHoldsAPendulumStill) {
  TempDir dir;
  WriteText(dir.path("s.toml"), Header(1.0, 0.01, "gravity_m_s2 = [0, -9.81, 0]\n") + Rod("rod", 2.0, 1.0) +
                                    Joint("pin", "revolute", "ground", "rod:1") +
                                    "[[loads]]\nname = \"hold\"\nbody = \"rod\"\nnode = 1\nkind = \"torque\"\n"
                                    "direction = [0, 0, 1]\namplitude_Nm = 9.81\nhistory = \"step\"\n");
  const sim::MultibodyResult r = SimulateSceneFile(dir.path("s.toml"));
  const BodyTrajectory& b = r.trajectory.Body("rod", "");
  EXPECT_LT(b.orientation.col(3).cwiseAbs().maxCoeff(), 1e-9);
  const Attachment* hold = nullptr;
  for (const auto& a : b.attachments) {
    if (a.name == "hold") hold = &a;
  }
  ASSERT_NE(hold, nullptr);
  EXPECT_NEAR(hold->moment_Nm(50, 2), 9.81, 1e-12);
  // The pin carries the weight: 2 kg * 9.81 upwards.
  EXPECT_NEAR(b.attachments[0].force_N(50, 1), 2 * 9.81, 1e-8);
}

}  // namespace
}  // namespace flexstress::testing
