#pragma once
// Patch boundary conditions on half-way links (docs/physics.md section 2.7). For a fluid cell x
// whose neighbour x - c_q is a patch voxel, `bounced` is the post-collision population f*_opp(q)(x)
// that half-way bounce-back would return; these give the incoming f_q(x, t+1) instead.
#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"

namespace proppant::lbm {

// Velocity inlet: bounce-back with the momentum term (Ladd), wall density rho0 = 1, so the
// prescribed mass flux rho0 u_w . n per face is exact:  f_q = f*_opp(q) + 2 w_q rho0 c_q.u_w / c_s^2.
inline double velocity_bounce_back(int q, double bounced, const double* uw) {
  const double cu = kC[q][0] * uw[0] + kC[q][1] * uw[1] + kC[q][2] * uw[2];
  return bounced + 6.0 * kW[q] * cu;
}

// Pressure outlet: anti-bounce-back (Ginzburg; Krueger et al. 2017 eq. 5.53) with the wall
// velocity taken as the cell's velocity u:
//   f_q = -f*_opp(q) + 2 w_q rho_w [1 + (c_q.u)^2 / (2 c_s^4) - u.u / (2 c_s^2)].
inline double anti_bounce_back(int q, double bounced, double rho_w, const double* u) {
  const double cu = kC[q][0] * u[0] + kC[q][1] * u[1] + kC[q][2] * u[2];
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  return -bounced + 2.0 * kW[q] * rho_w * (1.0 + 4.5 * cu * cu - 1.5 * uu);
}

// Pressure outlet by non-equilibrium extrapolation (Guo, Zheng & Shi 2002, Chinese Phys. 11,
// 366; docs/physics.md section 2): the population arriving from the outlet voxel is the
// equilibrium at the outlet density and the velocity of the fluid cell s facing that voxel plus
// s's post-collision non-equilibrium part in that direction, f_q = feq_q(rho_w, u) + f*_q -
// feq_q(rho, u) = f*_q + (rho_w - rho) feq_q(1, u) (feq is linear in rho), with rho, u, f*_q and
// eps (ie = 1/eps) those of s. The caller picks s (lbm/solver.cpp build_extrapolation_sources).
// Anti-bounce-back reflects the cell's non-equilibrium with the sign flipped and, near tau = 1/2
// where it is barely damped, feeds a growing wall-edge mode (docs/stability.md); this copy does not.
inline double pressure_extrapolation(int q, double fstar_q, double rho, const double* u, double rho_w,
                                     double ie) {
  return fstar_q + (rho_w - rho) * equilibrium<double>(q, 1.0, u[0], u[1], u[2], ie);
}

}  // namespace proppant::lbm
