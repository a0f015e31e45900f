// The generalised-alpha integrator (sim/run/generalized_alpha.h): the scheme's closed-form
// properties on a linear oscillator, second-order convergence to IDA on a double pendulum (a DAE
// with constraints), and a nodal beam against IDA.
#include <cmath>
#include <cstdio>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "sim/run/generalized_alpha.h"
#include "tests/sim/multibody_fixtures.h"
#include "tests/support/test_support.h"

namespace flexstress::testing {
namespace {

// x' = v, v' = -omega^2 x as F(t, y, y') = 0, with its exact iteration matrix.
struct Oscillator {
  double omega = 1;
  sim::IdaIntegrator::Residual residual() const {
    const double w2 = omega * omega;
    return [w2](double, const Eigen::Ref<const Eigen::VectorXd>& y, const Eigen::Ref<const Eigen::VectorXd>& yp,
                Eigen::Ref<Eigen::VectorXd> r) {
      r[0] = yp[0] - y[1];
      r[1] = yp[1] + w2 * y[0];
    };
  }
  sim::IdaIntegrator::Jacobian jacobian() const {
    const double w2 = omega * omega;
    return [w2](double, double cj, const Eigen::Ref<const Eigen::VectorXd>&, const Eigen::Ref<const Eigen::VectorXd>&,
                Eigen::Ref<Eigen::MatrixXd> J) {
      J << cj, -1, w2, cj;
    };
  }
  // x(t) from x(0) = 1, v(0) = 0 after `steps` steps of h.
  Eigen::VectorXd Run(double rho_inf, double h, int steps, sim::IdaStats* stats = nullptr) const {
    sim::GeneralizedAlphaSettings s;
    s.rho_inf = rho_inf;
    s.step_s = h;
    s.rtol = 1e-14;
    s.atol = Eigen::VectorXd::Constant(2, 1e-16);
    s.newton_tolerance = 1;  // linear: Newton is exact in one iteration
    sim::GeneralizedAlphaIntegrator ga(2, 2, residual(), jacobian(), {}, s, "oscillator");
    const Eigen::VectorXd y0 = Eigen::Vector2d(1, 0), yp0 = Eigen::Vector2d(0, -omega * omega);
    ga.Start(0, y0, yp0);
    Eigen::VectorXd y, yp;
    ga.Advance(h * steps, y, yp);
    if (stats) *stats = ga.stats();
    return y;
  }
};

// rho_inf = 1 is the trapezoidal rule: |amplification| = 1 and the phase per step is
// 2 atan(h omega / 2), exactly.
TEST(GeneralizedAlpha, RhoOneIsTheTrapezoidalRule) {
  Oscillator o;
  o.omega = 3.0;
  const double h = 0.5 / o.omega;
  const int n = 1000;
  sim::IdaStats stats;
  const Eigen::VectorXd y = o.Run(1.0, h, n, &stats);
  const double phase = n * 2 * std::atan(h * o.omega / 2);
  // Linear: Newton converges in one correction (the second only confirms it), and the one
  // matrix serves every step.
  EXPECT_EQ(stats.steps, n);
  EXPECT_EQ(stats.residual_evals, 2 * n);
  EXPECT_EQ(stats.jacobian_evals, 1);
  EXPECT_EQ(stats.nonlinear_failures, 0);
  EXPECT_NEAR(y[0], std::cos(phase), 1e-10);
  EXPECT_NEAR(y[1], -o.omega * std::sin(phase), 1e-9);
  EXPECT_NEAR(std::hypot(y[0], y[1] / o.omega), 1.0, 1e-12);
}

// The scheme's amplification matrix over one step, in (x, v, h x', h v'), from one step of each
// unit start. Its spectral radius is rho_inf for a mode far above the step (h omega = 1e8: the
// scheme's damping of unresolved modes; 0 annihilates them), and 1 - O((h omega)^3), never above
// 1, for a resolved one (h omega = 0.05). At infinite frequency -rho_inf is a double eigenvalue
// with a Jordan block, so at finite h omega the radius is off by O((h omega)^-1/2): 6e-4 at 1e6.
Eigen::Matrix4d Amplification(double rho_inf, double omega, double h) {
  Oscillator o;
  o.omega = omega;
  sim::GeneralizedAlphaSettings s;
  s.rho_inf = rho_inf;
  s.step_s = h;
  s.rtol = 1e-14;
  s.atol = Eigen::VectorXd::Constant(2, 1e-16);
  s.newton_tolerance = 1;
  Eigen::Matrix4d A;
  for (int k = 0; k < 4; ++k) {
    Eigen::Vector4d e = Eigen::Vector4d::Zero();
    e[k] = 1;
    sim::GeneralizedAlphaIntegrator ga(2, 2, o.residual(), o.jacobian(), {}, s, "oscillator");
    ga.Start(0, e.head(2), e.tail(2) / h);
    Eigen::VectorXd y, yp;
    ga.Advance(h, y, yp);
    A.col(k) << y, h * yp;
  }
  return A;
}

TEST(GeneralizedAlpha, SpectralRadiusIsRhoInfForUnresolvedModes) {
  for (double rho : {0.0, 0.5, 0.8, 1.0}) {
    const double unresolved = Amplification(rho, 1e8, 1.0).eigenvalues().cwiseAbs().maxCoeff();
    const double resolved = Amplification(rho, 0.05, 1.0).eigenvalues().cwiseAbs().maxCoeff();
    std::printf("rho_inf %.1f: spectral radius %.8f at h omega = 1e8, 1 - %.3e at h omega = 0.05\n", rho, unresolved,
                1 - resolved);
    EXPECT_NEAR(unresolved, rho, 3e-4);
    EXPECT_LE(resolved, 1 + 1e-12);
    EXPECT_GE(resolved, 1 - 1e-4);
  }
}

// Second order: halving the step quarters the error at a fixed time.
TEST(GeneralizedAlpha, OscillatorConvergesAtSecondOrder) {
  Oscillator o;
  o.omega = 2 * M_PI;
  double previous = 0;
  for (int steps : {400, 800, 1600}) {
    const Eigen::VectorXd y = o.Run(0.8, 1.0 / steps, steps);
    const double error = std::abs(y[0] - 1.0);  // x(1) = cos(2 pi) = 1
    if (previous > 0) {
      std::printf("%d steps per period: error %.3e, ratio %.3f\n", steps, error, previous / error);
      EXPECT_NEAR(previous / error, 4.0, 0.25);  // 5.96, 4.61 at 50 -> 100 -> 200: the start
    }
    previous = error;
  }
}

std::string DoublePendulum(const std::string& time_keys) {
  std::string s = "[scene]\nkind = \"multibody\"\ngravity_m_s2 = [0, -9.81, 0]\n[time]\nt_end_s = 1.0\n"
                  "output_step_s = 0.01\nrtol = 1e-11\natol = 1e-13\n" + time_keys;
  for (int k = 0; k < 2; ++k) {
    const std::string name = "rod" + std::to_string(k + 1);
    s += "[[bodies]]\nname = \"" + name + "\"\ntype = \"rigid\"\nmass_kg = 1.0\ncom_m = [0.5, 0, 0]\n"
         "inertia_kg_m2 = [0.001, 0.0833333333333, 0.0833333333333]\nposition_m = [" + std::to_string(k) + ", 0, 0]\n"
         "[[bodies.points]]\nid = 1\nxyz_m = [0, 0, 0]\n[[bodies.points]]\nid = 2\nxyz_m = [1, 0, 0]\n";
    s += "[[joints]]\nname = \"J" + std::to_string(k + 1) + "\"\ntype = \"revolute\"\n" +
         (k == 0 ? std::string("body1 = \"ground\"\n") : "body1 = \"rod1\"\nnode1 = 2\n") + "body2 = \"" + name +
         "\"\nnode2 = 1\n";
  }
  return s;
}

// A double pendulum released from horizontal (a DAE with 4 constraint rows, large motions):
// against IDA at rtol 1e-11, the error of the second rod's position over 1 s falls 4-fold per
// halving of the step, and the constraints hold at every output.
TEST(GeneralizedAlpha, DoublePendulumConvergesToIdaAtSecondOrder) {
  TempDir dir;
  WriteText(dir.path("ida.toml"), DoublePendulum(""));
  const sim::MultibodyResult ref = SimulateSceneFile(dir.path("ida.toml"));
  const Eigen::MatrixXd& p_ref = ref.trajectory.Body("rod2", "").position_m;
  double previous = 0;
  for (double h : {2.5e-3, 1.25e-3, 6.25e-4}) {
    WriteText(dir.path("ga.toml"), DoublePendulum("integrator = \"generalized_alpha\"\nstep_s = " + std::to_string(h) + "\n"));
    const sim::MultibodyResult r = SimulateSceneFile(dir.path("ga.toml"));
    const Eigen::MatrixXd& p = r.trajectory.Body("rod2", "").position_m;
    ASSERT_EQ(p.rows(), p_ref.rows());
    const double error = (p - p_ref).cwiseAbs().maxCoeff();
    EXPECT_EQ(r.stats.steps, std::lround(1.0 / h)) << "equal steps landing on the outputs";
    EXPECT_LT(r.trajectory.position_residual.maxCoeff(), 1e-10);
    EXPECT_LT(r.trajectory.velocity_residual.maxCoeff(), 1e-9);
    std::printf("double pendulum, step %.3g s: position error %.3e m (ratio %.2f), %ld steps, %ld Jacobians\n", h, error,
                previous > 0 ? previous / error : 0.0, r.stats.steps, r.stats.jacobian_evals);
    if (previous > 0) {
      EXPECT_NEAR(previous / error, 4.0, 0.6);
    }
    previous = error;
  }
  EXPECT_LT(previous, 1e-5);  // measured 2.9e-6 m at 6.25e-4 s
}

// An undamped nodal pendulum (a soft steel link of 8 co-rotational elements swinging under
// gravity): the free end's path against IDA at rtol 1e-10, which follows every element mode.
// The generalised-alpha run damps the modes its step does not resolve; they carry little of the
// motion here, so the paths agree, and the swing energy is kept.
TEST(GeneralizedAlpha, UndampedNodalPendulumFollowsIda) {
  TempDir dir;
  WriteText(dir.path("soft.toml"), LinkModelToml(SoftLink(8)));
  auto scene = [](const std::string& time_keys) {
    return "[scene]\nkind = \"multibody\"\ngravity_m_s2 = [0, -9.81, 0]\n[time]\nt_end_s = 0.5\n"
           "output_step_s = 0.002\nrtol = 1e-10\natol = 1e-13\n" + time_keys +
           "[[bodies]]\nname = \"link\"\ntype = \"nodal_beam\"\nmodel = \"soft.toml\"\n"
           "[[joints]]\nname = \"pin\"\ntype = \"revolute\"\nbody1 = \"ground\"\nbody2 = \"link\"\nnode2 = 1\n";
  };
  WriteText(dir.path("ida.toml"), scene(""));
  WriteText(dir.path("ga.toml"), scene("integrator = \"generalized_alpha\"\nstep_s = 5e-4\n"));
  const sim::MultibodyResult ida = SimulateSceneFile(dir.path("ida.toml"));
  const sim::MultibodyResult ga = SimulateSceneFile(dir.path("ga.toml"));
  const Eigen::MatrixXd& a = ida.trajectory.Body("link", "").nodal.q;
  const Eigen::MatrixXd& b = ga.trajectory.Body("link", "").nodal.q;
  ASSERT_EQ(a.rows(), b.rows());
  const Eigen::MatrixXd tip_a = a.middleCols(3 * 8, 2), tip_b = b.middleCols(3 * 8, 2);
  const double path = (tip_a - tip_b).cwiseAbs().maxCoeff();
  // The bending of the link: the tip's distance from the chord of a rigid link of the same pin.
  const Eigen::VectorXd E = ga.trajectory.energy_J.rowwise().sum();
  const double scale = ga.trajectory.energy_J.col(1).cwiseAbs().maxCoeff();
  const double drift = (E.array() - E[0]).abs().maxCoeff() / scale;
  std::printf("undamped nodal pendulum: tip path %.2e m from IDA's; energy change %.2e of the swing energy; "
              "%ld steps (IDA %ld)\n", path, drift, ga.stats.steps, ida.stats.steps);
  EXPECT_LT(path, 1e-4);   // measured 2.4e-5 m
  EXPECT_LT(drift, 1e-4);  // measured 3.4e-6
  EXPECT_LT(tip_b.col(1).minCoeff(), -0.9);  // it swung
}

// The integrator's keys: refused with the key and the reason, and nothing written.
TEST(GeneralizedAlpha, TimeKeysAreCheckedByName) {
  TempDir dir;
  struct Case {
    std::string keys, message;
  };
  const Case cases[] = {
      {"integrator = \"generalized_alpha\"\n", "generalized_alpha integrates with a fixed step: give step_s"},
      {"integrator = \"generalized_alpha\"\nstep_s = 1e-3\nrho_inf = 1.5\n", "rho_inf: 1.5 is outside [0, 1]"},
      {"integrator = \"generalized_alpha\"\nstep_s = 0.02\n", "step_s: 0.02 s is outside [1e-6, 1] times the output step"},
      {"step_s = 1e-3\n", "step_s: is a key of integrator = \"generalized_alpha\""},
      {"integrator = \"rk4\"\n", "time.integrator: 'rk4' is not one of 'ida', 'generalized_alpha'"},
  };
  for (const auto& c : cases) {
    WriteText(dir.path("p.toml"), DoublePendulum(c.keys));
    const CommandResult r = RunTool("flexstress-sim", "-q --scene " + dir.path("p.toml") + " -o " + dir.path("t.h5"));
    EXPECT_EQ(r.exit_code, 1) << c.keys << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.keys << r.output;
    EXPECT_NE(r.output.find("p.toml"), std::string::npos) << r.output;
    EXPECT_FALSE(FileExists(dir.path("t.h5")));
  }
  // A valid run names its integrator, step and rho_inf in the summary (and the file's attributes).
  WriteText(dir.path("p.toml"), DoublePendulum("integrator = \"generalized_alpha\"\nstep_s = 5e-3\nrho_inf = 0.6\n"));
  const CommandResult ok = RunTool("flexstress-sim", "--scene " + dir.path("p.toml") + " -o " + dir.path("t.h5"));
  ASSERT_EQ(ok.exit_code, 0) << ok.output;
  for (const char* line : {"summary: integrator = generalized_alpha", "summary: step_s = 0.005", "summary: rho_inf = 0.6",
                           "summary: ida_steps = 200", "integrator: generalised-alpha, step 0.005 s, rho_inf 0.6"}) {
    EXPECT_NE(ok.output.find(line), std::string::npos) << line << "\n" << ok.output;
  }
}

}  // namespace
}  // namespace flexstress::testing
