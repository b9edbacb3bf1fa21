#pragma once
// Collision operators on a block of kLanes cells (docs/physics.md section 2). Each operator is a
// struct with one static function; the kernel picks one at compile time (no per-cell dispatch).
// Inputs per lane: populations f, equilibria feq, relaxation rate omega (= 1/tau), and the Guo
// source S (only when kForce). Pi is the non-equilibrium second moment (regularized only).
#include "lbm/equilibrium.hpp"
#include "lbm/fluid_graph.hpp"

namespace proppant::lbm {

enum class Collision { BGK, TRT, Regularized, RecursiveRegularized, CentralMoment };  // last two: collision_recursive.hpp, collision_central.hpp

template <class Real>
struct alignas(64) LaneBlock {
  Real f[kQ][kLanes];
  Real feq[kQ][kLanes];
  Real rho[kLanes], ux[kLanes], uy[kLanes], uz[kLanes];
  Real fx[kLanes], fy[kLanes], fz[kLanes], ieps[kLanes];
  Real omega[kLanes], omega_minus[kLanes];
  Real omega_bulk[kLanes];  // rate of the trace of Pi^neq (regularized operators; = omega unless set)
  Real pi[6][kLanes];  // Pi^neq = sum_q (f_q - feq_q) c_qa c_qb
};

template <class Real, bool kForce>
[[gnu::always_inline]] inline Real source(const LaneBlock<Real>& b, int q, int l) {
  if constexpr (!kForce) return Real(0);
  else return guo_source(q, b.ux[l], b.uy[l], b.uz[l], b.fx[l], b.fy[l], b.fz[l], b.ieps[l]);
}

// Separate relaxation of the trace of Pi^neq (bulk viscosity; docs/stability.md, "trace
// relaxation"). The regularized operators relax all of Pi^neq at omega; relaxing its isotropic
// part tr(Pi)/3 I at omega_bulk instead adds, per direction,
//   (omega - omega_bulk) w_q 9/2 (|c_q|^2 - 1) tr(Pi)/3
// and, with forcing, moves the isotropic part of the Guo source's second moment, 2 u.F / (3 eps) I,
// from the factor (1 - omega/2) to (1 - omega_bulk/2). The shear stress (trace-free part) is
// untouched, so an incompressible laminar flow (tr Pi^neq ~ rho div u ~ 0) is left alone, while
// acoustic (compression) modes are damped at the rate omega_bulk: omega_bulk = 1 removes the
// non-equilibrium trace every step. With omega_bulk = omega the term is exactly zero.
template <class Real, bool kForce, int q>
[[gnu::always_inline]] inline Real bulk_correction(const LaneBlock<Real>& b, int l, Real tr) {
  constexpr int c2 = kC[q][0] * kC[q][0] + kC[q][1] * kC[q][1] + kC[q][2] * kC[q][2];
  const Real dw = b.omega[l] - b.omega_bulk[l];
  Real iso = tr * Real(1.0 / 3);
  if constexpr (kForce)
    iso += Real(1.0 / 3) * b.ieps[l] * (b.ux[l] * b.fx[l] + b.uy[l] * b.fy[l] + b.uz[l] * b.fz[l]);
  return Real(kW[q] * 4.5 * (c2 - 1)) * dw * iso;
}

// BGK: f* = f - omega (f - feq) + (1 - omega/2) S.
struct BGK {
  static constexpr bool kNeedsPi = false;
  template <class Real, bool kForce>
  [[gnu::always_inline]] static void collide(LaneBlock<Real>& b) {
    static_for<0, kQ>([&](auto Q) {
      constexpr int q = Q;
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        const Real om = b.omega[l];
        b.f[q][l] += -om * (b.f[q][l] - b.feq[q][l]) + (Real(1) - Real(0.5) * om) * source<Real, kForce>(b, q, l);
      }
    });
  }
};

// TRT (Ginzburg): symmetric part relaxes with omega+ = 1/tau (viscosity), antisymmetric part with
// omega- from the magic parameter Lambda = (tau+ - 1/2)(tau- - 1/2); Lambda = 3/16 puts the
// half-way bounce-back wall exactly midway for Poiseuille flow. Source split the same way.
struct TRT {
  static constexpr bool kNeedsPi = false;
  template <class Real, bool kForce>
  [[gnu::always_inline]] static void collide(LaneBlock<Real>& b) {
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const Real om = b.omega[l];
      b.f[0][l] += -om * (b.f[0][l] - b.feq[0][l]) + (Real(1) - Real(0.5) * om) * source<Real, kForce>(b, 0, l);
    }
    static_for<1, kQ, 2>([&](auto Q) {
      constexpr int q = Q, o = q + 1;
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        const Real op = b.omega[l], om = b.omega_minus[l];
        const Real fp = Real(0.5) * (b.f[q][l] + b.f[o][l]), fm = Real(0.5) * (b.f[q][l] - b.f[o][l]);
        const Real ep = Real(0.5) * (b.feq[q][l] + b.feq[o][l]), em = Real(0.5) * (b.feq[q][l] - b.feq[o][l]);
        Real sp = Real(0), sm = Real(0);
        if constexpr (kForce) {
          const Real sq = source<Real, kForce>(b, q, l), so = source<Real, kForce>(b, o, l);
          sp = Real(0.5) * (sq + so) * (Real(1) - Real(0.5) * op);
          sm = Real(0.5) * (sq - so) * (Real(1) - Real(0.5) * om);
        }
        const Real dp = -op * (fp - ep) + sp, dm = -om * (fm - em) + sm;
        b.f[q][l] += dp + dm;
        b.f[o][l] += dp - dm;
      }
    });
  }
};

// Regularized (Latt & Chopard): the non-equilibrium part is replaced by its projection on the
// second-order Hermite moments before relaxing, f* = feq + (1 - omega) f1 + (1 - omega/2) S,
// f1_q = w_q [c_q . J1 / c_s^2 + Q_q : Pi^neq / (2 c_s^4)], Q_q = c_q c_q - c_s^2 I, J1 = -F/2. Higher-order non-equilibrium
// content (the ghost modes that destabilise BGK near tau = 1/2) is dropped every step.
struct Regularized {
  static constexpr bool kNeedsPi = true;
  template <class Real, bool kForce>
  [[gnu::always_inline]] static void collide(LaneBlock<Real>& b) {
    static_for<0, kQ>([&](auto Q) {
      constexpr int q = Q;
      constexpr Real cx = Real(kC[q][0]), cy = Real(kC[q][1]), cz = Real(kC[q][2]);
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        const Real tr = b.pi[0][l] + b.pi[1][l] + b.pi[2][l];
        const Real qpi = cx * cx * b.pi[0][l] + cy * cy * b.pi[1][l] + cz * cz * b.pi[2][l] +
                         Real(2) * (cx * cy * b.pi[3][l] + cx * cz * b.pi[4][l] + cy * cz * b.pi[5][l]) -
                         tr * Real(kCs2);
        Real f1 = Real(kW[q] * 4.5) * qpi;
        // First-order part of f - feq: sum (f - feq) c = j - rho u = -F/2 with Guo's velocity.
        // Keeping it (relaxed like the rest) gives the post-collision momentum rho u + F/2 of
        // BGK; dropping it would lose (1 - omega) F / 2 per step.
        if constexpr (kForce) f1 -= Real(kW[q] * 1.5) * (cx * b.fx[l] + cy * b.fy[l] + cz * b.fz[l]);
        const Real om = b.omega[l];
        b.f[q][l] = b.feq[q][l] + (Real(1) - om) * f1 + (Real(1) - Real(0.5) * om) * source<Real, kForce>(b, q, l) +
                    bulk_correction<Real, kForce, q>(b, l, tr);
      }
    });
  }
};

}  // namespace proppant::lbm
