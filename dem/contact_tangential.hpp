#pragma once
// Mindlin no-slip tangential spring with history and Coulomb limit (docs/physics.md section 3):
//   F_t = -S_t xi - gamma_t v_t,  S_t = 8 G* sqrt(R* delta),
//   gamma_t = 2 sqrt(5/6) beta sqrt(S_t m*),  |F_t| <= mu_s |F_n|.
// xi (the tangential displacement) lives with the contact; before each increment it is rotated
// into the current tangent plane keeping its length (the contact frame turns with the pair).
// The increment uses the mid-step velocity (v_half, the midpoint rule for xi), the dashpot the
// velocity predicted at the end of the step (v_t), so both are second-order accurate.
// When the Coulomb limit is hit the force is scaled back onto the cone and xi is reset to the
// displacement that gives exactly that force (Cundall-Strack), so sliding stores no energy.
#include "dem/vec3.hpp"

namespace proppant::dem {

struct MindlinTangential {
  static double stiffness(double g_star, double r_star, double overlap) {
    return 8 * g_star * std::sqrt(r_star * overlap);
  }

  // Returns the tangential force on body i; n is the unit normal, v_t the tangential relative
  // velocity of i with respect to j at the contact point, xi the history (updated in place).
  // Branch-free: each select takes the value the corresponding branch would compute, so the
  // result is the same as with branches, and a batch of contacts vectorizes.
  static Vec3 force(Vec3& xi, const Vec3& n, const Vec3& v_half, const Vec3& v_t, double s_t,
                    double gamma_t, double limit, double dt) {
    const double len2 = norm2(xi);
    const Vec3 p = xi - dot(xi, n) * n;  // projected into the tangent plane
    const double l2 = norm2(p);
    Vec3 x = select(len2 > 0, select(l2 > 0, std::sqrt(len2 / l2) * p, p), xi);
    x += dt * (v_half - dot(v_half, n) * n);
    const Vec3 f = -s_t * x - gamma_t * v_t;
    const double f2 = norm2(f);
    const bool sliding = f2 > limit * limit;
    const Vec3 f_cone = (limit / std::sqrt(f2)) * f;
    xi = select(sliding, (-1.0 / s_t) * (f_cone + gamma_t * v_t), x);
    return select(sliding, f_cone, f);
  }
};

}  // namespace proppant::dem
