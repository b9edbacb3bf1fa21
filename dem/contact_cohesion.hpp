#pragma once
// Optional cohesion, off by default (docs/physics.md section 3): the simplified JKR model, an
// attraction proportional to the Hertz contact area, F_c = k_c pi a^2 with a^2 = R* delta and
// k_c a cohesion energy density (J/m^3). Acts only while the bodies overlap. A scene without
// cohesion instantiates the contact kernel with Cohesion = false and runs none of this.
#include <numbers>

namespace proppant::dem {

struct CohesionSjkr {
  // Attractive force magnitude (subtract from the repulsive normal force).
  static double force(double k_c, double r_star, double overlap) {
    return k_c * std::numbers::pi * r_star * overlap;
  }
};

}  // namespace proppant::dem
