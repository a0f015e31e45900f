// Checks the closed-form four-bar reference (tests/support/fourbar_reference.h) against identities
// that do not reuse its formulas: geometric closure, finite differences of the position solution,
// the work-energy theorem, and global static equilibrium.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "tests/support/fourbar_reference.h"

namespace flexstress::test {
namespace {

using Eigen::Vector2d;

constexpr double kTwoPi = 2.0 * std::numbers::pi;
const double kOmega340rpm = 340.0 * kTwoPi / 60.0;
const Vector2d kGravity(0.0, -9.81);

Vector2d Dir(double a) { return {std::cos(a), std::sin(a)}; }
double AngleDiff(double a, double b) { return std::remainder(a - b, kTwoPi); }  // angles may wrap at +-pi

// Uniform rods of 0.1 kg plus the pin masses of the power-balance brief.
FourBarMasses RodMasses(const FourBarGeometry& g) {
  FourBarMasses m;
  const double len[3] = {g.crank_m, g.coupler_m, g.follower_m};
  for (int j = 0; j < 3; ++j) m.link[j] = {0.1, 0.5, UniformRodInertia(0.1, len[j])};
  m.pin_mass_B_kg = 0.045;
  m.pin_mass_C_kg = 0.0375;
  return m;
}

// Kinetic + gravity potential energy from positions and angular rates only (no accelerations, no
// reactions). C's velocity is taken through the follower, B's through the crank.
double MechanicalEnergy(const FourBarMasses& m, const FourBarKinematics& k, const Vector2d& gravity) {
  const Vector2d zero = Vector2d::Zero();
  const Vector2d vB = PointVelocity(zero, k.omega[0], k.B - k.A);
  const Vector2d vC = PointVelocity(zero, k.omega[2], k.C - k.D);
  const Vector2d first[3] = {k.A, k.B, k.D}, second[3] = {k.B, k.C, k.C}, v_first[3] = {zero, vB, zero};
  double e = 0.0;
  for (int j = 0; j < 3; ++j) {
    const LinkInertia& l = m.link[j];
    const Vector2d G = first[j] + l.com_fraction * (second[j] - first[j]);
    const Vector2d vG = PointVelocity(v_first[j], k.omega[j], G - first[j]);
    e += 0.5 * l.mass_kg * vG.squaredNorm() + 0.5 * l.inertia_com_kg_m2 * k.omega[j] * k.omega[j] -
         l.mass_kg * gravity.dot(G);
  }
  e += 0.5 * m.pin_mass_B_kg * vB.squaredNorm() - m.pin_mass_B_kg * gravity.dot(k.B);
  e += 0.5 * m.pin_mass_C_kg * vC.squaredNorm() - m.pin_mass_C_kg * gravity.dot(k.C);
  return e;
}

TEST(FourBarReference, LoopClosesOnOpenBranch) {
  const FourBarGeometry g;
  // Tolerance 1e-12 m: pure round-off on ~0.3 m lengths is ~1e-16 m, so this only fails on a real error.
  for (int i = 0; i < 360; ++i) {
    const FourBarKinematics k = SolveFourBar(g, kTwoPi * i / 360.0, 1.0, 0.0);
    EXPECT_LT((k.B + g.coupler_m * Dir(k.theta[1]) - k.C).norm(), 1e-12) << "deg " << i;
    EXPECT_LT(std::abs((k.C - k.D).norm() - g.follower_m), 1e-12) << "deg " << i;
    EXPECT_LT((k.D + g.follower_m * Dir(k.theta[2]) - k.C).norm(), 1e-12) << "deg " << i;
    EXPECT_LT((k.A + g.crank_m * Dir(k.theta[0]) - k.B).norm(), 1e-12) << "deg " << i;
    // Same branch all the way round: C stays left of B->D.
    const Vector2d bd = k.D - k.B, bc = k.C - k.B;
    EXPECT_GT(bd.x() * bc.y() - bd.y() * bc.x(), 0.0) << "deg " << i;
  }
  EXPECT_GT(SolveFourBar(g, 0.0, 0.0, 0.0).C.y(), 0.0);  // open assembly
}

TEST(FourBarReference, ThrowsWhenLoopCannotClose) {
  FourBarGeometry g;
  g.ground_m = 1.0;  // coupler + follower < ground - crank: no assembly at any crank angle
  EXPECT_THROW(SolveFourBar(g, 0.0, 1.0, 0.0), std::runtime_error);
  EXPECT_DOUBLE_EQ(UniformRodInertia(3.0, 2.0), 1.0);
}

// Rates against central differences along theta2(t) = theta2 + omega2 t + alpha2 t^2 / 2. The brief's
// case is alpha2 = 0; the second case exercises the alpha2 term of the acceleration solve.
TEST(FourBarReference, RatesMatchFiniteDifferences) {
  const FourBarGeometry g;
  for (const double alpha2 : {0.0, 150.0}) {
    const double omega2 = kOmega340rpm;
    const double h = 1e-5 / omega2;  // crank step 1e-5 rad: truncation ~1e-10, round-off ~1e-11 relative
    double max_w[2] = {}, max_a[2] = {}, err_w[2] = {}, err_a[2] = {};
    for (int i = 0; i < 360; ++i) {
      const double t2 = kTwoPi * i / 360.0;
      const FourBarKinematics k = SolveFourBar(g, t2, omega2, alpha2);
      const auto at = [&](double t) {
        return SolveFourBar(g, t2 + omega2 * t + 0.5 * alpha2 * t * t, omega2 + alpha2 * t, alpha2);
      };
      const FourBarKinematics kp = at(h), km = at(-h);
      for (int j = 0; j < 2; ++j) {
        const double w_fd = AngleDiff(kp.theta[j + 1], km.theta[j + 1]) / (2 * h);
        const double a_fd = (kp.omega[j + 1] - km.omega[j + 1]) / (2 * h);  // d(omega)/dt, omega exact
        max_w[j] = std::max(max_w[j], std::abs(k.omega[j + 1]));
        max_a[j] = std::max(max_a[j], std::abs(k.alpha[j + 1]));
        err_w[j] = std::max(err_w[j], std::abs(w_fd - k.omega[j + 1]));
        err_a[j] = std::max(err_a[j], std::abs(a_fd - k.alpha[j + 1]));
      }
    }
    // Relative error < 1e-6, relative to the cycle maximum of each rate (they cross zero).
    for (int j = 0; j < 2; ++j) {
      EXPECT_LT(err_w[j] / max_w[j], 1e-6) << "omega link " << j + 1 << " alpha2 " << alpha2;
      EXPECT_LT(err_a[j] / max_a[j], 1e-6) << "alpha link " << j + 1 << " alpha2 " << alpha2;
    }
  }
}

// Work-energy: the driver is the only external force doing work (ground pins are fixed, pin forces
// cancel in pairs), so T * omega2 = dE/dt with E = kinetic + gravity potential.
TEST(FourBarReference, DriverPowerEqualsEnergyRate) {
  const FourBarGeometry g;
  FourBarMasses offset = RodMasses(g);  // second case: off-centre masses and spin inertias, plus alpha2
  offset.link[0].com_fraction = 0.3;
  offset.link[1].com_fraction = 0.65;
  offset.link[2].com_fraction = 0.4;
  offset.link[1].inertia_com_kg_m2 *= 1.7;
  const struct {
    FourBarMasses m;
    double alpha2;
  } cases[] = {{RodMasses(g), 0.0}, {offset, 150.0}};
  for (const auto& c : cases) {
    const double omega2 = kOmega340rpm;
    const double h = 1e-5 / omega2;  // crank step 1e-5 rad
    double max_power = 0.0, max_err = 0.0;
    for (int i = 0; i < 360; ++i) {
      const double t2 = kTwoPi * i / 360.0;
      const auto energy = [&](double t) {
        return MechanicalEnergy(
            c.m, SolveFourBar(g, t2 + omega2 * t + 0.5 * c.alpha2 * t * t, omega2 + c.alpha2 * t, c.alpha2), kGravity);
      };
      const FourBarReactions r = InverseDynamics(g, c.m, SolveFourBar(g, t2, omega2, c.alpha2), kGravity);
      const double power = r.driver_torque_on_crank_Nm * omega2;
      const double dE_dt = (energy(h) - energy(-h)) / (2 * h);
      max_power = std::max(max_power, std::abs(power));
      max_err = std::max(max_err, std::abs(power - dE_dt));
    }
    // Relative error < 1e-6 of the cycle maximum of |T omega2|.
    EXPECT_LT(max_err / max_power, 1e-6) << "alpha2 " << c.alpha2 << " max power " << max_power;
  }
}

TEST(FourBarReference, StaticEquilibriumUnderGravity) {
  const FourBarGeometry g;
  const FourBarMasses m = RodMasses(g);
  double total_mass = m.pin_mass_B_kg + m.pin_mass_C_kg;
  for (const LinkInertia& l : m.link) total_mass += l.mass_kg;
  const Vector2d weight = total_mass * kGravity;
  for (int i = 0; i < 36; ++i) {
    const double t2 = kTwoPi * i / 36.0;
    const FourBarKinematics k = SolveFourBar(g, t2, 0.0, 0.0);
    const FourBarReactions r = InverseDynamics(g, m, k, kGravity);
    // Ground reactions carry the whole weight; 1e-12 relative (round-off of a 9x9 solve is ~1e-15).
    EXPECT_LT((r.F_A_on_crank + r.F_D_on_follower + weight).norm(), 1e-12 * weight.norm()) << "i " << i;
    // Virtual work: static driver torque = dV/dtheta2 (V from positions only), central difference with
    // step 1e-5 rad; 1e-6 relative to the weight times the crank length.
    const double d = 1e-5;
    const double dV = (MechanicalEnergy(m, SolveFourBar(g, t2 + d, 0.0, 0.0), kGravity) -
                       MechanicalEnergy(m, SolveFourBar(g, t2 - d, 0.0, 0.0), kGravity)) /
                      (2 * d);
    EXPECT_LT(std::abs(r.driver_torque_on_crank_Nm - dV), 1e-6 * weight.norm() * g.crank_m) << "i " << i;
  }
}

}  // namespace
}  // namespace flexstress::test
