#pragma once
// Velocity Verlet (docs/physics.md section 3): half kick, drift, forces, half kick; rotation with the
// same half kicks of omega by torque / I, I = 2/5 m R^2 (spheres need no orientation).
// The contact dashpots depend on velocity, which plain velocity Verlet only knows at mid-step
// (first-order error in the restitution, ~3% at 15 steps per contact). The first half kick
// therefore keeps its increment dv = v(n+1/2) - v(n), and the forces use the prediction
// v(n+1) ~ v(n+1/2) + dv for the dashpots and rolling friction (second order; the spring
// history integrates the mid-step velocity, the midpoint rule). docs/dem.md shows the gain.
//
// Stiff drag (docs/physics.md section 4): a per-particle linear drag F_d = c (u - v) is integrated
// exactly over each half kick with the other forces F frozen, i.e. the exact exponential
// relaxation of m dv/dt = F + c (u - v):
//   v(h) = v + (F/m + lambda (u - v)) h phi(lambda h),  lambda = c/m,  phi(z) = (1 - e^{-z})/z.
// v(h) lies between v and the terminal velocity u + F/c for every c and h, so a particle with
// a drag relaxation time far below dt relaxes to the fluid without overshoot; c -> 0 gives the
// plain kick. The momentum the drag exchanged, m (v(h) - v) - F h, is returned so the coupling
// can give exactly its reaction back to the fluid.
#include <cmath>

#include "dem/vec3.hpp"

namespace proppant::dem {

// (1 - e^{-z}) / z, accurate for small z.
inline double relax_factor(double z) { return z > 1e-8 ? -std::expm1(-z) / z : 1 - 0.5 * z; }

inline Vec3 kick(const Vec3& v, const Vec3& force, double inv_mass, double h) {
  return v + (h * inv_mass) * force;
}

// Half kick with drag coefficient c toward velocity u; impulse receives the drag momentum.
inline Vec3 kick_with_drag(const Vec3& v, const Vec3& force, double inv_mass, double c,
                           const Vec3& u, double h, Vec3& impulse) {
  const double lambda = c * inv_mass;
  const double g = h * relax_factor(lambda * h);
  const Vec3 dv = g * (inv_mass * force + lambda * (u - v));
  impulse += (1.0 / inv_mass) * dv - h * force;
  return v + dv;
}

}  // namespace proppant::dem
