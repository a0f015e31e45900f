// The paper's four-bar at reduced size (5 crank cycles, every 2 crank degrees) through the tools:
// MAM with 2 modes against the linear-elastic limit (MAM with all 8 modes of the 20-element links),
// MDM with 2 modes further from it; and the stiffness limit of METHOD.md §6.6: as E grows, MAM
// tends to QSR and MDM does not.
#include <cmath>

#include <gtest/gtest.h>

#include "common/modes_file.h"
#include "common/stress_file.h"
#include "tests/support/test_support.h"

namespace flexstress {
namespace {

using testing::ReadText;
using testing::RunTool;
using testing::TempDir;
using testing::WriteText;

class FourBarMethods : public ::testing::Test {
 protected:
  // Modes and influence of both links, with E scaled by `factor`; returns the --modes arguments.
  std::string Links(const std::string& tag, double factor) {
    std::string args;
    influence_ = "";
    for (const std::string link : {"coupler", "follower"}) {
      std::string model = ReadText(testing::SourcePath("pipelines/fourbar/" + link + ".toml"));
      model = testing::ReplaceFirst(model, "E_Pa = 71.0e9", "E_Pa = " + std::to_string(71.0e9 * factor));
      const std::string base = dir_.path(link + "_" + tag);
      WriteText(base + ".toml", model);
      EXPECT_EQ(RunTool("flexstress-fea", "modes -q --model " + base + ".toml -o " + base + "_modes.h5").exit_code, 0);
      EXPECT_EQ(RunTool("flexstress-fea", "influence -q --model " + base + ".toml --modes " + base + "_modes.h5 -o " + base +
                                              "_inf.h5").exit_code, 0);
      args += " --modes " + link + "=" + base + "_modes.h5";
      influence_ += " --influence " + base + "_inf.h5";
    }
    return args;
  }
  // Simulates the pipeline scene for `cycles` crank cycles with `modes_used` per link, or rigid
  // links, and recovers both midspans; returns the stress file.
  StressData Run(const std::string& tag, const std::string& modes_args, int modes_used, bool rigid, int cycles = 5) {
    std::string scene = ReadText(testing::SourcePath("pipelines/fourbar/scene.toml"));
    scene = testing::ReplaceFirst(scene, "t_end_cycles = 6", "t_end_cycles = " + std::to_string(cycles));
    scene = testing::ReplaceFirst(scene, "outputs_per_cycle = 360", "outputs_per_cycle = 180");
    for (int k = 0; k < 2; ++k) scene = testing::ReplaceFirst(scene, "modes_used = 2", "modes_used = " + std::to_string(modes_used));
    if (rigid) {
      for (int k = 0; k < 2; ++k) scene = testing::ReplaceFirst(scene, "type = \"flexible\"", "type = \"rigid\"");
    }
    const std::string s = dir_.path("scene_" + tag + ".toml"), t = dir_.path("traj_" + tag + ".h5");
    WriteText(s, scene);
    const auto sim = RunTool("flexstress-sim", "-q --scene " + s + modes_args + " -o " + t);
    EXPECT_EQ(sim.exit_code, 0) << sim.output;
    const std::string out = dir_.path("stress_" + tag + ".h5");
    const auto rec = RunTool("flexstress-recover", "-q --trajectory " + t + influence_ + " --points " +
                                                       testing::SourcePath("pipelines/fourbar/points.toml") + " -o " + out);
    EXPECT_EQ(rec.exit_code, 0) << rec.output;
    return ReadStressFile(out);
  }
  TempDir dir_;
  std::string influence_;
};

// Over the last crank cycle: max |x - ref| / (range of ref), for point p.
double CycleError(const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref, int p) {
  const long n = 181, start = ref.rows() - n;
  const Eigen::VectorXd r = ref.col(p).segment(start, n), s = x.col(p).segment(start, n);
  return (s - r).cwiseAbs().maxCoeff() / (r.maxCoeff() - r.minCoeff());
}

int Method(const StressData& d, const std::string& m) {
  for (size_t k = 0; k < d.methods.size(); ++k) {
    if (d.methods[k] == m) return static_cast<int>(k);
  }
  throw std::runtime_error("no method " + m);
}

TEST_F(FourBarMethods, MamWithTwoModesMatchesTheLinearElasticLimit) {
  const std::string modes = Links("base", 1.0);
  const StressData ref = Run("m8", modes, 8, false), two = Run("m2", modes, 2, false);
  const Eigen::MatrixXd& limit = ref.stress_Pa[Method(ref, "mam")];
  for (int p = 0; p < 2; ++p) {
    const double mam = CycleError(two.stress_Pa[Method(two, "mam")], limit, p);
    const double mdm = CycleError(two.stress_Pa[Method(two, "mdm")], limit, p);
    // The limit itself: MDM with all 8 modes agrees with it to 3 % of the range (MDM converges slowly).
    const double mdm8 = CycleError(ref.stress_Pa[Method(ref, "mdm")], limit, p);
    EXPECT_LT(mam, 0.01) << two.points[static_cast<size_t>(p)];
    EXPECT_GT(mdm, 3 * mam) << two.points[static_cast<size_t>(p)];
    EXPECT_LT(mdm8, 0.03) << two.points[static_cast<size_t>(p)];
    std::printf("%s: error against 8-mode MAM over the steady cycle, of its range: MAM(2) %.2e, MDM(2) %.2e, MDM(8) %.2e\n",
                two.points[static_cast<size_t>(p)].c_str(), mam, mdm, mdm8);
  }
}

// Stiff links settle within a cycle (their transients decay like exp(-zeta omega t)), so 2 cycles
// are enough here.
TEST_F(FourBarMethods, StiffnessLimitMamTendsToQsrMdmDoesNot) {
  const std::string base_modes = Links("base", 1.0);
  const StressData qsr_data = Run("qsr", base_modes, 2, true, 2);
  ASSERT_EQ(qsr_data.methods[0], "qsr");
  const Eigen::MatrixXd& qsr = qsr_data.stress_Pa[0];
  double last_mam = 1e9;
  for (const double factor : {1e2, 1e4, 1e6}) {
    const std::string tag = "E" + std::to_string(static_cast<int>(std::log10(factor)));
    const std::string modes = Links(tag, factor);
    const StressData d = Run(tag, modes, 2, false, 2);
    for (int p = 0; p < 2; ++p) {
      const double mam = CycleError(d.stress_Pa[Method(d, "mam")], qsr, p);
      const double mdm = CycleError(d.stress_Pa[Method(d, "mdm")], qsr, p);
      std::printf("E x %.0e, %s: |MAM - QSR| %.2e, |MDM - QSR| %.2e of the QSR range\n", factor,
                  d.points[static_cast<size_t>(p)].c_str(), mam, mdm);
      EXPECT_GT(mdm, 1e-2);  // MDM keeps the truncation error of its 2 modes
      if (p == 0) {
        EXPECT_LT(mam, 0.5 * last_mam);  // MAM converges to QSR
        last_mam = mam;
      }
      if (factor == 1e6) EXPECT_LT(mam, 1e-4);
    }
  }
}

// METHOD.md §6.4 on the four-bar: the coupler as a 3D frame (same link, out-of-plane section and
// 3-2-1 supports added; its first two modes are the in-plane ones), simulated, then recovered with
// the general case set (12 rigid + 9 per mode + 3 per load node) and with the planar set
// (4 + 2 per mode + 2 per load node) from the same model: the same MAM stress to 1e-9 of its range.
TEST_F(FourBarMethods, GeneralAndPlanarCaseSetsAgreeOnThePlanarScene) {
  std::string model = ReadText(testing::SourcePath("pipelines/fourbar/coupler.toml"));
  model = testing::ReplaceFirst(model, "kind = \"planar_frame\"", "kind = \"spatial_frame\"");
  model = testing::ReplaceFirst(model, "Iz_m4 = 8.673e-12", "Iz_m4 = 8.673e-12\nIy_m4 = 2.1854e-9   # b^3 h / 12\nJ_m4 = 3.47e-11");
  model = testing::ReplaceFirst(model, "dofs = [\"ux\", \"uy\"]", "dofs = [\"ux\", \"uy\", \"uz\", \"rx\"]");
  model = testing::ReplaceFirst(model, "dofs = [\"uy\"]", "dofs = [\"uy\", \"uz\"]");
  // A spatial revolute joint also transmits moments about the axes normal to its pin, so the
  // general set gets moment cases at the joint nodes.
  std::string planar_set = model,
              general_set = testing::ReplaceFirst(model, "case_set = \"planar\"", "case_set = \"general\"\nmoments = true");
  const std::string c = dir_.path("coupler3d");
  WriteText(c + "_planar.toml", planar_set);
  WriteText(c + "_general.toml", general_set);
  ASSERT_EQ(RunTool("flexstress-fea", "modes -q --model " + c + "_planar.toml -o " + c + "_modes.h5").exit_code, 0);
  int n_cases[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const std::string m = c + (k ? "_general" : "_planar");
    const auto r = RunTool("flexstress-fea", "influence --model " + m + ".toml --modes " + c + "_modes.h5 -o " + m + "_inf.h5");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto at = r.output.find("', ");
    n_cases[k] = std::stoi(r.output.substr(at + 3));
  }
  // planar: 8 modes, a third case for each mode bent out of the plane, load nodes 1 and 21
  const ModesData modes3d = ReadModesFile(c + "_modes.h5");
  int bent = 0;
  for (int i = 0; i < modes3d.n_modes(); ++i) {
    double out = 0, all = 0;  // beyond round-off: 1e-9 of the mode's largest translation
    for (int p = 0; p < modes3d.n_nodes(); ++p) {
      out = std::max(out, std::abs(modes3d.Translation(i, p).z()));
      all = std::max(all, modes3d.Translation(i, p).cwiseAbs().maxCoeff());
    }
    bent += out > 1e-9 * all ? 1 : 0;
  }
  EXPECT_GT(bent, 0);
  EXPECT_EQ(n_cases[0], 4 + 2 * 8 + bent + 2 * 2);
  EXPECT_EQ(n_cases[1], 12 + 9 * 8 + 6 * 2);  // general, with moments
  const std::string follower = ReadText(testing::SourcePath("pipelines/fourbar/follower.toml"));
  WriteText(dir_.path("follower.toml"), follower);
  ASSERT_EQ(RunTool("flexstress-fea", "modes -q --model " + dir_.path("follower.toml") + " -o " + dir_.path("f_modes.h5")).exit_code, 0);
  std::string scene = ReadText(testing::SourcePath("pipelines/fourbar/scene.toml"));
  scene = testing::ReplaceFirst(scene, "t_end_cycles = 6", "t_end_cycles = 1");
  WriteText(dir_.path("scene3d.toml"), scene);
  const auto sim = RunTool("flexstress-sim", "--scene " + dir_.path("scene3d.toml") + " --modes coupler=" + c +
                                                 "_modes.h5 --modes follower=" + dir_.path("f_modes.h5") + " -o " + dir_.path("t3d.h5"));
  ASSERT_EQ(sim.exit_code, 0) << sim.output;
  EXPECT_NE(sim.output.find("planar formulation"), std::string::npos);  // the first two 3D modes are in-plane
  WriteText(dir_.path("pts.toml"), "[[points]]\nname = \"coupler_mid\"\nbody = \"coupler\"\nelement = 10\nxi = 1.0\nfibre = \"top\"\n");
  StressData d[2];
  for (int k = 0; k < 2; ++k) {
    const std::string m = c + (k ? "_general" : "_planar");
    ASSERT_EQ(RunTool("flexstress-recover", "-q --trajectory " + dir_.path("t3d.h5") + " --influence " + m + "_inf.h5 --points " +
                                                dir_.path("pts.toml") + " --methods mam -o " + m + "_s.h5").exit_code, 0);
    d[k] = ReadStressFile(m + "_s.h5");
  }
  const Eigen::MatrixXd& p = d[0].stress_Pa[0];
  const double range = p.maxCoeff() - p.minCoeff();
  EXPECT_GT(range, 1e6);
  EXPECT_TRUE(testing::MatricesNear(d[1].stress_Pa[0], p, 1e-9, range));
  std::printf("general (%d cases) vs planar (%d cases) set: MAM differs by %.2e of the %.3g MPa range\n", n_cases[1],
              n_cases[0], (d[1].stress_Pa[0] - p).cwiseAbs().maxCoeff() / range, range / 1e6);
  // The same 3D link through the spatial formulation (out-of-plane terms now computed, and
  // round-off in the 3D mode shapes) with the general set: equal to the integration tolerance.
  const auto sim3 = RunTool("flexstress-sim", "-q --formulation spatial --scene " + dir_.path("scene3d.toml") +
                                                  " --modes coupler=" + c + "_modes.h5 --modes follower=" +
                                                  dir_.path("f_modes.h5") + " -o " + dir_.path("t3s.h5"));
  ASSERT_EQ(sim3.exit_code, 0) << sim3.output;
  ASSERT_EQ(RunTool("flexstress-recover", "-q --trajectory " + dir_.path("t3s.h5") + " --influence " + c +
                                              "_general_inf.h5 --points " + dir_.path("pts.toml") + " --methods mam -o " +
                                              dir_.path("s3s.h5")).exit_code, 0);
  const StressData spatial = ReadStressFile(dir_.path("s3s.h5"));
  EXPECT_TRUE(testing::MatricesNear(spatial.stress_Pa[0], p, 1e-5, range));
  std::printf("spatial formulation, general set vs planar formulation, planar set: %.2e of the range\n",
              (spatial.stress_Pa[0] - p).cwiseAbs().maxCoeff() / range);
}

}  // namespace
}  // namespace flexstress
