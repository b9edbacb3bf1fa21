#pragma once
// Second-order equilibrium in the volume-averaged (Guo-Zhao 2002) form, docs/physics.md sections 2, 4:
//   f_q^eq = w_q rho [1 + c.u / c_s^2 + (c.u)^2 / (2 c_s^4 eps) - u.u / (2 c_s^2 eps)]
// with eps the fluid fraction (eps = 1: the plain LBM equilibrium), and the Guo forcing source
// (without its (1 - omega/2) prefactor), F the body-force density:
//   S_q = w_q [ c.F / c_s^2 + ((c.u)(c.F) - c_s^2 u.F) / (c_s^4 eps) ]
// whose moments are 0, F and (uF + Fu)/eps. Velocity is u = (sum_q f_q c_q + F/2) / rho.
#include "lbm/d3q19.hpp"

namespace proppant::lbm {

template <class Real>
[[gnu::always_inline]] inline Real equilibrium(int q, Real rho, Real ux, Real uy, Real uz, Real inv_eps = Real(1)) {
  const Real cu = Real(kC[q][0]) * ux + Real(kC[q][1]) * uy + Real(kC[q][2]) * uz;
  const Real uu = ux * ux + uy * uy + uz * uz;
  return Real(kW[q]) * rho *
         (Real(1) + Real(3) * cu + inv_eps * (Real(4.5) * cu * cu - Real(1.5) * uu));
}

template <class Real>
[[gnu::always_inline]] inline Real guo_source(int q, Real ux, Real uy, Real uz, Real fx, Real fy, Real fz,
                       Real inv_eps = Real(1)) {
  const Real cu = Real(kC[q][0]) * ux + Real(kC[q][1]) * uy + Real(kC[q][2]) * uz;
  const Real cf = Real(kC[q][0]) * fx + Real(kC[q][1]) * fy + Real(kC[q][2]) * fz;
  const Real uf = ux * fx + uy * fy + uz * fz;
  return Real(kW[q]) * (Real(3) * cf + inv_eps * (Real(9) * cu * cf - Real(3) * uf));
}

// Second-moment tensor component index: xx, yy, zz, xy, xz, yz.
inline constexpr int kPiA[6] = {0, 1, 2, 0, 0, 1};
inline constexpr int kPiB[6] = {0, 1, 2, 1, 2, 2};

}  // namespace proppant::lbm
