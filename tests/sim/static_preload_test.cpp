// The static preload of nodal beams (issue 11, item 4): a cantilever under its own weight starts
// at the closed-form deflection and stays there, where the undeformed start swings; a mechanism
// left free to move and a preload on a body that is not a nodal beam are refused by name.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "common/trajectory_file.h"
#include "tests/sim/multibody_fixtures.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {

// A steel cantilever (1 m, 10 x 5 mm, bending about the 5 mm side) of 16 nodal-beam elements,
// clamped at node 1 by a fixed joint, gravity -y; `extra` goes into the beam's body table.
std::string Cantilever(const TempDir& dir, const std::string& extra, const std::string& joint = "fixed",
                       const std::string& gravity = "[0, -9.81, 0]") {
  WriteText(dir.path("soft.toml"), LinkModelToml(SoftLink(16)));
  const std::string path = dir.path("cantilever_" + std::to_string(extra.size()) + joint + std::to_string(gravity.size()) + ".toml");
  WriteText(path, "[scene]\nkind = \"multibody\"\ngravity_m_s2 = " + gravity + "\n[time]\nt_end_s = 0.15\n"
                  "output_step_s = 0.001\nrtol = 1e-8\natol = 1e-11\n"
                  "[[bodies]]\nname = \"beam\"\ntype = \"nodal_beam\"\nmodel = \"soft.toml\"\ndamping_ratio = 0.02\n" + extra +
                  "[[joints]]\nname = \"clamp\"\ntype = \"" + joint + "\"\nbody1 = \"ground\"\nbody2 = \"beam\"\nnode2 = 1\n");
  return path;
}

TEST(StaticPreload, CantileverStartsAtItsStaticDeflectionAndStaysThere) {
  TempDir dir;
  const sim::MultibodyResult pre = SimulateSceneFile(Cantilever(dir, "static_preload = true\n"));
  const sim::MultibodyResult rest = SimulateSceneFile(Cantilever(dir, ""));
  const LinkSpec s = SoftLink(16);
  // Euler-Bernoulli under the uniform weight w = rho A g: tip deflection w L^4 / (8 E I).
  const double w = s.rho_kg_m3 * s.A_m2 * 9.81, exact = w * std::pow(s.length_m, 4) / (8 * s.E_Pa * s.Iz_m4);
  const Eigen::MatrixXd& qp = pre.trajectory.Body("beam", "pre").nodal.q;
  const Eigen::MatrixXd& qr = rest.trajectory.Body("beam", "rest").nodal.q;
  const long tip_y = 3 * 16 + 1;
  const double start = -qp(0, tip_y);
  const double drift = (qp.col(tip_y).array() + start).abs().maxCoeff();
  const double swing = -qr.col(tip_y).minCoeff();
  std::printf("cantilever: preloaded tip %.6g m (closed form %.6g m, %.2e off); largest move over 0.15 s %.2e of it; "
              "undeformed start swings to %.3g m\n", start, exact, start / exact - 1, drift / start, swing);
  // The lumped node masses carry the weight as point loads, and the co-rotational beam is
  // geometrically exact at a 2.3 % deflection: measured 0.09 % above the closed form.
  EXPECT_NEAR(start / exact, 1.0, 0.01);
  EXPECT_LT(drift, 1e-4 * start);  // measured: it stays put
  EXPECT_GT(swing, 1.5 * start);   // the control: from undeformed it swings past the static deflection
}

// The same cantilever in 3D: gravity skew to both section axes (the general section has Iy = Iz,
// so the tip deflects along gravity by the same closed form), spatial nodal beam, quaternion nodes.
TEST(StaticPreload, SpatialCantileverUnderSkewGravity) {
  TempDir dir;
  const std::string g = "[0, -5.886, -7.848]";  // 9.81 (0, -0.6, -0.8)
  const sim::MultibodyResult pre = SimulateSceneFile(Cantilever(dir, "static_preload = true\n", "fixed", g));
  const sim::MultibodyResult rest = SimulateSceneFile(Cantilever(dir, "", "fixed", g));
  const NodalBeamStates& bp = pre.trajectory.Body("beam", "pre").nodal;
  ASSERT_TRUE(bp.spatial);
  const LinkSpec s = SoftLink(16);
  const double w = s.rho_kg_m3 * s.A_m2 * 9.81, exact = w * std::pow(s.length_m, 4) / (8 * s.E_Pa * s.Iz_m4);
  const Eigen::Vector3d down(0, -0.6, -0.8);
  const long tip = 7 * 16;
  auto tip_at = [&](const Eigen::MatrixXd& q, long k) { return Eigen::Vector3d(q.row(k).segment<3>(tip)); };
  const Eigen::Vector3d d0 = tip_at(bp.q, 0) - Eigen::Vector3d(s.length_m, 0, 0);
  const double start = d0.dot(down), sideways = (d0 - start * down - d0.x() * Eigen::Vector3d::UnitX()).norm();
  double drift = 0;
  for (long k = 0; k < bp.q.rows(); ++k) drift = std::max(drift, (tip_at(bp.q, k) - tip_at(bp.q, 0)).norm());
  const Eigen::MatrixXd& qr = rest.trajectory.Body("beam", "rest").nodal.q;
  double swing = 0;
  for (long k = 0; k < qr.rows(); ++k) swing = std::max(swing, (tip_at(qr, k) - Eigen::Vector3d(s.length_m, 0, 0)).dot(down));
  std::printf("spatial cantilever: preloaded tip %.6g m along gravity (closed form %.6g m, %.2e off), %.1e m sideways; "
              "largest move %.2e of it; undeformed start swings to %.3g m\n",
              start, exact, start / exact - 1, sideways, drift / start, swing);
  EXPECT_NEAR(start / exact, 1.0, 0.01);  // the planar test's bound (measured the same 0.09 %)
  EXPECT_LT(sideways, 1e-6 * start);
  EXPECT_LT(drift, 1e-4 * start);
  EXPECT_GT(swing, 1.5 * start);
}

TEST(StaticPreload, RefusalsNameTheReason) {
  TempDir dir;
  // A pendulum: the pin leaves it free to swing, so an equilibrium would move it.
  const std::string free_message = ErrorOf([&] { SimulateSceneFile(Cantilever(dir, "static_preload = true\n", "revolute")); });
  EXPECT_NE(free_message.find("static_preload of 'beam': the joints and drivers leave the mechanism 1 rigid-body degree(s) of freedom"),
            std::string::npos) << free_message;
  // On a rigid body the key is refused with its line.
  WriteText(dir.path("rigid.toml"), "[scene]\nkind = \"multibody\"\n[time]\nt_end_s = 0.01\noutput_step_s = 0.005\n"
                                    "[[bodies]]\nname = \"rod\"\ntype = \"rigid\"\nmass_kg = 1\ninertia_kg_m2 = [1, 1, 1]\nstatic_preload = true\n");
  const std::string rigid = ErrorOf([&] { SimulateSceneFile(dir.path("rigid.toml")); });
  EXPECT_NE(rigid.find("static_preload"), std::string::npos) << rigid;
  EXPECT_NE(rigid.find("only a nodal beam"), std::string::npos) << rigid;
}

}  // namespace
}  // namespace flexstress::testing
