#pragma once
// Smagorinsky sub-grid closure (Smagorinsky 1963; in LBM form Hou, Sterling, Chen & Doolen 1996),
// an optional stabiliser for the under-resolved thesis T (docs/stability.md): the eddy viscosity
//   nu_t = (C_s dx)^2 |S|,   |S| = gamma = sqrt(2 S:S),   dx = 1 in lattice units,
// is added to the molecular one. The strain comes from the same non-equilibrium moment the power
// law uses, gamma = A / tau with A = 3 |dev Pi1| / (sqrt 2 rho) (lbm/power_law.hpp), and it is
// the total tau that sets it, so tau = tau_0 + 3 C^2 A / tau, i.e.
//   tau^2 - tau_0 tau - 3 C^2 A = 0   ->   tau = (tau_0 + sqrt(tau_0^2 + 12 C^2 A)) / 2,
// explicit per cell. tau_0 is the molecular relaxation time: constant (Newtonian) or the power
// law's tau at this A. (With the power law this is a splitting: tau_0 is solved at the shear rate
// A / tau_0, not at the slightly lower A / tau. It is still one well-defined stress -> shear-rate
// law, and `proppant verify poiseuille_smagorinsky` checks the solver against its exact profile.)
// With C = 0 the formula gives tau_0 exactly (sqrt(x^2) = |x| in IEEE arithmetic), but the kernel
// compiles this in only when the case asks for it (SmagorinskyClosure, lbm/relaxation_rate.hpp).
#include <cmath>

namespace proppant::lbm {

// c2 = C_s^2 (lattice, dx = 1); A = gamma * tau (the power-law invariant); returns the total tau.
[[gnu::always_inline]] inline double smagorinsky_tau(double tau0, double A, double c2) {
  return 0.5 * (tau0 + std::sqrt(tau0 * tau0 + 12.0 * c2 * A));
}

}  // namespace proppant::lbm
