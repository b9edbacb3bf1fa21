#pragma once
// The strain-rate invariant of a cell from its non-equilibrium second moment (docs/physics.md
// section 2.5), the input of every relaxation rate that depends on the flow (power law, the
// Smagorinsky and QR closures). With Pi1 = Pi^neq + (uF + Fu) / (2 eps) (the Guo correction,
// docs/physics.md section 2.4) and D = dev Pi1 its trace-free part, S = -D / (2 rho c_s^2 tau), so
//   gamma = sqrt(2 S:S) = A / tau,   A = 3 |D| / (sqrt 2 rho).
// Only the trace-free part: the strain rate of the (incompressible) fluid is trace-free; the
// trace of Pi1 is acoustic/compressibility noise, strongest at inlets and edges, and would lower
// the viscosity there spuriously.
// One scalar function for the kernel's lane loop (lbm/relaxation_rate.hpp) and the solver's
// per-cell state (Solver::state_from), so that both see the same number.
#include <array>
#include <cmath>

#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"  // kPiA, kPiB: the order of Pi's six components

namespace proppant::lbm {

struct StrainInvariant {
  double dev[6];  // D = dev Pi1 (xx, yy, zz, xy, xz, yz)
  double A;       // 3 |D| / (sqrt 2 rho) = gamma tau
};

// p: Pi^neq (same order); with kGuo the correction (uF + Fu) ieps / 2 is added first. Arguments
// by value, so that the kernel's lane loop keeps its locals in registers.
template <bool kGuo>
[[gnu::always_inline]] inline StrainInvariant strain_invariant(std::array<double, 6> p, double rho,
                                                               std::array<double, 3> u, std::array<double, 3> F,
                                                               double ieps) {
  if constexpr (kGuo)
    static_for<0, 6>([&](auto M) __attribute__((always_inline)) {
      p[M] += 0.5 * ieps * (u[kPiA[M]] * F[kPiB[M]] + F[kPiA[M]] * u[kPiB[M]]);
    });
  StrainInvariant s;
  const double tr3 = (p[0] + p[1] + p[2]) * (1.0 / 3.0);
  s.dev[0] = p[0] - tr3;
  s.dev[1] = p[1] - tr3;
  s.dev[2] = p[2] - tr3;
  s.dev[3] = p[3];
  s.dev[4] = p[4];
  s.dev[5] = p[5];
  const double P2 = s.dev[0] * s.dev[0] + s.dev[1] * s.dev[1] + s.dev[2] * s.dev[2] +
                    2.0 * (p[3] * p[3] + p[4] * p[4] + p[5] * p[5]);
  // 3 / sqrt 2; the kernels are built with -fno-math-errno, so the sqrt vectorizes.
  s.A = 2.1213203435596424 * std::sqrt(P2) / rho;
  return s;
}

}  // namespace proppant::lbm
