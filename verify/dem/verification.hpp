#pragma once
// Small DEM scenes with exact or published answers (docs/physics.md section 8), used by
// `proppant verify` (coupling/app/verify_dem.cpp) and by the tests. Thesis sand throughout
// (dem/material.hpp) unless stated; no gravity in the impacts.
#include "dem/material.hpp"

namespace proppant::dem {

struct ImpactResult {
  double restitution = 0;       // -v_n(after) / v_n(before)
  double contact_time = 0;      // from the interpolated gap crossings, s
  double hertz_time = 0;        // elastic Hertz value at the same speed, s
  double steps_per_contact = 0;
};
// Normal impact of two equal spheres (relative speed v) or of a sphere on a flat wall (speed v),
// timestep = fraction x Rayleigh time of the sphere. `phase` in [0, 1) sets where in a step
// the first touch falls (the initial gap is (10 + phase) v dt): the discrete result depends on
// it, so verification averages over phases.
ImpactResult normal_impact(double e, DampingModel model, double dt_fraction, double v,
                           double radius, bool wall, double phase = 0.5);
// Mean and largest |restitution/e - 1| over `phases` evenly spaced phases, and the mean result.
struct ImpactSpread {
  ImpactResult mean;
  double mean_rel_err = 0, max_rel_err = 0;
};
ImpactSpread normal_impact_phases(double e, DampingModel model, double dt_fraction, double v,
                                  double radius, bool wall, int phases = 8);

// Oblique impact of a non-spinning sphere on a wall (thesis sand and wall, e = 0.5 calibrated,
// v_n = 0.5 m/s). psi1 = 2 v_t / (7 mu (1+e) v_n) is the normalised incidence (the tangential
// velocity of the contact point); returns psi2, the same normalisation of the contact point's
// rebound tangential velocity. Gross sliding throughout gives psi2 = psi1 - 1 exactly.
// reference = true integrates the same Hertz-Mindlin contact ODE independently of DemSystem
// (2e5 symplectic-Euler substeps per contact): the model's own dt -> 0 rebound curve.
double oblique_rebound(double psi1, double dt_fraction, bool reference);

struct InclineResult {
  double accel = 0, accel_pred = 0;            // along the slope, m/s^2
  double spin_accel = 0, spin_accel_pred = 0;  // rad/s^2
  double g_sin = 0;
};
// Sphere released at rest on a plane tilted by `degrees` (thesis sand on the wall material):
// measured accelerations between 0.25 T and T against Coulomb + EDEM rolling friction:
// static if tan(theta) <= mu_r; rolling a = 5/7 g (sin - mu_r cos) if
// tan(theta) <= (7 mu_s - 5 mu_r)/2; else sliding a = g (sin - mu_s cos),
// domega/dt = 5/2 (mu_s - mu_r) g cos / R.
InclineResult incline_run(double degrees, double duration);

}  // namespace proppant::dem
