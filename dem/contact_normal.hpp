#pragma once
// Hertz normal contact with the EDEM dashpot (docs/physics.md section 3):
//   F_n = 4/3 E* sqrt(R*) delta^{3/2},  F_n^d = 2 sqrt(5/6) beta sqrt(S_n m*) v_n,
//   S_n = 2 E* sqrt(R* delta).
// The normal force is not clipped at zero (as in EDEM/LIGGGHTS by default): near separation the
// dashpot may pull slightly, which is what the restitution calibration in material.cpp assumes.
#include <cmath>

namespace proppant::dem {

inline constexpr double kDampingFactor = 1.8257418583505538;  // 2 sqrt(5/6)

struct HertzNormal {
  // S_n: normal contact stiffness dF/d(delta).
  static double stiffness(double e_star, double r_star, double overlap) {
    return 2 * e_star * std::sqrt(r_star * overlap);
  }
  // Repulsive normal force magnitude; v_n > 0 while the bodies approach.
  static double force(double s_n, double overlap, double beta, double m_star, double v_n) {
    const double elastic = (2.0 / 3.0) * s_n * overlap;  // = 4/3 E* sqrt(R*) delta^{3/2}
    return elastic + kDampingFactor * beta * std::sqrt(s_n * m_star) * v_n;
  }
};

}  // namespace proppant::dem
