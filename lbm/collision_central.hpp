#pragma once
// Central-moment regularized collision (docs/lbm-central-moment.md). D3Q19 has 19 independent
// raw moments: rho, j_a, M_ab (6), the six third moments M_aab = sum f c_a^2 c_b (a != b) and the
// three fourth moments M_aabb = sum f c_a^2 c_b^2 (a < b). The populations are rebuilt every step
// from post-collision values of all 19:
//   rho and j = rho u + F/2 (Guo), M_ab relaxed as in the regularized operator (shear part at
//   omega, trace at omega_bulk, Guo's second moment at (1 - omega/2) / (1 - omega_bulk/2)), the
//   third moments those of a Maxwellian about u with the relaxed second central moment
//   K_ab = M_ab - rho u_a u_b (third central moments 0), and the fourth moments those of the
//   second-order Hermite expansion with the relaxed second moment:
//     M_aab  = 2 u_a K_ab + u_b K_aa + rho u_a^2 u_b
//     M_aabb = (M_aa + M_bb)/3 - rho/9.
// The point is the fourth moments: the second-order equilibrium of D3Q19 carries M_xxyy =
// rho/9 + rho (u_x^2 + u_y^2)/3 - rho u_z^2/6 (the regularized non-equilibrium adds -Pi_zz/6),
// and that spurious -M_zz/6 drives a secondary flow in a duct at tau near 1/2; the third moments
// must then be the Maxwellian's too, not the recursive regularized Hermite terms, which alias on
// D3Q19 (docs/lbm-central-moment.md, "why").
// Populations from the moments (inverse of the moment matrix; primed = minus the rest-state
// value rho/3 for M_aa, rho/9 for M_aabb):
//   f_0          = rho/3 - sum_a M'_aa + sum_{a<b} M'_aabb
//   f_(+-a)      = rho/18 + (M'_aa - sum_{b!=a} M'_aabb)/2 +- (j_a - sum_{b!=a} M_bba)/2
//   f_(sa,sb)    = rho/36 + (M'_aabb + sa sb M_ab + sb M_aab + sa M_bba)/4   (sa, sb = +-1)
#include "lbm/collision.hpp"

namespace proppant::lbm {

struct CentralMoment {
  static constexpr bool kNeedsPi = true;
  static constexpr bool kQRClosure = true;  // kernels with the QR closure are compiled for it
  template <class Real, bool kForce>
  [[gnu::always_inline]] static void collide(LaneBlock<Real>& b) {
    // Per lane: j (3), M'_ab (6: xx yy zz xy xz yz), M_aab (index [a][b], a != b), M'_aabb (xy xz yz).
    // Written out with scalar locals so that the lane loop vectorizes.
    Real j[3][kLanes], m2[6][kLanes], m3[3][3][kLanes], m4[3][kLanes];
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const Real r = b.rho[l], om = b.omega[l], obk = b.omega_bulk[l], ie = b.ieps[l];
      const Real ux = b.ux[l], uy = b.uy[l], uz = b.uz[l];
      Real fx = Real(0), fy = Real(0), fz = Real(0);
      if constexpr (kForce) { fx = b.fx[l]; fy = b.fy[l]; fz = b.fz[l]; }
      const Real tr3 = (b.pi[0][l] + b.pi[1][l] + b.pi[2][l]) * Real(1.0 / 3);
      const Real gtr3 = Real(2.0 / 3) * ie * (ux * fx + uy * fy + uz * fz);
      const Real w1 = Real(1) - om, s1 = Real(1) - Real(0.5) * om;
      const Real iso = (Real(1) - obk) * tr3 + (Real(1) - Real(0.5) * obk) * gtr3 - w1 * tr3 - s1 * gtr3;
      // Relaxed non-equilibrium second moment plus Guo's source part.
      const Real vxx = w1 * b.pi[0][l] + s1 * Real(2) * ie * ux * fx + iso;
      const Real vyy = w1 * b.pi[1][l] + s1 * Real(2) * ie * uy * fy + iso;
      const Real vzz = w1 * b.pi[2][l] + s1 * Real(2) * ie * uz * fz + iso;
      const Real vxy = w1 * b.pi[3][l] + s1 * ie * (ux * fy + fx * uy);
      const Real vxz = w1 * b.pi[4][l] + s1 * ie * (ux * fz + fx * uz);
      const Real vyz = w1 * b.pi[5][l] + s1 * ie * (uy * fz + fy * uz);
      const Real rxx = r * ux * ux, ryy = r * uy * uy, rzz = r * uz * uz;
      const Real rxy = r * ux * uy, rxz = r * ux * uz, ryz = r * uy * uz;
      // M'_ab (minus rho/3 on the diagonal) and the central K'_ab = M'_ab - rho u_a u_b.
      m2[0][l] = rxx * ie + vxx; m2[1][l] = ryy * ie + vyy; m2[2][l] = rzz * ie + vzz;
      m2[3][l] = rxy * ie + vxy; m2[4][l] = rxz * ie + vxz; m2[5][l] = ryz * ie + vyz;
      const Real em = ie - Real(1);
      const Real kxx = rxx * em + vxx, kyy = ryy * em + vyy, kzz = rzz * em + vzz;
      const Real kxy = rxy * em + vxy, kxz = rxz * em + vxz, kyz = ryz * em + vyz;
      j[0][l] = r * ux + Real(0.5) * fx; j[1][l] = r * uy + Real(0.5) * fy; j[2][l] = r * uz + Real(0.5) * fz;
      // With K_ab = rho/3 delta_ab + K'_ab: M_aab = u_b (rho/3 + rho u_a^2 + K'_aa) + 2 u_a K'_ab.
      const Real dx = r * Real(1.0 / 3) + rxx + kxx, dy = r * Real(1.0 / 3) + ryy + kyy, dz = r * Real(1.0 / 3) + rzz + kzz;
      m3[0][1][l] = uy * dx + Real(2) * ux * kxy;  // xxy
      m3[0][2][l] = uz * dx + Real(2) * ux * kxz;  // xxz
      m3[1][0][l] = ux * dy + Real(2) * uy * kxy;  // yyx
      m3[1][2][l] = uz * dy + Real(2) * uy * kyz;  // yyz
      m3[2][0][l] = ux * dz + Real(2) * uz * kxz;  // zzx
      m3[2][1][l] = uy * dz + Real(2) * uz * kyz;  // zzy
      // M'_aabb = (M'_aa + M'_bb)/3: the fourth moment of the second-order Hermite expansion with
      // the relaxed second moment, c_s^2 (M_aa + M_bb) - c_s^4 rho, without D3Q19's -M_cc/6.
      m4[0][l] = Real(1.0 / 3) * (m2[0][l] + m2[1][l]);
      m4[1][l] = Real(1.0 / 3) * (m2[0][l] + m2[2][l]);
      m4[2][l] = Real(1.0 / 3) * (m2[1][l] + m2[2][l]);
    }
#pragma omp simd
    for (int l = 0; l < kLanes; ++l)
      b.f[0][l] = b.rho[l] * Real(1.0 / 3) - (m2[0][l] + m2[1][l] + m2[2][l]) + (m4[0][l] + m4[1][l] + m4[2][l]);
    static_for<1, kQ>([&](auto Q) {
      constexpr int q = Q;
      constexpr int cx = kC[q][0], cy = kC[q][1], cz = kC[q][2];
      constexpr int nz = cx * cx + cy * cy + cz * cz;
      if constexpr (nz == 1) {
        constexpr int a = cx != 0 ? 0 : cy != 0 ? 1 : 2, s = cx + cy + cz;
        constexpr int b1 = a == 0 ? 1 : 0, b2 = a == 2 ? 1 : 2;  // the other two axes
        constexpr int p1 = a + b1 - 1, p2 = a + b2 - 1;             // plane index of (a, b): xy 0, xz 1, yz 2
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) {
          const Real even = b.rho[l] * Real(1.0 / 18) + Real(0.5) * (m2[a][l] - m4[p1][l] - m4[p2][l]);
          const Real odd = Real(0.5) * (j[a][l] - m3[b1][a][l] - m3[b2][a][l]);
          b.f[q][l] = s > 0 ? even + odd : even - odd;
        }
      } else {
        constexpr int a = cx != 0 ? 0 : 1, c = cz != 0 ? 2 : 1;  // the plane (a, c), a < c
        constexpr int sa = kC[q][a], sc = kC[q][c];
        constexpr int p = a + c - 1, mo = a == 0 ? (c == 1 ? 3 : 4) : 5;
#pragma omp simd
        for (int l = 0; l < kLanes; ++l)
          b.f[q][l] = b.rho[l] * Real(1.0 / 36) +
                      Real(0.25) * (m4[p][l] + Real(sa * sc) * m2[mo][l] + Real(sc) * m3[a][c][l] + Real(sa) * m3[c][a][l]);
      }
    });
  }
};

}  // namespace proppant::lbm
