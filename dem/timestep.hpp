#pragma once
// Automatic DEM timestep (docs/physics.md section 3): a fraction (default 0.2) of the Rayleigh time
// of the smallest particle, T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = E / (2(1+nu)),
// and at least `steps_per_contact` (default 20) steps per Hertz contact at the largest expected
// impact speed (the shortest contact: the smallest particle, against its own kind and the wall).
// Both limits are returned so the command line can print them.
#include "dem/material.hpp"

namespace proppant::dem {

struct TimestepInfo {
  double rayleigh_time = 0;   // T_R of the smallest particle, s
  double contact_time = 0;    // shortest Hertz contact at v_max, s
  double dt_rayleigh = 0;     // fraction * T_R
  double dt_contact = 0;      // contact_time / steps_per_contact
  double dt = 0;              // min of the two
  const char* limited_by = "";
};

double rayleigh_time(double radius, double density, double youngs, double poisson);

TimestepInfo auto_timestep(const MaterialTable& table, double r_min, double v_max,
                           double fraction = 0.2, int steps_per_contact = 20);

}  // namespace proppant::dem
