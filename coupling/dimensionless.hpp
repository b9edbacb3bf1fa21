#pragma once
// Dimensionless groups of the thesis's scaling analysis (docs/physics.md section 6).
#include <string>
#include <vector>

namespace proppant {

struct FlowScales {
  double rho_f = 1000, rho_s = 2660;  // kg/m^3
  double mu = 1e-3;                   // Pa s, the viscosity the groups use
  double v = 0.33;                    // m/s, mean inlet velocity
  double d = 6.5e-4;                  // m, particle diameter
  double e = 0.008;                   // m, aperture
  double H = 0.1, L = 0.2;            // m, height and length of the primary fracture
  double g = 9.81;                    // m/s^2
};

struct Group {
  std::string name, definition;
  double value;
};

// Re_f, Re_p, Shields, buoyancy B, density ratio, Stokes-to-Froude, H/L.
std::vector<Group> dimensionless_groups(const FlowScales& s);

// Developed power-law flow between plates a distance e apart, mean velocity v, y from the
// mid-plane (docs/physics.md section 6):
//   u(y) = u_max (1 - |2y/e|^((n+1)/n)),  u_max = v (2n+1)/(n+1).
// The one copy of the profile: inlets, the OpenFOAM export, setup's velocity scale and the
// benchmarks' initial and inlet states take it from here.
double slot_peak_velocity(double v, double n);
// u / u_max at y / e (|y / e| <= 1/2 in the slot; 0 beyond).
double power_law_profile_shape(double y_over_e, double n);
// Wall shear rate 2 v (2n+1)/(n e), the slope of u at |y| = e/2.
double slot_wall_shear_rate(double v, double e, double n);
// eta = k gamma^(n-1) clamped to [mu_min, mu_max].
double power_law_viscosity(double k, double n, double gamma, double mu_min, double mu_max);

}  // namespace proppant
