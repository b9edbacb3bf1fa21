#pragma once
// The fused stream-collide kernel over fluid cells with the AA pattern (docs/lbm.md), one array
// of 19 populations per cell, updated in place:
//   even step: read f_q from the cell's own slot q, collide, write f*_q to its own slot opposite(q)
//              (no neighbour access at all);
//   odd step:  read f_q from addr[q] (the neighbour's slot opposite(q), or the own slot q at a
//              wall = half-way bounce-back), collide, write f*_q to addr[opposite(q)].
// Every variant (operator, rheology, forcing, epsilon, parity, precision) is its own template
// instance, chosen once per run. Cells are processed in blocks of kLanes with lane-array stages
// so the compiler vectorizes the arithmetic (gathers/scatters on odd steps).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "lbm/collision.hpp"
#include "lbm/fast_math.hpp"
#include "lbm/power_law.hpp"
#include "lbm/qr_closure.hpp"
#include "lbm/smagorinsky.hpp"

namespace proppant::lbm {

enum class ForceMode { None, Constant, Field };
// Rheology of the kernel: constant tau, the power law, or the power law plus an eddy viscosity,
// Smagorinsky's (lbm/smagorinsky.hpp) or the QR closure's (lbm/qr_closure.hpp; a Newtonian fluid
// with a closure runs as a power law clamped to its one viscosity, so it needs no instance of
// its own).
enum class Viscosity { Newtonian, PowerLaw, PowerLawSmagorinsky, PowerLawQR };

template <class Real>
struct KernelData {
  Real* f = nullptr;
  const std::uint32_t* addr = nullptr;
  const std::uint32_t* block_addr = nullptr;  // FluidGraph::block_addr (odd-step fast path)
  const std::uint32_t* mixed_blocks = nullptr;  // FluidGraph::mixed_blocks
  const std::uint32_t* mixed_addr = nullptr;    // FluidGraph::mixed_addr
  std::size_t n_mixed = 0;
  std::size_t np = 0;
  const double* eps = nullptr;    // n_pad (kEps)
  // ForceMode::Field: force = 3 * n_pad, SoA fx | fy | fz, the explicit part F' of the force
  // density; friction = n_pad, the coefficient K of a linear friction -K u taken implicitly
  // (docs/lbm.md "Forcing"). The kernel writes the total force it applied, F' - K u, back
  // into force.
  double* force = nullptr;
  const double* friction = nullptr;
  Real* gamma = nullptr;          // n_pad: ln of the last shear rate (power law warm start)
  double fconst[3] = {0, 0, 0};
  double omega = 1, omega_minus = 1;  // Newtonian rates
  double magic = 3.0 / 16;            // TRT Lambda
  double smagorinsky_c2 = 0;          // C_s^2 (Viscosity::PowerLawSmagorinsky)
  double qr_c = 0;                    // C of the QR closure (Viscosity::PowerLawQR)
  double omega_bulk = 0;              // trace relaxation rate of the regularized operators; 0 = omega
  const PowerLaw* pl = nullptr;
};

template <class Real>
using KernelFn = void (*)(const KernelData<Real>&, std::size_t, std::size_t);

// Odd-step load, store and prefetch of mixed block m (a direction whose 8 addresses are not
// consecutive: x wrap of a periodic box, row ends next to walls): per direction a plain vector
// access or a gather/scatter through the block's own copy of its addresses (mixed_addr, read in
// list order instead of 18 scattered rows of addr). Out of line so that the common
// all-consecutive path stays small.
template <class Real>
[[gnu::noinline]] void load_mixed_block(const KernelData<Real>& d, std::size_t m, std::size_t c0, LaneBlock<Real>& b) {
  const Real* __restrict f = d.f;
  const std::uint32_t* ba = d.block_addr + c0 / kLanes * 18;
  const std::uint32_t* ma = d.mixed_addr + m * 18 * kLanes;
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) b.f[0][l] = f[c0 + l];
  static_for<1, kQ>([&](auto Q) {
    if (const std::uint32_t base = ba[Q - 1]; base != kGatherBlock) {
      const Real* src = f + base;  // pointer first: `base + l` in 32 bits could wrap
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) b.f[Q][l] = src[l];
    } else {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) b.f[Q][l] = f[ma[(Q - 1) * kLanes + l]];
    }
  });
}

template <class Real>
[[gnu::noinline]] void store_mixed_block(const KernelData<Real>& d, std::size_t m, std::size_t c0, const LaneBlock<Real>& b) {
  Real* __restrict f = d.f;
  const std::uint32_t* ba = d.block_addr + c0 / kLanes * 18;
  const std::uint32_t* ma = d.mixed_addr + m * 18 * kLanes;
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) f[c0 + l] = b.f[0][l];
  static_for<1, kQ>([&](auto Q) {
    constexpr int o = opposite(Q);
    if (const std::uint32_t base = ba[o - 1]; base != kGatherBlock) {
      Real* dst = f + base;
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) dst[l] = b.f[Q][l];
    } else {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) f[ma[(o - 1) * kLanes + l]] = b.f[Q][l];
    }
  });
}

// Software prefetch (write intent: every line is read and then written) of mixed block m's
// populations: the hardware prefetchers do not follow the mixed pass (blocks far apart, lanes
// at the other end of a row).
template <class Real>
[[gnu::noinline]] void prefetch_mixed_block(const KernelData<Real>& d, std::size_t m) {
  const Real* f = d.f;
  const std::size_t c0 = std::size_t(d.mixed_blocks[m]) * kLanes;
  const std::uint32_t* ba = d.block_addr + c0 / kLanes * 18;
  const std::uint32_t* ma = d.mixed_addr + m * 18 * kLanes;
  __builtin_prefetch(f + c0, 1);
  for (int q = 1; q < kQ; ++q) {
    if (const std::uint32_t base = ba[q - 1]; base != kGatherBlock) {
      __builtin_prefetch(f + base, 1);
      __builtin_prefetch(f + base + (kLanes - 1), 1);
    } else {
      for (int l = 0; l < kLanes; ++l) __builtin_prefetch(f + ma[(q - 1) * kLanes + l], 1);
    }
  }
}

// Prefetch distance of the plain passes: 128 bytes (two blocks of doubles) ahead in each of
// the 19 population streams: the hardware prefetchers alone leave the kernel waiting on memory
// (docs/lbm.md "Software prefetch"); a longer distance gains nothing.
template <class Real>
inline constexpr std::size_t kPrefetchAhead = 128 / sizeof(Real);
// The mixed pass prefetches this many mixed blocks ahead.
inline constexpr std::size_t kPrefetchMixed = 2;

// Which blocks a pass of the kernel visits and how it streams them.
enum class Pass {
  Even,     // blocks [begin, end): own slots only
  OddPlain, // blocks [begin, end), all 18 directions consecutive: plain vector loads/stores
  OddMixed  // blocks mixed_blocks[begin..end): per direction plain or gather/scatter
};

template <class Real, class Op, Viscosity kVisc, ForceMode kFM, bool kEps, Pass kPass>
void stream_collide_pass(const KernelData<Real>& d, std::size_t begin, std::size_t end) {
  constexpr bool kPowerLaw = kVisc != Viscosity::Newtonian;
  constexpr bool kForce = kFM != ForceMode::None;
  constexpr bool kPi = kPowerLaw || Op::kNeedsPi;
  constexpr bool kOdd = kPass != Pass::Even;
  constexpr bool fast = kPass == Pass::OddPlain;
  const std::size_t np = d.np;
  Real* __restrict f = d.f;
  LaneBlock<Real> b;
  for (std::size_t k = begin; k < end; ++k) {
    const std::size_t c0 = (kPass == Pass::OddMixed ? std::size_t(d.mixed_blocks[k]) : k) * kLanes;
    [[maybe_unused]] const std::uint32_t* ba = d.block_addr + c0 / kLanes * 18;
    if constexpr (kPass == Pass::OddMixed)
      if (k + kPrefetchMixed < end) prefetch_mixed_block(d, k + kPrefetchMixed);
    // Load (stream on odd steps).
    if constexpr (!kOdd) {
      static_for<0, kQ>([&](auto Q) {
        __builtin_prefetch(f + Q * np + c0 + kPrefetchAhead<Real>, 1);
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) b.f[Q][l] = f[Q * np + c0 + l];
      });
    } else if constexpr (fast) {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) b.f[0][l] = f[c0 + l];
      __builtin_prefetch(f + c0 + kPrefetchAhead<Real>, 1);
      static_for<1, kQ>([&](auto Q) {
        const Real* src = f + ba[Q - 1];
        __builtin_prefetch(src + kPrefetchAhead<Real>, 1);
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) b.f[Q][l] = src[l];
      });
    } else {
      load_mixed_block(d, k, c0, b);
    }
    // Moments, force, velocity u = (sum f c + F/2) / rho.
    Real rho_[kLanes], jx_[kLanes], jy_[kLanes], jz_[kLanes];
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) { rho_[l] = b.f[0][l]; jx_[l] = jy_[l] = jz_[l] = Real(0); }
    static_for<1, kQ>([&](auto Q) {
      constexpr int q = Q;
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        rho_[l] += b.f[q][l];
        if constexpr (kC[q][0] != 0) jx_[l] += Real(kC[q][0]) * b.f[q][l];
        if constexpr (kC[q][1] != 0) jy_[l] += Real(kC[q][1]) * b.f[q][l];
        if constexpr (kC[q][2] != 0) jz_[l] += Real(kC[q][2]) * b.f[q][l];
      }
    });
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const Real rho = rho_[l], jx = jx_[l], jy = jy_[l], jz = jz_[l];
      Real fx = 0, fy = 0, fz = 0, gx = 0, gy = 0, gz = 0, k = 0;
      if constexpr (kForce) {
        fx = Real(d.fconst[0]); fy = Real(d.fconst[1]); fz = Real(d.fconst[2]);
        if constexpr (kFM == ForceMode::Field) {
          gx = Real(d.force[c0 + l]);
          gy = Real(d.force[np + c0 + l]);
          gz = Real(d.force[2 * np + c0 + l]);
          k = Real(d.friction[c0 + l]);
          fx += gx; fy += gy; fz += gz;
        }
      }
      // u = (j + (F' - K u) / 2) / rho solved for u (docs/lbm.md "Forcing"): the friction is
      // implicit in the velocity of the equilibrium and of the forcing term, stable for any K.
      const Real ir = Real(1) / (rho + Real(0.5) * k);
      b.rho[l] = rho;
      b.ux[l] = (jx + Real(0.5) * fx) * ir;
      b.uy[l] = (jy + Real(0.5) * fy) * ir;
      b.uz[l] = (jz + Real(0.5) * fz) * ir;
      if constexpr (kFM == ForceMode::Field) {
        fx -= k * b.ux[l]; fy -= k * b.uy[l]; fz -= k * b.uz[l];
        d.force[c0 + l] = double(gx - k * b.ux[l]);
        d.force[np + c0 + l] = double(gy - k * b.uy[l]);
        d.force[2 * np + c0 + l] = double(gz - k * b.uz[l]);
      }
      b.fx[l] = fx; b.fy[l] = fy; b.fz[l] = fz;
      b.ieps[l] = kEps ? Real(1.0 / d.eps[c0 + l]) : Real(1);
    }
    static_for<0, kQ>([&](auto Q) {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l)
        b.feq[Q][l] = equilibrium<Real>(Q, b.rho[l], b.ux[l], b.uy[l], b.uz[l], b.ieps[l]);
    });
    if constexpr (kPi) {
      static_for<0, 6>([&](auto M) {
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) b.pi[M][l] = Real(0);
      });
      static_for<1, kQ>([&](auto Q) {
        constexpr int q = Q;
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) {
          const Real ne = b.f[q][l] - b.feq[q][l];
          static_for<0, 6>([&](auto M) {
            constexpr int cc = kC[q][kPiA[M]] * kC[q][kPiB[M]];
            if constexpr (cc != 0) b.pi[M][l] += Real(cc) * ne;
          });
        }
      });
    }
    // Relaxation rate: constant, or the power-law tau from the implicit shear-rate relation
    // (lbm/power_law.hpp) with Pi1 = Pi^neq + (uF + Fu) / (2 eps) (Guo correction).
    if constexpr (kPowerLaw) {
      const PowerLaw pl = *d.pl;  // local copy: loop-invariant parameters in registers
      double A[kLanes], x[kLanes], tau[kLanes], R[kLanes];
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        double p[6];
        static_for<0, 6>([&](auto M) { p[M] = b.pi[M][l]; });
        if constexpr (kForce) {
          const double u[3] = {b.ux[l], b.uy[l], b.uz[l]}, F[3] = {b.fx[l], b.fy[l], b.fz[l]};
          static_for<0, 6>([&](auto M) {
            p[M] += 0.5 * b.ieps[l] * (u[kPiA[M]] * F[kPiB[M]] + F[kPiA[M]] * u[kPiB[M]]);
          });
        }
        // Deviatoric part only: the strain rate of the (incompressible) fluid is trace-free;
        // the trace of Pi1 is acoustic/compressibility noise, strongest at inlets and edges,
        // and would lower the viscosity there spuriously.
        const double tr3 = (p[0] + p[1] + p[2]) * (1.0 / 3.0);
        const double d0 = p[0] - tr3, d1 = p[1] - tr3, d2 = p[2] - tr3;
        const double P2 = d0 * d0 + d1 * d1 + d2 * d2 + 2.0 * (p[3] * p[3] + p[4] * p[4] + p[5] * p[5]);
        // A = 3 |dev Pi1| / (sqrt 2 rho); the kernels are built with -fno-math-errno, so the
        // sqrt vectorizes.
        const double a = 2.1213203435596424 * std::sqrt(P2) / double(b.rho[l]);
        A[l] = a;
        if constexpr (kVisc == Viscosity::PowerLawQR) R[l] = qr_invariant(d0, d1, d2, p[3], p[4], p[5], double(b.rho[l]));
        x[l] = double(d.gamma[c0 + l]);
        tau[l] = pl.warm_tau(a, x[l]);
      }
      // Not converged in some lane: the block repeats the solve from the root bracket
      // (vectorized), then the bracketed scalar solve takes any lane still not converged.
      int unconverged = 0;
#pragma omp simd reduction(+ : unconverged)
      for (int l = 0; l < kLanes; ++l) unconverged += !(tau[l] > 0);
      if (unconverged) {
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) {
          double xn;
          const double t = pl.bracketed_tau(A[l], double(d.gamma[c0 + l]), xn);
          const bool redo = !(tau[l] > 0);
          tau[l] = redo ? t : tau[l];
          x[l] = redo ? xn : x[l];
        }
        for (int l = 0; l < kLanes; ++l)
          if (!(tau[l] > 0)) {
            const double g = pl.shear_rate(A[l], std::exp(double(d.gamma[c0 + l])), tau[l]);
            x[l] = std::log(g);
          }
      }
      if constexpr (kVisc == Viscosity::PowerLawSmagorinsky) {
        const double c2 = d.smagorinsky_c2;
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) tau[l] = smagorinsky_tau(tau[l], A[l], c2);
      }
      if constexpr (kVisc == Viscosity::PowerLawQR) {
        const double c = d.qr_c;
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) tau[l] = qr_tau(tau[l], R[l], c);
      }
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        d.gamma[c0 + l] = Real(x[l]);
        b.omega[l] = Real(1.0 / tau[l]);
        // omega- = 1 / (1/2 + Lambda / (tau - 1/2)) with one division.
        b.omega_minus[l] = Real((tau[l] - 0.5) / (0.5 * (tau[l] - 0.5) + d.magic));
      }
      if constexpr (Op::kNeedsPi) {
        const Real ob = Real(d.omega_bulk);
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) b.omega_bulk[l] = ob > Real(0) ? ob : b.omega[l];
      }
    } else {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) {
        b.omega[l] = Real(d.omega);
        b.omega_minus[l] = Real(d.omega_minus);
        b.omega_bulk[l] = Real(d.omega_bulk > 0 ? d.omega_bulk : d.omega);
      }
    }
    Op::template collide<Real, kForce>(b);
    // Store (stream on odd steps).
    if constexpr (!kOdd) {
      static_for<0, kQ>([&](auto Q) {
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) f[opposite(Q) * np + c0 + l] = b.f[Q][l];
      });
    } else if constexpr (fast) {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) f[c0 + l] = b.f[0][l];
      static_for<1, kQ>([&](auto Q) {
        Real* dst = f + ba[opposite(Q) - 1];
#pragma omp simd
        for (int l = 0; l < kLanes; ++l) dst[l] = b.f[Q][l];
      });
    } else {
      store_mixed_block(d, k, c0, b);
    }
  }
}

// One step over the cells [begin, end) (multiples of kLanes). The odd step streams the plain
// blocks first, in order, and the mixed blocks after them. Cells are independent within a
// step (each reads and writes only its own 19 slots), so the order does not change the
// result. Why: interleaved, the mixed blocks (2 of 16 per row of the 128^3 box) slow the plain
// stream of the whole odd step, for a cause that is neither their gathers nor the per-block
// branch (docs/lbm.md "Odd step: plain blocks first, mixed blocks after").
template <class Real, class Op, Viscosity kVisc, ForceMode kFM, bool kEps, bool kOdd>
void stream_collide(const KernelData<Real>& d, std::size_t begin, std::size_t end) {
  const std::size_t b0 = begin / kLanes, b1 = end / kLanes;
  if constexpr (!kOdd) {
    stream_collide_pass<Real, Op, kVisc, kFM, kEps, Pass::Even>(d, b0, b1);
  } else {
    const std::uint32_t* mb = d.mixed_blocks;
    const std::size_t m0 = std::lower_bound(mb, mb + d.n_mixed, b0) - mb;
    const std::size_t m1 = std::lower_bound(mb, mb + d.n_mixed, b1) - mb;
    std::size_t k = b0;
    for (std::size_t m = m0; m < m1; ++m) {
      stream_collide_pass<Real, Op, kVisc, kFM, kEps, Pass::OddPlain>(d, k, mb[m]);
      k = std::size_t(mb[m]) + 1;
    }
    stream_collide_pass<Real, Op, kVisc, kFM, kEps, Pass::OddPlain>(d, k, b1);
    stream_collide_pass<Real, Op, kVisc, kFM, kEps, Pass::OddMixed>(d, m0, m1);
  }
}

// Instance tables, one translation unit per operator (kernel_bgk.cpp, ...).
template <class Real, class Op>
KernelFn<Real> select_kernel(Viscosity visc, ForceMode fm, bool eps, bool odd);

}  // namespace proppant::lbm
