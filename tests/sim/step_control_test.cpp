// The step and order control of the integrator (docs/multibody.md §6, issue 11): with SUNDIALS'
// plain dense LU of the badly conditioned iteration matrix IDA is trapped at order 1 with a
// failing error test on the flexible slider-crank; the equilibrated LU (the default) and, with the
// plain LU, `max_step_growth = 1.5` get it out; the automatic order limit lowers the order of the
// four-bar with very stiff links. References: the same scenes at fixed low order limits.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "common/trajectory_file.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {

struct SimRun {
  long steps = 0, failures = 0;
  bool lowered = false;
  TrajectoryData trajectory;
};

// Runs flexstress-sim on `scene` with `args`; the step statistics come from its summary lines.
SimRun Simulate(const TempDir& dir, const std::string& scene, const std::string& args, const std::string& name) {
  const CommandResult r = RunTool("flexstress-sim", "--scene " + scene + " " + args + " -o " + dir.path(name + ".h5"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  SimRun run;
  auto summary = [&](const std::string& key) {
    const size_t at = r.output.find("summary: " + key + " = ");
    return at == std::string::npos ? -1L : std::stol(r.output.substr(at + key.size() + 12));
  };
  run.steps = summary("ida_steps");
  run.failures = summary("ida_error_test_failures");
  run.lowered = r.output.find("BDF order limit lowered") != std::string::npos;
  run.trajectory = ReadTrajectoryFile(dir.path(name + ".h5"));
  return run;
}

double MaxDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).cwiseAbs().maxCoeff(); }

// pipelines/slider_crank's scene with the rod's modes written into `dir`, then `settings`.
std::string SliderCrank(const TempDir& dir, const std::string& settings) {
  const std::string src = FLEXSTRESS_SOURCE_DIR;
  const CommandResult fea = RunTool("flexstress-fea", "modes -q --model " + src + "/pipelines/slider_crank/rod.toml -o " + dir.path("rod.h5"));
  EXPECT_EQ(fea.exit_code, 0) << fea.output;
  return src + "/pipelines/slider_crank/scene.toml --modes rod=" + dir.path("rod.h5") + " " + settings;
}

TEST(StepControl, SliderCrankIsNotTrappedAtLowOrder) {
  TempDir dir;
  const std::string scene = SliderCrank(dir, "");
  const SimRun reference = Simulate(dir, scene, "--set time.max_order=3 --set time.automatic_order=false", "reference");
  const SimRun defaults = Simulate(dir, scene, "", "defaults");
  const SimRun growth = Simulate(dir, scene, "--set time.equilibrate=false --set time.max_step_growth=1.5", "growth");
  const SimRun plain = Simulate(dir, scene, "--set time.equilibrate=false --set time.automatic_order=false", "plain");
  const SimRun plain_trap = Simulate(dir, scene, "--set time.equilibrate=false", "plain_trap");
  // Measured with the plain LU at order limit 4: 24 807 steps, 19 347 of them failed (order 1
  // from t = 0.0733 s to the end); equilibrated 3 707 steps and 70 failures; plain at growth 1.5:
  // 5 144 steps and 88 failures; plain with the automatic control, which cuts the growth to 1.25
  // in the trap: 5 074 and 329.
  std::printf("slider-crank, 2 modes, 3 %%: reference (order <= 3) %ld steps / %ld failures; defaults %ld / %ld; "
              "plain LU, growth 1.5 %ld / %ld; plain LU, trap control %ld / %ld; plain LU, no control %ld / %ld\n",
              reference.steps, reference.failures, defaults.steps, defaults.failures, growth.steps, growth.failures,
              plain_trap.steps, plain_trap.failures, plain.steps, plain.failures);
  // The control: the plain LU is trapped (the test's scene still shows what it guards against).
  EXPECT_GT(plain.failures, plain.steps / 2);
  for (const SimRun* r : {&defaults, &growth, &plain_trap}) {
    EXPECT_LT(r->steps, 2 * reference.steps);
    EXPECT_LT(r->failures, r->steps / 10);
    // Both integrate the same equations to rtol 1e-8: the modal coordinates agree to 1e-5 of their range.
    const Eigen::MatrixXd& a = r->trajectory.bodies[1].a;
    const Eigen::MatrixXd& a_ref = reference.trajectory.bodies[1].a;
    const double range = a_ref.col(0).maxCoeff() - a_ref.col(0).minCoeff();
    EXPECT_LT(MaxDifference(a, a_ref), 1e-5 * range);
  }
}

TEST(StepControl, OrderOneTrapIsLeftByASmallerGrowth) {
  // The slider-crank with 1 mode at 5 % damping, rtol 1e-6 (a cell of bench/sim_cost.sh): with the
  // equilibrated LU a burst of error-test failures at t = 0.0584 s still puts IDA at order 1,
  // where it stays, every other step failing, to the end (7 513 steps, 6 363 failing, without the
  // automatic control). The control sees the failing window at order 1, keeps the order limit and
  // cuts the step growth from 2 to 1.25: 2 339 steps, 285 failing.
  TempDir dir;
  const std::string scene = SliderCrank(dir, "--set bodies.rod.modes_used=1 --set bodies.rod.damping_ratio=0.05 --set time.rtol=1e-6 --set time.atol=1e-8");
  const SimRun reference = Simulate(dir, scene, "--set time.max_order=3 --set time.automatic_order=false", "reference");
  const SimRun automatic = Simulate(dir, scene, "", "automatic");
  const SimRun uncontrolled = Simulate(dir, scene, "--set time.automatic_order=false", "uncontrolled");
  std::printf("slider-crank, 1 mode, 5 %%, rtol 1e-6: reference (order <= 3) %ld steps / %ld failures; automatic %ld / %ld, "
              "order lowered: %d; no control %ld / %ld\n", reference.steps, reference.failures, automatic.steps,
              automatic.failures, automatic.lowered, uncontrolled.steps, uncontrolled.failures);
  EXPECT_GT(uncontrolled.failures, uncontrolled.steps / 2);  // the trap the control must leave
  EXPECT_LT(automatic.steps, 2 * reference.steps);           // measured 2 339 against 1 528
  EXPECT_LT(automatic.failures, automatic.steps / 5);
  EXPECT_FALSE(automatic.lowered);  // the order limit is not what a trap needs
  const Eigen::MatrixXd& a = automatic.trajectory.bodies[1].a, &a_ref = reference.trajectory.bodies[1].a;
  EXPECT_LT(MaxDifference(a, a_ref), 1e-3 * (a_ref.col(0).maxCoeff() - a_ref.col(0).minCoeff()));  // rtol 1e-6
}

TEST(StepControl, AutomaticOrderLimitOnVeryStiffLinks) {
  // The four-bar with links 1e6 times stiffer (modes near 3e5 rad/s, 3 % damping): at order 4
  // without the automatic limit the error test fails on a large share of the steps (with the
  // plain LU 17 965 of 46 978 over 5 cycles); with it (the default) the order goes down to 2
  // (A-stable) within the first crank cycle.
  TempDir dir;
  const std::string src = FLEXSTRESS_SOURCE_DIR;
  for (const char* link : {"coupler", "follower"}) {
    ASSERT_EQ(RunTool("flexstress-fea", std::string("modes -q --model ") + src + "/pipelines/fourbar/" + link +
                                            ".toml --set material.E_Pa=71e15 -o " + dir.path(std::string(link) + ".h5"))
                  .exit_code,
              0);
  }
  const std::string scene = src + "/pipelines/fourbar/scene.toml --modes coupler=" + dir.path("coupler.h5") +
                            " --modes follower=" + dir.path("follower.h5") + " --set time.t_end_cycles=2";
  const SimRun reference = Simulate(dir, scene, "--set time.max_order=2 --set time.automatic_order=false", "reference");
  const SimRun automatic = Simulate(dir, scene, "", "automatic");
  const SimRun fixed = Simulate(dir, scene, "--set time.automatic_order=false", "fixed");
  std::printf("stiff four-bar: order <= 2 %ld steps / %ld failures; automatic %ld / %ld, lowered: %d; "
              "fixed limit 4 %ld / %ld\n", reference.steps, reference.failures, automatic.steps, automatic.failures,
              automatic.lowered, fixed.steps, fixed.failures);
  EXPECT_TRUE(automatic.lowered);
  // As cheap as the A-stable order 2 throughout (to 1.5x); the fixed limit fails more (measured
  // with the equilibrated LU: 5 038 failures against 4 078 in 2 cycles).
  EXPECT_LT(automatic.steps, 1.5 * reference.steps);
  EXPECT_LT(automatic.failures, 1.5 * reference.failures);
  EXPECT_GT(fixed.failures, automatic.failures);
  // The crank angle histories agree (the links are all but rigid): the coupler's rotation.
  const Eigen::MatrixXd& g = automatic.trajectory.bodies[1].g, &g_ref = reference.trajectory.bodies[1].g;
  EXPECT_LT(MaxDifference(g, g_ref), 1e-6);
}

TEST(StepControl, ScaledAtolLeavesTheTrapOfTheStiffModesVelocities) {
  // The slider-crank with 1 mode at 5 % damping, rtol 1e-8 (a cell of bench/sim_cost.sh): with one
  // atol for every unknown, IDA falls to order 1 at the outer dead centre (t = 0.0419 s) and takes
  // 22 714 steps (the order <= 3 run: 4 573). There the Newton iteration with the matrix of
  // an earlier step cannot settle the modal velocity to atol 1e-10 (docs/multibody.md §6, "Error
  // weights"). With `error_weights = "scaled"` the modal velocity's atol is omega atol: 2 005
  // steps. References: the same cell at a fixed order limit 3, and at rtol 1e-11.
  TempDir dir;
  const std::string scene = SliderCrank(dir, "--set bodies.rod.modes_used=1 --set bodies.rod.damping_ratio=0.05");
  const SimRun fine = Simulate(dir, scene, "--set time.rtol=1e-11 --set time.atol=1e-13", "fine");
  const SimRun order3 = Simulate(dir, scene, "--set time.max_order=3 --set time.automatic_order=false", "order3");
  const SimRun uniform = Simulate(dir, scene, "", "uniform");
  const SimRun scaled = Simulate(dir, scene, "--set time.error_weights=scaled", "scaled");
  std::printf("slider-crank, 1 mode, 5 %%, rtol 1e-8: order <= 3 %ld steps / %ld failures; uniform atol %ld / %ld; "
              "scaled atol %ld / %ld\n", order3.steps, order3.failures, uniform.steps, uniform.failures, scaled.steps,
              scaled.failures);
  EXPECT_GT(uniform.steps, 3 * order3.steps);  // the trap (measured 22 714 against 4 573)
  EXPECT_LT(scaled.steps, order3.steps);       // measured 2 005
  // Both to rtol 1e-8 against rtol 1e-11, in the first mode's coordinate (of its range): measured
  // 2.4e-5 with one atol (its trapped run) and 6.5e-6 scaled.
  const Eigen::MatrixXd& a_ref = fine.trajectory.bodies[1].a;
  const double range = a_ref.col(0).maxCoeff() - a_ref.col(0).minCoeff();
  std::printf("first mode's coordinate against rtol 1e-11, of its range: uniform %.2g, scaled %.2g\n",
              MaxDifference(uniform.trajectory.bodies[1].a, a_ref) / range, MaxDifference(scaled.trajectory.bodies[1].a, a_ref) / range);
  EXPECT_LT(MaxDifference(uniform.trajectory.bodies[1].a, a_ref), 1e-4 * range);
  EXPECT_LT(MaxDifference(scaled.trajectory.bodies[1].a, a_ref), 1e-4 * range);
  // A value that is neither is refused by name.
  const CommandResult bad = RunTool("flexstress-sim", "--scene " + scene + " --set time.error_weights=omega -o " + dir.path("bad.h5"));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.output.find("error_weights"), std::string::npos) << bad.output;
  EXPECT_NE(bad.output.find("uniform"), std::string::npos) << bad.output;
}

}  // namespace
}  // namespace flexstress::testing
