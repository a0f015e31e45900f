// Loads whose step or table times fall inside the run: the integrator stops and restarts there
// (a restart used to keep the stop time of the interval before and fail with IDA_ILL_INPUT; a
// breakpoint on an output time up to rounding failed the same way).
// Reference: the closed-form step response of one undamped mode.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "common/modes_file.h"
#include "common/trajectory_file.h"
#include "tests/sim/multibody_fixtures.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {

TEST(LoadBreakpoints, StepAndTableTimesInsideTheRun) {
  TempDir dir;
  WriteText(dir.path("beam.toml"), BeamModelToml(10, 3));
  ASSERT_EQ(RunTool("flexstress-fea", "modes -q --model " + dir.path("beam.toml") + " -o " + dir.path("modes.h5")).exit_code, 0);
  const ModesData md = ReadModesFile(dir.path("modes.h5"));
  const std::string head =
      "[time]\nt_end_s = 0.05\noutput_step_s = 0.0005\nrtol = 1e-10\natol = 1e-14\nmax_order = 5\n"
      "[[bodies]]\nname = \"beam\"\ntype = \"flexible\"\nground_fixed = true\nmodes_file = \"modes.h5\"\nmodes_used = 1\n"
      "[[loads]]\nname = \"P\"\nbody = \"beam\"\nnode = 6\ndirection = [0, -1, 0]\namplitude_N = 100.0\n";
  // A step at t0: a(t) = 0 before, (f / w^2)(1 - cos w (t - t0)) after. 0.0123 s falls between
  // outputs; 0.013 s on output 26 up to rounding (26 * 0.0005 = 0.013000000000000001), which IDA
  // refused ("tout too close to t0") until the output loop took them as one time. Both under
  // IDA and under generalised-alpha (which restarts there too).
  const double w = md.omega_rad_s[0], f = -100.0 * md.Translation(0, 5).y();
  for (const double t0 : {0.0123, 0.013}) {
    for (const std::string integrator : {"", "integrator = \"generalized_alpha\"\nstep_s = 1e-5\n"}) {
      std::string scene = head + "history = \"step\"\nt_start_s = " + std::to_string(t0) + "\n";
      scene.insert(scene.find("[[bodies]]"), integrator);
      WriteText(dir.path("step.toml"), scene);
      const CommandResult r = RunTool("flexstress-sim", "-q --scene " + dir.path("step.toml") + " -o " + dir.path("step.h5"));
      ASSERT_EQ(r.exit_code, 0) << r.output;
      const TrajectoryData tr = ReadTrajectoryFile(dir.path("step.h5"));
      double worst = 0;
      for (long k = 0; k < tr.time_s.size(); ++k) {
        const double t = tr.time_s[k];
        const double exact = t < t0 ? 0.0 : f / (w * w) * (1 - std::cos(w * (t - t0)));
        worst = std::max(worst, std::abs(tr.bodies[0].a(k, 0) - exact));
      }
      const bool alpha = !integrator.empty();
      std::printf("step at t = %.4f s inside the run, %s: max |a - closed form| = %.2e of f/w^2\n", t0,
                  alpha ? "generalised-alpha" : "IDA", worst / (std::abs(f) / (w * w)));
      // measured 7e-10 (IDA) and 8.8e-7 (generalised-alpha at 1e-5 s, the second-order phase error)
      EXPECT_LT(worst, (alpha ? 1e-5 : 1e-6) * std::abs(f) / (w * w)) << t0 << (alpha ? " generalised-alpha" : " IDA");
    }
  }
  // A table with rows inside the run, and a harmonic: both run to the end.
  WriteText(dir.path("load.csv"), "t_s,value\n0,0\n0.01,1\n0.02,0.5\n0.04,0.5\n");
  WriteText(dir.path("table.toml"), head + "history = \"table\"\ntable_file = \"load.csv\"\n");
  CommandResult r = RunTool("flexstress-sim", "-q --scene " + dir.path("table.toml") + " -o " + dir.path("table.h5"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // A step force on the (rigid-link) four-bar's coupler pin C, after the start: a multibody scene.
  FourBarSpec spec;
  spec.cycles = 0.5;
  WriteText(dir.path("fourbar.toml"), FourBarSceneToml(spec) + "[[loads]]\nname = \"kick\"\nbody = \"coupler\"\nnode = 21\n"
                                                                "direction = [0, 1, 0]\namplitude_N = 1.0\nhistory = \"step\"\n"
                                                                "t_start_s = 0.03\n");
  r = RunTool("flexstress-sim", "-q --scene " + dir.path("fourbar.toml") + " -o " + dir.path("fourbar.h5"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

}  // namespace
}  // namespace flexstress::testing
