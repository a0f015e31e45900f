#include "tests/support/fourbar_reference.h"

#include <cmath>
#include <stdexcept>

namespace flexstress::test {
namespace {

using Eigen::Vector2d;

Vector2d Dir(double angle) { return {std::cos(angle), std::sin(angle)}; }
Vector2d Perp(const Vector2d& v) { return {-v.y(), v.x()}; }  // z x v
double Cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Row coefficients of Cross(r, F) with respect to (F.x, F.y).
Eigen::RowVector2d CrossRow(const Vector2d& r) { return {-r.y(), r.x()}; }

}  // namespace

Vector2d PointVelocity(const Vector2d& v_O, double omega, const Vector2d& r_OP) { return v_O + omega * Perp(r_OP); }

Vector2d PointAcceleration(const Vector2d& a_O, double omega, double alpha, const Vector2d& r_OP) {
  return a_O + alpha * Perp(r_OP) - omega * omega * r_OP;
}

double UniformRodInertia(double mass, double length) { return mass * length * length / 12.0; }

FourBarKinematics SolveFourBar(const FourBarGeometry& g, double theta2, double omega2, double alpha2) {
  const double r2 = g.crank_m, r3 = g.coupler_m, r4 = g.follower_m;
  if (!(r2 > 0 && r3 > 0 && r4 > 0 && g.ground_m > 0)) throw std::runtime_error("four-bar: link lengths must be > 0");
  FourBarKinematics k;
  k.A = Vector2d::Zero();
  k.D = Vector2d(g.ground_m, 0.0);
  k.B = k.A + r2 * Dir(theta2);

  // Triangle B-C-D: the angle at B between B->D and B->C from the law of cosines; adding it
  // (counter-clockwise) puts C to the left of B->D, the open branch.
  const Vector2d bd = k.D - k.B;
  const double s = bd.norm();
  const double cos_beta = (r3 * r3 + s * s - r4 * r4) / (2.0 * r3 * s);
  if (!(s > 0) || !(std::abs(cos_beta) <= 1.0))
    throw std::runtime_error("four-bar: loop cannot close at this crank angle");
  const double t3 = std::atan2(bd.y(), bd.x()) + std::acos(cos_beta);
  k.C = k.B + r3 * Dir(t3);
  const Vector2d dc = k.C - k.D;
  k.theta[0] = theta2;
  k.theta[1] = std::atan2(std::sin(t3), std::cos(t3));
  k.theta[2] = std::atan2(dc.y(), dc.x());

  // Loop r2 e2 + r3 e3 - r4 e4 - r1 ex = 0, differentiated: M [w3 w4]^T = rhs, same M for accelerations.
  const Vector2d e2 = Dir(theta2), e3 = Dir(k.theta[1]), e4 = Dir(k.theta[2]);
  Eigen::Matrix2d M;
  M.col(0) = r3 * Perp(e3);
  M.col(1) = -r4 * Perp(e4);
  if (std::abs(M.determinant()) < 1e-12 * r3 * r4) throw std::runtime_error("four-bar: toggle position");
  const Eigen::Vector2d w = M.inverse() * (-r2 * omega2 * Perp(e2));
  const Eigen::Vector2d rhs_a =
      -r2 * (alpha2 * Perp(e2) - omega2 * omega2 * e2) + r3 * w(0) * w(0) * e3 - r4 * w(1) * w(1) * e4;
  const Eigen::Vector2d a = M.inverse() * rhs_a;
  k.omega[0] = omega2;
  k.omega[1] = w(0);
  k.omega[2] = w(1);
  k.alpha[0] = alpha2;
  k.alpha[1] = a(0);
  k.alpha[2] = a(1);
  return k;
}

FourBarReactions InverseDynamics(const FourBarGeometry& /*g*/, const FourBarMasses& m, const FourBarKinematics& k,
                                 const Vector2d& gravity) {
  const Vector2d zero = Vector2d::Zero();
  const LinkInertia &crank = m.link[0], &coupler = m.link[1], &follower = m.link[2];
  const Vector2d G2 = k.A + crank.com_fraction * (k.B - k.A);
  const Vector2d G3 = k.B + coupler.com_fraction * (k.C - k.B);
  const Vector2d G4 = k.D + follower.com_fraction * (k.C - k.D);
  const Vector2d aB = PointAcceleration(zero, k.omega[0], k.alpha[0], k.B - k.A);
  const Vector2d aC = PointAcceleration(zero, k.omega[2], k.alpha[2], k.C - k.D);
  const Vector2d aG2 = PointAcceleration(zero, k.omega[0], k.alpha[0], G2 - k.A);
  const Vector2d aG3 = PointAcceleration(aB, k.omega[1], k.alpha[1], G3 - k.B);
  const Vector2d aG4 = PointAcceleration(zero, k.omega[2], k.alpha[2], G4 - k.D);
  const double mB = m.pin_mass_B_kg, mC = m.pin_mass_C_kg;

  // Unknowns x = [F_A(2), F_B_on_crank(2), F_C_on_coupler(2), F_D(2), T]; the coupler and follower
  // see -F_B_on_crank and -F_C_on_coupler (action-reaction), so only four pin forces are unknown.
  Eigen::Matrix<double, 9, 9> S = Eigen::Matrix<double, 9, 9>::Zero();
  Eigen::Matrix<double, 9, 1> rhs;
  const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
  // Crank.
  S.block<2, 2>(0, 0) = I;
  S.block<2, 2>(0, 2) = I;
  rhs.segment<2>(0) = crank.mass_kg * (aG2 - gravity);
  S.block<1, 2>(2, 0) = CrossRow(k.A - G2);
  S.block<1, 2>(2, 2) = CrossRow(k.B - G2);
  S(2, 8) = 1.0;
  rhs(2) = crank.inertia_com_kg_m2 * k.alpha[0];
  // Coupler with its pin masses; moments about the coupler's own centre of mass, so the pin masses
  // enter through r x m (a - g) rather than through a shifted centre of mass.
  S.block<2, 2>(3, 2) = -I;
  S.block<2, 2>(3, 4) = I;
  rhs.segment<2>(3) = coupler.mass_kg * (aG3 - gravity) + mB * (aB - gravity) + mC * (aC - gravity);
  S.block<1, 2>(5, 2) = -CrossRow(k.B - G3);
  S.block<1, 2>(5, 4) = CrossRow(k.C - G3);
  rhs(5) = coupler.inertia_com_kg_m2 * k.alpha[1] + Cross(k.B - G3, mB * (aB - gravity)) +
           Cross(k.C - G3, mC * (aC - gravity));
  // Follower.
  S.block<2, 2>(6, 6) = I;
  S.block<2, 2>(6, 4) = -I;
  rhs.segment<2>(6) = follower.mass_kg * (aG4 - gravity);
  S.block<1, 2>(8, 6) = CrossRow(k.D - G4);
  S.block<1, 2>(8, 4) = -CrossRow(k.C - G4);
  rhs(8) = follower.inertia_com_kg_m2 * k.alpha[2];

  const Eigen::FullPivLU<Eigen::Matrix<double, 9, 9>> lu(S);
  if (!lu.isInvertible()) throw std::runtime_error("four-bar: singular inverse-dynamics system");
  const Eigen::Matrix<double, 9, 1> x = lu.solve(rhs);

  FourBarReactions r;
  r.F_A_on_crank = x.segment<2>(0);
  r.F_B_on_crank = x.segment<2>(2);
  r.F_B_on_coupler = -r.F_B_on_crank;
  r.F_C_on_coupler = x.segment<2>(4);
  r.F_C_on_follower = -r.F_C_on_coupler;
  r.F_D_on_follower = x.segment<2>(6);
  r.driver_torque_on_crank_Nm = x(8);
  return r;
}

}  // namespace flexstress::test
