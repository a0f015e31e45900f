// The static preload of nodal beams (issue 11, item 4): a cantilever under its own weight starts
// at the closed-form deflection and stays there, where the undeformed start swings; a mechanism
// left free to move and a preload on a body that is not a nodal beam are refused by name.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "common/stress_file.h"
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

// The cantilever in 3D: a 10 x 5 mm steel strip (Iy = 4 Iz, shape "rectangle") under gravity
// skew to both section axes, a spatial nodal beam (quaternion nodes) preloaded by the static solve.
// Each section axis takes its own closed form: tip deflection w_k L^4 / (8 E I_k) and root stress
// (w_k L^2 / 2) c_k / I_k at the extreme fibre c_k, through recover's spatial resultants (My, Mz).
// A swap of Iy and Iz, or of a resultant's sign, fails by a factor of 4 or in sign.
TEST(StaticPreload, SpatialCantileverBendsAboutBothAxes) {
  TempDir dir;
  WriteText(dir.path("strip.toml"),
            "[body]\nname = \"strip\"\nkind = \"planar_frame\"\nmass = \"lumped\"\n[material]\nE_Pa = 2e11\nnu = 0.3\n"
            "rho_kg_m3 = 7800\n[section]\nshape = \"rectangle\"\nb_m = 0.010\nh_m = 0.005\n[mesh]\n"
            "line = { from_m = [0, 0, 0], to_m = [1, 0, 0], elements = 16 }\n"
            "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\", \"rz\"]\n[modes]\ncount = 2\n");
  const std::string scene =
      "[scene]\nkind = \"multibody\"\ngravity_m_s2 = [0, -5.886, -7.848]\n[time]\nt_end_s = 0.05\n"
      "output_step_s = 0.001\nrtol = 1e-8\natol = 1e-11\n"
      "[[bodies]]\nname = \"beam\"\ntype = \"nodal_beam\"\nmodel = \"strip.toml\"\ndamping_ratio = 0.02\nstatic_preload = true\n"
      "[[joints]]\nname = \"clamp\"\ntype = \"fixed\"\nbody1 = \"ground\"\nbody2 = \"beam\"\nnode2 = 1\n";
  WriteText(dir.path("s.toml"), scene);
  WriteText(dir.path("p.toml"), "[[points]]\nname = \"root_top\"\nbody = \"beam\"\nelement = 1\nxi = 0.0\nfibre = \"top\"\n"
                                "[[points]]\nname = \"root_z\"\nbody = \"beam\"\nelement = 1\nxi = 0.0\nfibre = \"+z\"\n");
  const CommandResult sim = RunTool("flexstress-sim", "-q --scene " + dir.path("s.toml") + " -o " + dir.path("t.h5"));
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  EXPECT_EQ(sim.output.find("assumes Iy"), std::string::npos) << sim.output;  // a rectangle gives Iy and J
  const CommandResult rec = RunTool("flexstress-recover", "-q --trajectory " + dir.path("t.h5") + " --points " +
                                                              dir.path("p.toml") + " -o " + dir.path("st.h5"));
  ASSERT_EQ(rec.exit_code, 0) << rec.output;
  const double E = 2e11, b = 0.010, h = 0.005, L = 1.0, rhoA = 7800 * b * h;
  const double Iz = b * h * h * h / 12, Iy = h * b * b * b / 12, wy = rhoA * 5.886, wz = rhoA * 7.848;
  const TrajectoryData traj = ReadTrajectoryFile(dir.path("t.h5"));
  const NodalBeamStates& nb = traj.Body("beam", "t.h5").nodal;
  ASSERT_TRUE(nb.spatial);
  const long tip = 7 * 16;
  const double dy = -nb.q(0, tip + 1), dz = -nb.q(0, tip + 2);
  const double dy_exact = wy * std::pow(L, 4) / (8 * E * Iz), dz_exact = wz * std::pow(L, 4) / (8 * E * Iy);
  const StressData st = ReadStressFile(dir.path("st.h5"));
  const long last = st.time_s.size() - 1;
  const double s_top = st.stress_Pa[0](0, 0), s_z = st.stress_Pa[0](0, 1);
  const double s_top_exact = wy * L * L / 2 * (h / 2) / Iz, s_z_exact = wz * L * L / 2 * (b / 2) / Iy;
  std::printf("spatial strip cantilever: tip y %.6g m (closed form %.6g, %.2e off), z %.6g m (%.6g, %.2e off); root "
              "stress top %.5g MPa (%.5g, %.2e off), +z %.5g MPa (%.5g, %.2e off); change to the end %.1e, %.1e\n",
              dy, dy_exact, dy / dy_exact - 1, dz, dz_exact, dz / dz_exact - 1, s_top / 1e6, s_top_exact / 1e6,
              s_top / s_top_exact - 1, s_z / 1e6, s_z_exact / 1e6, s_z / s_z_exact - 1,
              std::abs(st.stress_Pa[0](last, 0) / s_top - 1), std::abs(st.stress_Pa[0](last, 1) / s_z - 1));
  // Lumped node loads against the uniform load's closed form, and the geometry at a 1.4 %
  // deflection: the planar test measured 0.09 % on the deflection.
  EXPECT_NEAR(dy / dy_exact, 1.0, 5e-3);
  EXPECT_NEAR(dz / dz_exact, 1.0, 5e-3);
  EXPECT_NEAR(s_top / s_top_exact, 1.0, 2e-3);  // tension on top: the strip hangs
  EXPECT_NEAR(s_z / s_z_exact, 1.0, 2e-3);
  EXPECT_NEAR(st.stress_Pa[0](last, 0) / s_top, 1.0, 1e-4);  // preloaded: it stays put
  EXPECT_NEAR(st.stress_Pa[0](last, 1) / s_z, 1.0, 1e-4);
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
