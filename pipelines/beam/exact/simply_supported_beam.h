// Closed-form dynamic response of a simply supported Euler-Bernoulli beam (continuum, not FE)
// under a point load P f(t) started from rest: the independent reference of the beam example.
//
// Mode-acceleration form of the exact series: sigma(x, t) = sigma_static(x) P f(t)
//   + sum_n c_n(x) [q_n(t) - F_n P f(t) / w_n^2],
// with W_n = sin(n pi x / L), w_n = (n pi / L)^2 sqrt(EI / rho A), F_n = 2 W_n(x_load) / (rho A L),
// q_n'' + 2 zeta w_n q_n' + w_n^2 q_n = F_n P f(t), and c_n(x) the top-fibre stress of W_n.
// The bracket decays like n^-4 for a harmonic load (tail after N terms ~ N^-3) and like n^-2
// for a step, whose transient tail is bounded by (x-dependent) sum_{n>N} 1/n^2 < 1/N of the
// static stress.
#pragma once

#include <Eigen/Core>

namespace flexstress::beam_exact {

struct BeamProperties {
  double length_m = 1.0;
  double E_Pa = 70e9;
  double rho_kg_m3 = 2700;
  double width_m = 0.02;   ///< b
  double height_m = 0.01;  ///< h, the bending direction
};

struct PointLoad {
  double x_m = 0.5;
  double amplitude_N = 100;  ///< positive downward (towards -y)
  bool harmonic = false;     ///< false: step at t = 0
  double omega_rad_s = 0;    ///< harmonic: sin(omega t)
};

/// First circular frequency pi^2/L^2 sqrt(EI / rho A).
double FirstCircularFrequency(const BeamProperties& b);

/// Normal stress at the top fibre (+h/2, y up) at x_m for each time, with modal damping ratio
/// zeta in every mode, summing `n_terms` modes.
Eigen::VectorXd TopFibreStress(const BeamProperties& b, const PointLoad& load, double zeta, double x_m,
                               const Eigen::VectorXd& time_s, int n_terms);

/// Static top-fibre stress at x for the load's amplitude: -(h/2) M(x) / I.
double StaticTopFibreStress(const BeamProperties& b, const PointLoad& load, double x_m);

}  // namespace flexstress::beam_exact
