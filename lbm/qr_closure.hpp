#pragma once
// QR eddy-viscosity closure (Verstappen's model from the invariants of the rate of strain;
// docs/lbm-qr-closure.md). With q = S:S/2 and r = -det S (S trace-free),
//   nu_t = C max(r, 0) / q      (dx = 1 in lattice units),
// which is zero wherever S has a zero eigenvalue: simple shear and any unidirectional flow
// u_x(y, z) (slot, duct), so it leaves a laminar slot alone in the continuum, and acts where the
// strain is three-dimensional (the jet impinging on the junction's far wall). The strain is the
// one the power law already uses, S = -3 dev Pi1 / (2 rho tau), so
//   nu_t = C R / tau,   R = 3 det(dev Pi1) / (rho dev Pi1 : dev Pi1),
// and, as for the Smagorinsky closure (lbm/smagorinsky.hpp), the total tau solves
//   tau^2 - tau_0 tau - 3 C R = 0   ->   tau = (tau_0 + sqrt(tau_0^2 + 12 C max(R, 0))) / 2,
// explicit per cell, tau_0 the molecular relaxation time at this cell's strain.
#include <cmath>

#include "lbm/fast_math.hpp"

namespace proppant::lbm {

// R = 3 det(D) / (rho D:D) for the trace-free D = dev Pi1 given as its diagonal (d0, d1, d2) and
// off-diagonal (xy, xz, yz) entries; 0 where D vanishes.
[[gnu::always_inline]] inline double qr_invariant(double d0, double d1, double d2, double xy, double xz, double yz,
                                                  double rho) {
  const double det = d0 * (d1 * d2 - yz * yz) - xy * (xy * d2 - yz * xz) + xz * (xy * yz - d1 * xz);
  const double dd = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * (xy * xy + xz * xz + yz * yz);
  return dd > 0.0 ? 3.0 * det / (rho * dd) : 0.0;
}

// Total tau from the molecular tau0, the invariant R and the constant C. vmax, not std::fmax:
// GCC calls libm's fmax (NaN rules) once per lane, which kept this loop of the kernel scalar;
// the two agree on every finite R.
[[gnu::always_inline]] inline double qr_tau(double tau0, double R, double c) {
  return 0.5 * (tau0 + std::sqrt(tau0 * tau0 + 12.0 * c * vmax(R, 0.0)));
}

}  // namespace proppant::lbm
