// Closed-form simply supported beam response (see header).
#include "pipelines/beam/exact/simply_supported_beam.h"

#include <cmath>

namespace flexstress::beam_exact {
namespace {

// Response of q'' + 2 zeta w q' + w^2 q = F f(t) from rest, minus the quasi-static part F f / w^2.
double DynamicRemainder(double w, double zeta, double F, const PointLoad& load, double t) {
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  const double decay = std::exp(-zeta * w * t);
  if (!load.harmonic) {
    // q = F/w^2 [1 - e^{-zeta w t}(cos wd t + zeta w / wd sin wd t)]
    return -F / (w * w) * decay * (std::cos(wd * t) + zeta * w / wd * std::sin(wd * t));
  }
  const double W = load.omega_rad_s;
  // Particular solution A sin Wt + B cos Wt.
  const double det = (w * w - W * W) * (w * w - W * W) + 4 * zeta * zeta * w * w * W * W;
  const double A = F * (w * w - W * W) / det;
  const double B = -F * 2 * zeta * w * W / det;
  // Homogeneous part with q(0) = 0, q'(0) = 0.
  const double C1 = -B;
  const double C2 = (zeta * w * C1 - A * W) / wd;
  const double q = A * std::sin(W * t) + B * std::cos(W * t) + decay * (C1 * std::cos(wd * t) + C2 * std::sin(wd * t));
  return q - F * std::sin(W * t) / (w * w);
}

}  // namespace

double FirstCircularFrequency(const BeamProperties& b) {
  const double I = b.width_m * std::pow(b.height_m, 3) / 12.0;
  const double A = b.width_m * b.height_m;
  return M_PI * M_PI / (b.length_m * b.length_m) * std::sqrt(b.E_Pa * I / (b.rho_kg_m3 * A));
}

double StaticTopFibreStress(const BeamProperties& b, const PointLoad& load, double x) {
  const double L = b.length_m, a = load.x_m;
  const double I = b.width_m * std::pow(b.height_m, 3) / 12.0;
  // Sagging moment of a simply supported beam under a downward point load P at a.
  const double M = x <= a ? load.amplitude_N * (L - a) * x / L : load.amplitude_N * a * (L - x) / L;
  return -0.5 * b.height_m * M / I;
}

Eigen::VectorXd TopFibreStress(const BeamProperties& b, const PointLoad& load, double zeta, double x,
                               const Eigen::VectorXd& time_s, int n_terms) {
  const double L = b.length_m;
  const double A = b.width_m * b.height_m;
  const double I = b.width_m * std::pow(b.height_m, 3) / 12.0;
  const double c = std::sqrt(b.E_Pa * I / (b.rho_kg_m3 * A));
  const double static_unit = StaticTopFibreStress(b, load, x) / load.amplitude_N;
  Eigen::VectorXd sigma(time_s.size());
  for (long k = 0; k < time_s.size(); ++k) {
    const double t = time_s[k];
    const double f = load.harmonic ? std::sin(load.omega_rad_s * t) : (t >= 0 ? 1.0 : 0.0);
    sigma[k] = static_unit * load.amplitude_N * f;
  }
  for (int n = 1; n <= n_terms; ++n) {
    const double kn = n * M_PI / L;
    const double Wload = std::sin(kn * load.x_m);
    const double Wx = std::sin(kn * x);
    if (std::abs(Wload) < 1e-14 || std::abs(Wx) < 1e-14) continue;  // node of this mode
    const double w = kn * kn * c;
    // Downward deflection q_n W_n: top-fibre stress = +E (h/2) d2(deflection)/dx2.
    const double cn = -b.E_Pa * 0.5 * b.height_m * kn * kn * Wx;
    const double F = 2.0 * Wload * load.amplitude_N / (b.rho_kg_m3 * A * L);
    for (long k = 0; k < time_s.size(); ++k) sigma[k] += cn * DynamicRemainder(w, zeta, F, load, time_s[k]);
  }
  return sigma;
}

}  // namespace flexstress::beam_exact
