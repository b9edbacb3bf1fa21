#include "dem/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace proppant::dem {

double rayleigh_time(double radius, double density, double youngs, double poisson) {
  const double g = youngs / (2 * (1 + poisson));
  return std::numbers::pi * radius * std::sqrt(density / g) / (0.1631 * poisson + 0.8766);
}

TimestepInfo auto_timestep(const MaterialTable& table, double r_min, double v_max,
                           double fraction, int steps_per_contact) {
  TimestepInfo t;
  t.rayleigh_time = 1e300;
  t.contact_time = 1e300;
  for (int a = 0; a < table.count(); ++a) {
    const Material& m = table.material(a);
    t.rayleigh_time = std::min(t.rayleigh_time, rayleigh_time(r_min, m.density, m.youngs, m.poisson));
    const double mass = m.density * 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min;
    if (v_max > 0) {
      for (int b = 0; b < table.count(); ++b) {
        const double mb = table.material(b).density * 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min;
        t.contact_time = std::min(t.contact_time, hertz_contact_time(mass * mb / (mass + mb), 0.5 * r_min,
                                                                     table.pair(a, b).e_star, v_max));
      }
      t.contact_time = std::min(t.contact_time, hertz_contact_time(mass, r_min, table.with_wall(a).e_star, v_max));
    }
  }
  t.dt_rayleigh = fraction * t.rayleigh_time;
  t.dt_contact = t.contact_time / steps_per_contact;
  t.dt = std::min(t.dt_rayleigh, t.dt_contact);
  t.limited_by = t.dt_rayleigh <= t.dt_contact ? "Rayleigh time" : "Hertz contact time";
  return t;
}

}  // namespace proppant::dem
