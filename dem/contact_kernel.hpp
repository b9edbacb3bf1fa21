#pragma once
// The contact kernel: one particle-particle or particle-wall contact, composed from the
// sub-models (Hertz normal + dashpot, Mindlin tangential with history, EDEM rolling, SJKR
// cohesion). Templated on the optional sub-models so that a scene without rolling friction or
// cohesion runs a kernel without them (the choice is made once per run in DemSystem).
#include "dem/contact_cohesion.hpp"
#include "dem/contact_normal.hpp"
#include "dem/contact_rolling.hpp"
#include "dem/contact_tangential.hpp"
#include "dem/material.hpp"

namespace proppant::dem {

// Result of one contact on body i (force, torque) and on body j (torque; force_j = -force).
struct ContactResult {
  Vec3 force, torque_i, torque_j;
};

// The inputs of one contact, grouped as the contact law reads them.
// Geometry: n the unit normal from i towards j (or the wall), overlap > 0, r_star the effective
// radius, arm_i and arm_j the distances from the centres to the contact point.
struct ContactGeometry {
  Vec3 n;
  double overlap, r_star, arm_i, arm_j;
};
// Motion: v_c the velocity of i's contact point relative to j's predicted at the end of the
// step (for the dashpots), v_half the same at mid-step (for the spring), omega_rel =
// omega_i - omega_j.
struct ContactMotion {
  Vec3 v_c, v_half, omega_rel;
};
// Inertia: m_star the effective mass, inv_arm_inertia = R_i/I_i + R_j/I_j for the rolling cap,
// radius_i and radius_j the rolling lever arms (R_j unused for a wall).
struct ContactInertia {
  double m_star, inv_arm_inertia, radius_i, radius_j;
};

// xi: the tangential spring (history), updated in place.
template <bool Rolling, bool Cohesion>
inline ContactResult contact_law(const PairProperties& pp, const ContactGeometry& g, const ContactMotion& m,
                                 const ContactInertia& in, Vec3& xi, double dt) {
  const Vec3& n = g.n;
  const Vec3& v_c = m.v_c;
  const double overlap = g.overlap, r_star = g.r_star, m_star = in.m_star;
  const double v_n = dot(v_c, n);  // > 0: approaching
  const Vec3 v_t = v_c - v_n * n;
  const double s_n = HertzNormal::stiffness(pp.e_star, r_star, overlap);
  const double f_rep = HertzNormal::force(s_n, overlap, pp.beta, m_star, v_n);
  double f_n = f_rep;
  if constexpr (Cohesion) f_n -= CohesionSjkr::force(pp.cohesion, r_star, overlap);
  const double s_t = pp.st_over_sn * s_n;
  const double gamma_t = kDampingFactor * pp.beta * pp.sqrt_st_over_sn * std::sqrt(s_n * m_star);
  const double fn_abs = std::abs(f_rep);
  const Vec3 f_t = MindlinTangential::force(xi, n, m.v_half, v_t, s_t, gamma_t, pp.mu_s * fn_abs, dt);
  ContactResult r;
  r.force = f_t - f_n * n;
  r.torque_i = cross(g.arm_i * n, f_t);
  r.torque_j = cross(g.arm_j * n, f_t);
  if constexpr (Rolling) {
    Vec3 w_hat;
    const double k = RollingEdemA::torque_per_radius(pp.mu_r, fn_abs, m.omega_rel, in.inv_arm_inertia,
                                                      dt, w_hat);
    r.torque_i -= (k * in.radius_i) * w_hat;
    r.torque_j += (k * in.radius_j) * w_hat;
  }
  return r;
}

}  // namespace proppant::dem
