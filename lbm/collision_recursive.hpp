#pragma once
// Recursive regularized collision (Malaspinas 2015, "Increasing stability and accuracy of the
// lattice Boltzmann scheme: recursivity and regularization", arXiv:1505.06900; Coreixas et al.
// 2017, Phys. Rev. E 96, 033306). docs/physics.md section 2 names the regularized family; this member
// is the one the stability study (docs/stability.md) picked for the thesis T-fracture regime.
//
// As the projected regularized operator (lbm/collision.hpp), the populations are rebuilt every
// step from rho, u and Pi^neq only, so ghost modes never accumulate; in addition the
// reconstruction carries the third-order Hermite terms that D3Q19 supports (xxy, xxz, xyy, yyz,
// xzz, yzz; H_xxx and H_xyz vanish identically on D3Q19):
//   equilibrium   a0_aab = rho u_a^2 u_b
//   off-equilibrium, recursively from the second order (Chapman-Enskog):
//                 a1_aab = 2 u_a Pi_ab + u_b Pi_aa
//   f*_q = feq2_q + w_q/(2 c_s^6) sum_six H_q,aab (a0_aab + (1 - omega) a1_aab)
//          + (1 - omega) f1_q + (1 - omega/2) S_q
// (1/(6 c_s^6) times the three index permutations of each aab gives the 1/(2 c_s^6) = 27/2.)
// The third-order terms carry no mass, momentum or second moment, so conservation and the
// viscosity are those of the projected operator.
#include "lbm/collision.hpp"

namespace proppant::lbm {

struct RecursiveRegularized {
  static constexpr bool kNeedsPi = true;
  template <class Real, bool kForce>
  [[gnu::always_inline]] static void collide(LaneBlock<Real>& b) {
    Real a3[6][kLanes];  // xxy, xxz, yyx, yyz, zzx, zzy: a0 + (1 - omega) a1
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const Real ux = b.ux[l], uy = b.uy[l], uz = b.uz[l], r = b.rho[l], w1 = Real(1) - b.omega[l];
      const Real pxx = b.pi[0][l], pyy = b.pi[1][l], pzz = b.pi[2][l];
      const Real pxy = b.pi[3][l], pxz = b.pi[4][l], pyz = b.pi[5][l];
      // With the trace relaxed at omega_bulk (bulk_correction, lbm/collision.hpp) the relaxed
      // diagonal carries (omega - omega_bulk) tr(Pi)/3 more; it enters a1 through u_b Pi_aa.
      const Real wb = (b.omega[l] - b.omega_bulk[l]) * (pxx + pyy + pzz) * Real(1.0 / 3);
      a3[0][l] = r * ux * ux * uy + w1 * (Real(2) * ux * pxy + uy * pxx) + wb * uy;
      a3[1][l] = r * ux * ux * uz + w1 * (Real(2) * ux * pxz + uz * pxx) + wb * uz;
      a3[2][l] = r * uy * uy * ux + w1 * (Real(2) * uy * pxy + ux * pyy) + wb * ux;
      a3[3][l] = r * uy * uy * uz + w1 * (Real(2) * uy * pyz + uz * pyy) + wb * uz;
      a3[4][l] = r * uz * uz * ux + w1 * (Real(2) * uz * pxz + ux * pzz) + wb * ux;
      a3[5][l] = r * uz * uz * uy + w1 * (Real(2) * uz * pyz + uy * pzz) + wb * uy;
    }
    static_for<0, kQ>([&](auto Q) __attribute__((always_inline)) {
      constexpr int q = Q;
      constexpr int cx = kC[q][0], cy = kC[q][1], cz = kC[q][2];
      // H_aab = c_a^2 c_b - c_s^2 c_b, constants per direction.
      constexpr Real h[6] = {Real((cx * cx - kCs2) * cy), Real((cx * cx - kCs2) * cz),
                             Real((cy * cy - kCs2) * cx), Real((cy * cy - kCs2) * cz),
                             Real((cz * cz - kCs2) * cx), Real((cz * cz - kCs2) * cy)};
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        const Real tr = b.pi[0][l] + b.pi[1][l] + b.pi[2][l];
        const Real qpi = Real(cx * cx) * b.pi[0][l] + Real(cy * cy) * b.pi[1][l] + Real(cz * cz) * b.pi[2][l] +
                         Real(2) * (Real(cx * cy) * b.pi[3][l] + Real(cx * cz) * b.pi[4][l] + Real(cy * cz) * b.pi[5][l]) -
                         tr * Real(kCs2);
        Real f1 = Real(kW[q] * 4.5) * qpi;
        // First-order part of f - feq (= -F/2 with Guo's velocity), as in Regularized.
        if constexpr (kForce) f1 -= Real(kW[q] * 1.5) * (Real(cx) * b.fx[l] + Real(cy) * b.fy[l] + Real(cz) * b.fz[l]);
        Real s3 = Real(0);
        static_for<0, 6>([&](auto M) __attribute__((always_inline)) {
          if constexpr (h[M] != Real(0)) s3 += h[M] * a3[M][l];
        });
        const Real om = b.omega[l];
        b.f[q][l] = b.feq[q][l] + Real(kW[q] * 13.5) * s3 + (Real(1) - om) * f1 +
                    (Real(1) - Real(0.5) * om) * source<Real, kForce>(b, q, l) +
                    bulk_correction<Real, kForce, q>(b, l, tr);
      }
    });
  }
};

}  // namespace proppant::lbm
