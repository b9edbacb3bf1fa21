#pragma once
// Rolling friction, EDEM's standard model ("type A", constant directional torque):
//   tau_i = -mu_r |F_n| R_i omega_rel / |omega_rel|,  omega_rel = omega_i - omega_j
// (docs/physics.md section 3). A constant torque would overshoot and reverse the spin once the
// rolling has stopped; the magnitude is therefore capped at what brings omega_rel exactly to
// zero within one step: dt k (R_i/I_i + R_j/I_j) <= |omega_rel|, with k the torque per radius.
#include "dem/vec3.hpp"

namespace proppant::dem {

struct RollingEdemA {
  // Torque per unit lever arm (torque on i = -k R_i w_hat, on j = +k R_j w_hat), where
  // inv_arm_inertia = R_i/I_i + R_j/I_j (R_j/I_j = 0 for a wall or a fixed particle).
  // Branch-free (selects, as in contact_tangential.hpp); w_hat = 0 when omega_rel = 0.
  static double torque_per_radius(double mu_r, double fn_abs, const Vec3& omega_rel,
                                  double inv_arm_inertia, double dt, Vec3& w_hat) {
    const double w = norm(omega_rel);
    w_hat = select(w == 0, Vec3{}, (1.0 / w) * omega_rel);
    const double k = mu_r * fn_abs;
    const double stop = inv_arm_inertia > 0 ? w / (dt * inv_arm_inertia) : k;
    return w == 0 ? 0.0 : (k < stop ? k : stop);
  }
};

}  // namespace proppant::dem
