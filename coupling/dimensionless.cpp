#include "coupling/dimensionless.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace proppant {

std::vector<Group> dimensionless_groups(const FlowScales& s) {
  const double m = s.rho_s * std::numbers::pi * s.d * s.d * s.d / 6.0;
  return {
      {"Re_f", "rho_f v 2e / mu (fracture Reynolds)", s.rho_f * s.v * 2 * s.e / s.mu},
      {"Re_p", "rho_f v d / mu (particle Reynolds)", s.rho_f * s.v * s.d / s.mu},
      {"Shields", "mu v / ((rho_s - rho_f) g d e)", s.mu * s.v / ((s.rho_s - s.rho_f) * s.g * s.d * s.e)},
      {"B", "rho_f g e^2 / (mu v) (buoyancy number)", s.rho_f * s.g * s.e * s.e / (s.mu * s.v)},
      {"rho_s/rho_f", "density ratio", s.rho_s / s.rho_f},
      // The thesis's m g / (6 pi d mu) is a velocity; divided by v it is dimensionless.
      {"St/Fr", "m g / (6 pi d mu v) (thesis's Stokes-to-Froude over v)", m * s.g / (6 * std::numbers::pi * s.d * s.mu * s.v)},
      {"H/L", "height / length of the primary fracture", s.H / s.L},
  };
}

double slot_peak_velocity(double v, double n) { return v * (2 * n + 1) / (n + 1); }

double power_law_profile_shape(double y_over_e, double n) {
  return std::max(0.0, 1.0 - std::pow(std::abs(2.0 * y_over_e), (n + 1.0) / n));
}

double slot_wall_shear_rate(double v, double e, double n) { return 2 * v * (2 * n + 1) / (n * e); }

double power_law_viscosity(double k, double n, double gamma, double mu_min, double mu_max) {
  return std::clamp(k * std::pow(gamma, n - 1), mu_min, mu_max);
}

}  // namespace proppant
