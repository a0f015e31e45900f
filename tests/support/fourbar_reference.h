// Independent closed-form reference for a rigid planar crank-rocker four-bar (test support only; it
// shares no code with sim/ so that agreement with the simulator means something).
//
// Conventions: ground pivots A = (0,0) (crank) and D = (ground_m, 0) (follower); all angles from +x,
// counter-clockwise positive. theta[1] is the direction of C - B, theta[2] the direction of C - D,
// both wrapped to (-pi, pi]. "Open" assembly: C lies to the LEFT of the directed line B -> D, i.e.
// the z-component of (D - B) x (C - B) is > 0; for the default crank-rocker this gives C.y > 0 at
// theta2 = 0. The branch is fixed by that sign, so it stays continuous around a full crank turn.
#pragma once

#include <Eigen/Dense>

namespace flexstress::test {

struct FourBarGeometry {
  // The paper's Table 1.
  double crank_m = 0.1080, coupler_m = 0.2794, follower_m = 0.2794, ground_m = 0.254;
};

struct FourBarKinematics {
  // Index 0 crank, 1 coupler, 2 follower (rad, rad/s, rad/s^2).
  double theta[3] = {}, omega[3] = {}, alpha[3] = {};
  Eigen::Vector2d A, B, C, D;
};

/// Closed-form position (law of cosines in triangle B-C-D), then velocities and accelerations from
/// the once- and twice-differentiated loop equation (two 2x2 solves). Throws std::runtime_error if
/// the loop cannot close or sits at a toggle (coupler parallel to follower, velocity solve singular).
FourBarKinematics SolveFourBar(const FourBarGeometry& g, double theta2, double omega2, double alpha2);

struct LinkInertia {
  double mass_kg = 0;
  double com_fraction = 0.5;  ///< along the link from its first point (A crank, B coupler, D follower)
  double inertia_com_kg_m2 = 0;  ///< about the centre of mass
};

/// Point masses at B and C are both carried by the coupler.
struct FourBarMasses {
  LinkInertia link[3];
  double pin_mass_B_kg = 0;
  double pin_mass_C_kg = 0;
};

/// All forces in the inertial frame; "X_on_Y" is the force that X's pin applies to link Y.
struct FourBarReactions {
  Eigen::Vector2d F_A_on_crank, F_B_on_crank, F_B_on_coupler, F_C_on_coupler, F_C_on_follower, F_D_on_follower;
  double driver_torque_on_crank_Nm = 0;
};

/// Newton-Euler per link (forces, and moments about the link's own centre of mass), 9 unknowns
/// (F_A, F_B_on_crank, F_C_on_coupler, F_D, driver torque), one 9x9 solve. Throws at a singular system.
FourBarReactions InverseDynamics(const FourBarGeometry& g, const FourBarMasses& m, const FourBarKinematics& k,
                                 const Eigen::Vector2d& gravity_m_s2);

/// Velocity of point P on a planar rigid body: v_O + omega z x r_OP.
Eigen::Vector2d PointVelocity(const Eigen::Vector2d& v_O, double omega, const Eigen::Vector2d& r_OP);
/// Acceleration of point P on a planar rigid body: a_O + alpha z x r_OP - omega^2 r_OP.
Eigen::Vector2d PointAcceleration(const Eigen::Vector2d& a_O, double omega, double alpha, const Eigen::Vector2d& r_OP);

/// Slender uniform rod about its centre: m L^2 / 12.
double UniformRodInertia(double mass, double length);

}  // namespace flexstress::test
