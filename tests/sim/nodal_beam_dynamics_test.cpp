// Nodal beams in motion: energy of a free pendulum, the Kane-Ryan-Banerjee spin-up against a
// linear floating-frame model, and agreement with a many-mode modal body at small loads.
#include <cmath>
#include <cstdio>
#include <sstream>

#include <gtest/gtest.h>

#include "common/modes_file.h"
#include "common/stress_file.h"
#include "fea/fea_run.h"
#include "tests/sim/multibody_fixtures.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {


class NodalPendulum : public ::testing::TestWithParam<const char*> {};

TEST_P(NodalPendulum, EnergyConservedUndamped) {
  TempDir dir;
  WriteText(dir.path("soft.toml"), LinkModelToml(SoftLink(8)));
  WriteText(dir.path("p.toml"),
            std::string("[scene]\nkind = \"multibody\"\ngravity_m_s2 = [0, -9.81, 0]\n[time]\nt_end_s = 0.5\n"
                        "output_step_s = 0.002\nrtol = 1e-10\natol = 1e-13\n"
                        "[[bodies]]\nname = \"link\"\ntype = \"nodal_beam\"\nmodel = \"soft.toml\"\nmass = \"") +
                GetParam() + "\"\n"
                "[[joints]]\nname = \"pin\"\ntype = \"revolute\"\nbody1 = \"ground\"\nbody2 = \"link\"\nnode2 = 1\n");
  const sim::MultibodyResult r = SimulateSceneFile(dir.path("p.toml"));
  const Eigen::MatrixXd& e = r.trajectory.energy_J;
  const Eigen::VectorXd E = e.rowwise().sum();
  const double scale = e.col(1).cwiseAbs().maxCoeff();  // m g L / 2 of the swing
  const double strain = e.col(2).maxCoeff();
  const double drift = (E.array() - E[0]).abs().maxCoeff() / scale;
  std::printf("nodal pendulum, %s mass: energy drift %.2e of the swing energy, peak strain energy %.2e of it\n",
              GetParam(), drift, strain / scale);
  EXPECT_GT(strain / scale, 1e-5);  // it really bends
  EXPECT_LT(drift, 1e-6);  // measured 1.4e-7 lumped, 7e-9 consistent: BDF damps the unresolved high modes
  // The swing: the free end passes below the pin within a quarter period (about 0.4 s).
  const Eigen::MatrixXd& nodes = r.trajectory.Body("link", "p.toml").nodal.q;
  EXPECT_LT(nodes.col(3 * 8 + 1).minCoeff(), -0.9);
}
INSTANTIATE_TEST_SUITE_P(Mass, NodalPendulum, ::testing::Values("lumped", "consistent"));

TEST(NodalBadInput, RefusalsNameTheItem) {
  TempDir dir;
  WriteText(dir.path("soft.toml"), LinkModelToml(SoftLink(8)));
  const std::string scene =
      "[scene]\nkind = \"multibody\"\n[time]\nt_end_s = 0.01\noutput_step_s = 0.005\n"
      "[[bodies]]\nname = \"link\"\ntype = \"nodal_beam\"\nmodel = \"soft.toml\"\n"
      "[[joints]]\nname = \"pin\"\ntype = \"revolute\"\nbody1 = \"ground\"\nbody2 = \"link\"\nnode2 = 1\n";
  struct Case {
    std::string what, scene, args, message;
  };
  const Case cases[] = {
      {"joint on a node the beam lacks", ReplaceFirst(scene, "node2 = 1", "node2 = 99"), "", "nodal beam 'link' has no node 99"},
      {"consistent mass in a spatial scene",
       ReplaceFirst(ReplaceFirst(scene, "[time]", "gravity_m_s2 = [0, 0, -9.81]\n[time]"), "model = \"soft.toml\"",
                    "model = \"soft.toml\"\nmass = \"consistent\""),
       "", "nodal beam 'link': mass = \"consistent\" is planar only"},

      {"--modes on a nodal beam", scene, "--modes link=x.h5", "is a nodal beam, which has no modes file"},
      {"a solid model", ReplaceFirst(scene, "model = \"soft.toml\"", "model = \"block.toml\""), "",
       "is a solid model; a nodal beam is made of frame elements"},
      {"damping without supports", ReplaceFirst(scene, "model = \"soft.toml\"", "model = \"free.toml\"\ndamping_ratio = 0.02"), "",
       "give damping_omega_rad_s"},
  };
  WriteText(dir.path("pts.toml"), "[[points]]\nname = \"p\"\nbody = \"link\"\nelement = 42\nfibre = \"top\"\n");
  std::string free_model = LinkModelToml(SoftLink(8));
  free_model = free_model.substr(0, free_model.find("[[supports]]")) + free_model.substr(free_model.find("[modes]"));
  WriteText(dir.path("free.toml"), free_model);
  std::string block = ReadText(SourcePath("tests/fuzz/seeds/body_model/block_hex20_msh.toml"));
  WriteText(dir.path("block.toml"), ReplaceFirst(block, "\"block_hex20.msh\"", "\"" + SourcePath("tests/data/solid/block_hex20.msh") + "\""));
  for (const auto& c : cases) {
    WriteText(dir.path("s.toml"), c.scene);
    const CommandResult r = RunTool("flexstress-sim", "--scene " + dir.path("s.toml") + " -o " + dir.path("t.h5") + " -q " + c.args);
    EXPECT_EQ(r.exit_code, 1) << c.what << ": " << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.what << ": " << r.output;
    EXPECT_FALSE(FileExists(dir.path("t.h5"))) << c.what;
  }
  // Stress points on nodal beams are recover's: a point on a missing element is refused there.
  // An undamped nodal beam is warned about before the run, with -q too; a damped one is not, nor
  // an undamped one under generalised-alpha, which damps the element modes numerically, unless
  // rho_inf = 1, which damps nothing (the trapezoidal rule).
  const std::string alpha_keys = "[time]\nintegrator = \"generalized_alpha\"\nstep_s = 1e-3\n";
  struct Warned {
    std::string name, scene;
    bool warned;
  };
  const Warned runs[] = {
      {"t", scene, true},
      {"d", ReplaceFirst(scene, "model = \"soft.toml\"", "model = \"soft.toml\"\ndamping_ratio = 1e-3"), false},
      {"g", ReplaceFirst(scene, "[time]\n", alpha_keys), false},
      {"g1", ReplaceFirst(scene, "[time]\n", alpha_keys + "rho_inf = 1\n"), true},
  };
  for (const auto& w : runs) {
    WriteText(dir.path(w.name + ".toml"), w.scene);
    const CommandResult run = RunTool("flexstress-sim", "--scene " + dir.path(w.name + ".toml") + " -o " +
                                                            dir.path(w.name + ".h5") + " -q");
    ASSERT_EQ(run.exit_code, 0) << w.name << ": " << run.output;
    if (w.warned) {
      EXPECT_NE(run.output.find("warning: nodal beam 'link' is undamped"), std::string::npos) << w.name << ": " << run.output;
    } else {
      EXPECT_EQ(run.output.find("undamped"), std::string::npos) << w.name << ": " << run.output;
    }
  }
  // Stress points on nodal beams are recover's: a point on a missing element is refused there.
  const CommandResult r = RunTool("flexstress-recover", "-q --trajectory " + dir.path("t.h5") + " --points " +
                                                            dir.path("pts.toml") + " -o " + dir.path("s.h5"));
  EXPECT_EQ(r.exit_code, 1) << "point on a missing element: " << r.output;
  EXPECT_NE(r.output.find("nodal beam 'link' has no element 42"), std::string::npos) << r.output;
  EXPECT_FALSE(FileExists(dir.path("s.h5")));
}

// Kane, Ryan & Banerjee (1987): a cantilever (L = 10 m, rho A = 1.2 kg/m, EI = 1.4e4 N m^2,
// EA = 2.8e7 N) on a hub spun up as Omega = (Os/Ts)(t - Ts/(2 pi) sin(2 pi t/Ts)) to Os = 6 rad/s
// over Ts = 15 s, then held. Above the first bending frequency (3.8 rad/s) the linear
// floating-frame model, which has centrifugal softening but no stiffening, diverges; the
// geometrically exact beam stays bounded and settles back towards zero deflection.
double HubAngle(double t) {
  const double Os = 6.0, Ts = 15.0;
  if (t < Ts) return Os / Ts * (t * t / 2 + std::pow(Ts / (2 * M_PI), 2) * (std::cos(2 * M_PI * t / Ts) - 1));
  return Os * (t - Ts / 2);
}

std::string KaneBeamToml(int elements) {
  // E = 7e10 Pa: A = 4e-4 m^2, I = 2e-7 m^4, rho = 3000 kg/m^3 give the published EA, EI, rho A.
  std::ostringstream t;
  t << "[body]\nname = \"kane\"\nkind = \"planar_frame\"\nmass = \"lumped\"\n[material]\nE_Pa = 7e10\nnu = 0.3\n"
       "rho_kg_m3 = 3000\n[section]\nshape = \"general\"\nA_m2 = 4e-4\nIz_m4 = 2e-7\n[mesh]\n"
       "line = { from_m = [0, 0, 0], to_m = [10, 0, 0], elements = " << elements << " }\n"
       "[[supports]]\nnode = 1\ndofs = [\"ux\", \"uy\", \"rz\"]\n[modes]\ncount = 4\n"
       "[influence]\ncase_set = \"planar\"\nload_nodes = [1]\n";
  return t.str();
}

std::string KaneScene(const std::string& body, double t_end_s) {
  return "[scene]\nkind = \"multibody\"\n[time]\nt_end_s = " + std::to_string(t_end_s) + "\noutput_step_s = 0.05\nrtol = 1e-6\natol = 1e-8\n" + body +
         "[[joints]]\nname = \"hub\"\ntype = \"revolute\"\nbody1 = \"ground\"\nbody2 = \"beam\"\nnode2 = 1\n"
         "[[drivers]]\nname = \"spin\"\njoint = \"hub\"\nmotion = \"table\"\ntable_file = \"hub.csv\"\n";
}

TEST(KaneSpinUp, NodalBeamStaysBoundedWhileLinearFloatingFrameDiverges) {
  TempDir dir;
  const int n = 8;
  WriteText(dir.path("kane.toml"), KaneBeamToml(n));
  std::ostringstream hub;
  hub.precision(17);
  hub << "t_s,value\n";
  for (int k = 0; k <= 1000; ++k) hub << 0.02 * k << "," << HubAngle(0.02 * k) << "\n";
  WriteText(dir.path("hub.csv"), hub.str());

  // Nodal: tip deflection normal to the hub's x axis, in the hub frame.
  WriteText(dir.path("nodal.toml"), KaneScene("[[bodies]]\nname = \"beam\"\ntype = \"nodal_beam\"\nmodel = \"kane.toml\"\n", 18));
  const sim::MultibodyResult rn = SimulateSceneFile(dir.path("nodal.toml"));
  const Eigen::MatrixXd& s = rn.trajectory.Body("beam", "nodal.toml").nodal.q;
  const Eigen::VectorXd& t = rn.trajectory.time_s;
  Eigen::VectorXd tip_nodal(t.size());
  for (long k = 0; k < t.size(); ++k) {
    const double a = HubAngle(t[k]);
    tip_nodal[k] = -std::sin(a) * s(k, 3 * n) + std::cos(a) * s(k, 3 * n + 1);
  }

  // Linear FFRF: cantilever modes with the body frame clamped to the hub.
  fea::ModesOptions o;
  o.model_path = dir.path("kane.toml");
  o.output_path = dir.path("kane_modes.h5");
  o.quiet = true;
  fea::RunModes(o);
  WriteText(dir.path("modal.toml"), KaneScene("[[bodies]]\nname = \"beam\"\ntype = \"flexible\"\nmodes_file = "
                                              "\"kane_modes.h5\"\nmodes_used = 4\n", 11));
  const sim::MultibodyResult rm = SimulateSceneFile(dir.path("modal.toml"));
  const ModesData md = ReadModesFile(o.output_path);
  const Eigen::VectorXd& tm = rm.trajectory.time_s;
  Eigen::VectorXd tip_modal = Eigen::VectorXd::Zero(tm.size());
  for (int i = 0; i < 4; ++i) tip_modal += rm.trajectory.bodies[0].a.col(i) * md.Translation(i, n).y();

  double max_nodal = 0, late_nodal = 0;
  for (long k = 0; k < t.size(); ++k) {
    max_nodal = std::max(max_nodal, std::abs(tip_nodal[k]));
    if (t[k] >= 16.0) late_nodal = std::max(late_nodal, std::abs(tip_nodal[k]));
    if (k % 20 == 0) {
      std::printf("Kane spin-up t = %5.2f s: tip deflection nodal %+.4f m", t[k], tip_nodal[k]);
      if (k < tm.size()) std::printf(", linear FFRF %+.4e m", tip_modal[k]);
      std::printf("\n");
    }
  }
  const double max_modal = tip_modal.cwiseAbs().maxCoeff();
  std::printf("Kane spin-up: max |tip| nodal %.4f m (after 16 s %.4f m), linear FFRF %.3e m by t = %.1f s\n", max_nodal,
              late_nodal, max_modal, tm[tm.size() - 1]);
  // Published nodal answer (Kane et al. 1987, Fig. 4; Simo & Vu-Quoc 1987): a dip of about
  // -0.5 m during the spin-up, small oscillations about zero at constant speed.
  EXPECT_GT(max_nodal, 0.2);
  EXPECT_LT(max_nodal, 1.0);
  EXPECT_LT(late_nodal, 0.25 * max_nodal);
  // Linear: growing without bound once Omega exceeds the first frequency.
  EXPECT_GT(max_modal, 10.0);
  EXPECT_GT(std::abs(tip_modal[tm.size() - 1]), 10 * max_nodal);

  // Stiffened modal (docs/stiffening.md): the centrifugal tension's geometric stiffness keeps it
  // bounded, and its tip follows the nodal beam within 5 % of the nodal peak over the whole run
  // (the tolerance; measured 1.9 %, which includes the 8-element nodal beam's own error).
  WriteText(dir.path("stiffened.toml"), KaneScene("[[bodies]]\nname = \"beam\"\ntype = \"flexible\"\nmodes_file = "
                                                  "\"kane_modes.h5\"\nmodes_used = 4\nstiffening = \"on\"\n", 18));
  const sim::MultibodyResult rk = SimulateSceneFile(dir.path("stiffened.toml"));
  ASSERT_EQ(rk.trajectory.time_s.size(), t.size());
  double worst = 0, max_kg = 0;
  for (long k = 0; k < t.size(); ++k) {
    double tip_kg = 0;
    for (int i = 0; i < 4; ++i) tip_kg += rk.trajectory.bodies[0].a(k, i) * md.Translation(i, n).y();
    max_kg = std::max(max_kg, std::abs(tip_kg));
    worst = std::max(worst, std::abs(tip_kg - tip_nodal[k]));
  }
  std::printf("Kane spin-up: max |tip| stiffened modal %.4f m; largest difference from the nodal beam %.4f m = %.2f %% of "
              "the nodal peak\n", max_kg, worst, 100 * worst / max_nodal);
  EXPECT_LT(worst, 0.05 * max_nodal);
}

// Slow four-bar (60 rpm, gravity): axial forces near 2 % of the Euler load. The nodal links and
// 8-mode modal links with the same damping per mode (the nodal beam's stiffness-proportional
// ratios zeta_k = zeta_1 omega_k / omega_1) must give the same midspan stresses.
TEST(NodalFourBar, AgreesWithManyModeModalLinksAtSmallLoads) {
  TempDir dir;
  LinkSpec coupler;
  coupler.name = "coupler";
  coupler.modes = 8;
  coupler.end_mass_1_kg = 0.045158;
  coupler.end_mass_2_kg = 0.037513;
  LinkSpec follower = coupler;
  follower.name = "follower";
  follower.end_mass_1_kg = follower.end_mass_2_kg = 0;
  FourBarSpec spec;
  spec.rpm = 60;
  spec.cycles = 1;
  spec.outputs_per_cycle = 180;
  spec.rtol = 1e-8;
  spec.atol = 1e-10;
  spec.damping_ratio = 0.03;
  spec.flexible = true;
  spec.coupler_modes = MakeLinkModes(dir, coupler);
  spec.follower_modes = MakeLinkModes(dir, follower);
  spec.modes_used = 8;
  std::string modal = FourBarSceneToml(spec);
  size_t done = 0;
  for (const auto& path : {spec.coupler_modes, spec.follower_modes}) {
    const ModesData md = ReadModesFile(path);
    std::string z = "[";
    for (int i = 0; i < 8; ++i) z += (i ? ", " : "") + std::to_string(std::min(0.03 * md.omega_rad_s[i] / md.omega_rad_s[0], 0.99));
    const size_t at = modal.find("damping_ratio = 0.0", done);
    ASSERT_NE(at, std::string::npos);
    const size_t eol = modal.find('\n', at);
    modal.replace(at, eol - at, "damping_ratio = " + z + "]");
    done = at + 20;
  }
  WriteText(dir.path("modal.toml"), modal);
  spec.coupler_nodal_model = dir.path("coupler.toml");
  spec.follower_nodal_model = dir.path("follower.toml");
  WriteText(dir.path("nodal.toml"), FourBarSceneToml(spec));
  WriteText(dir.path("points.toml"),
            "[[points]]\nname = \"c\"\nbody = \"coupler\"\nelement = 10\nxi = 1.0\nfibre = \"top\"\n"
            "[[points]]\nname = \"f\"\nbody = \"follower\"\nelement = 10\nxi = 1.0\nfibre = \"bottom\"\n");
  const CommandResult sn = RunTool("flexstress-sim", "-q --scene " + dir.path("nodal.toml") + " -o " + dir.path("tn.h5"));
  ASSERT_EQ(sn.exit_code, 0) << sn.output;
  const CommandResult rn = RunTool("flexstress-recover", "-q --trajectory " + dir.path("tn.h5") + " --points " +
                                                             dir.path("points.toml") + " -o " + dir.path("sn.h5"));
  ASSERT_EQ(rn.exit_code, 0) << rn.output;
  const CommandResult sm = RunTool("flexstress-sim", "-q --scene " + dir.path("modal.toml") + " -o " + dir.path("tm.h5"));
  ASSERT_EQ(sm.exit_code, 0) << sm.output;
  for (const char* b : {"coupler", "follower"}) {
    const CommandResult inf = RunTool("flexstress-fea", std::string("influence --model ") + dir.path(std::string(b) + ".toml") +
                                                            " --modes " + dir.path(std::string(b) + "_modes.h5") + " -o " +
                                                            dir.path(std::string(b) + "_inf.h5") + " -q");
    ASSERT_EQ(inf.exit_code, 0) << inf.output;
  }
  const CommandResult rc = RunTool("flexstress-recover", "-q --trajectory " + dir.path("tm.h5") + " --influence " +
                                                             dir.path("coupler_inf.h5") + " --influence " +
                                                             dir.path("follower_inf.h5") + " --points " + dir.path("points.toml") +
                                                             " -o " + dir.path("sm.h5") + " --methods mam");
  ASSERT_EQ(rc.exit_code, 0) << rc.output;
  const StressData nodal = ReadStressFile(dir.path("sn.h5")), mam = ReadStressFile(dir.path("sm.h5"));
  ASSERT_EQ(nodal.methods[0], "nodal");
  ASSERT_EQ(nodal.time_s.size(), mam.time_s.size());
  for (int p = 0; p < 2; ++p) {
    // After the start from rest (3 % damping at 300 rad/s: that transient is down to 1 % by 0.5 s).
    const long k0 = nodal.time_s.size() / 2;
    const Eigen::VectorXd a = nodal.stress_Pa[0].col(p).tail(nodal.time_s.size() - k0);
    const Eigen::VectorXd b = mam.stress_Pa[0].col(p).tail(nodal.time_s.size() - k0);
    const double range = b.maxCoeff() - b.minCoeff();
    const double diff = (a - b).cwiseAbs().maxCoeff() / range;
    std::printf("slow four-bar, %s midspan: nodal vs 8-mode MAM %.2e of the range (%.3g MPa)\n", nodal.points[static_cast<size_t>(p)].c_str(),
                diff, range / 1e6);
    EXPECT_LT(diff, 0.015);  // measured 3e-3 and 6e-3; the axial force is 2 % of the Euler load
  }
}

}  // namespace
}  // namespace flexstress::testing
