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
#include "lbm/fluid_graph.hpp"
#include "lbm/relaxation_rate.hpp"

namespace proppant::lbm {

enum class ForceMode { None, Constant, Field };

// The kernel's inputs, by role.
// The populations and their addressing (lbm/fluid_graph.hpp): 19 * np populations, SoA by
// direction; per block of kLanes cells its 18 odd-step base addresses, and the mixed blocks'
// list and their per-cell addresses.
template <class Real>
struct PopulationArrays {
  Real* f = nullptr;
  std::size_t np = 0;
  const std::uint32_t* block_addr = nullptr;    // FluidGraph::block_addr (odd-step fast path)
  const std::uint32_t* mixed_blocks = nullptr;  // FluidGraph::mixed_blocks
  const std::uint32_t* mixed_addr = nullptr;    // FluidGraph::mixed_addr
  std::size_t n_mixed = 0;
};

// The arrays of graph g, for the populations f (19 * g.n_pad).
template <class Real>
PopulationArrays<Real> population_arrays(Real* f, const FluidGraph& g) {
  return {f, g.n_pad, g.block_addr.data(), g.mixed_blocks.data(), g.mixed_addr.data(), g.mixed_blocks.size()};
}

// Fields per cell (np each), null when the variant does not read them.
template <class Real>
struct CellFields {
  const double* eps = nullptr;  // fluid fraction (kEps)
  // ForceMode::Field: force = 3 * np, SoA fx | fy | fz, the explicit part F' of the force
  // density; friction = np, the coefficient K of a linear friction -K u taken implicitly
  // (docs/lbm.md "Forcing"). The kernel writes the total force it applied, F' - K u, back
  // into force.
  double* force = nullptr;
  const double* friction = nullptr;
  Real* gamma = nullptr;  // ln of the last shear rate (PowerLawRate's warm start)
};

template <class Real>
struct KernelData {
  PopulationArrays<Real> pop;
  CellFields<Real> cell;
  RelaxationParams rate;              // lbm/relaxation_rate.hpp
  double fconst[3] = {0, 0, 0};       // constant force density (ForceMode::Constant and Field)
};

template <class Real>
using KernelFn = void (*)(const KernelData<Real>&, std::size_t, std::size_t);

// Odd-step load, store and prefetch of mixed block m (a direction whose 8 addresses are not
// consecutive: x wrap of a periodic box, row ends next to walls): per direction a plain vector
// access or a gather/scatter through the block's own copy of its addresses (mixed_addr, read in
// list order instead of 18 scattered rows of addr). Out of line so that the common
// all-consecutive path stays small.
template <class Real>
[[gnu::noinline]] void load_mixed_block(const PopulationArrays<Real>& d, std::size_t m, std::size_t c0, LaneBlock<Real>& b) {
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
[[gnu::noinline]] void store_mixed_block(const PopulationArrays<Real>& d, std::size_t m, std::size_t c0, const LaneBlock<Real>& b) {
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
[[gnu::noinline]] void prefetch_mixed_block(const PopulationArrays<Real>& d, std::size_t m) {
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

// The stages of one block of kLanes cells (docs/lbm.md "Kernel"), in the order the pass runs
// them: load (stream on odd steps), moments and velocity, equilibria, Pi^neq, relaxation rate
// (the Rate policy, lbm/relaxation_rate.hpp), collision (the operator, lbm/collision.hpp),
// store (stream on odd steps). Each is always inlined into the pass, whose loop over blocks is
// one flat function per instance. Their direction loops' lambdas are marked always_inline: a
// stage is shared by many instances, so its lambdas are not called once each, and GCC's inliner
// would otherwise leave them out of line, a call per direction that stops the lane loops
// vectorizing.

// Block k's populations into b: own slots (even step), or streamed from the neighbours' slots.
template <class Real, Pass kPass>
[[gnu::always_inline]] inline void load_block(const PopulationArrays<Real>& d, std::size_t k, std::size_t c0,
                                              LaneBlock<Real>& b) {
  const std::size_t np = d.np;
  const Real* __restrict f = d.f;
  if constexpr (kPass == Pass::Even) {
    static_for<0, kQ>([&](auto Q) __attribute__((always_inline)) {
      __builtin_prefetch(f + Q * np + c0 + kPrefetchAhead<Real>, 1);
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) b.f[Q][l] = f[Q * np + c0 + l];
    });
  } else if constexpr (kPass == Pass::OddPlain) {
    const std::uint32_t* ba = d.block_addr + c0 / kLanes * 18;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) b.f[0][l] = f[c0 + l];
    __builtin_prefetch(f + c0 + kPrefetchAhead<Real>, 1);
    static_for<1, kQ>([&](auto Q) __attribute__((always_inline)) {
      const Real* src = f + ba[Q - 1];
      __builtin_prefetch(src + kPrefetchAhead<Real>, 1);
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) b.f[Q][l] = src[l];
    });
  } else {
    load_mixed_block(d, k, c0, b);
  }
}

// b's post-collision populations to block k's slots: the own slot opposite(q) (even step), or
// the neighbours' (odd step).
template <class Real, Pass kPass>
[[gnu::always_inline]] inline void store_block(const PopulationArrays<Real>& d, std::size_t k, std::size_t c0,
                                               const LaneBlock<Real>& b) {
  const std::size_t np = d.np;
  Real* __restrict f = d.f;
  if constexpr (kPass == Pass::Even) {
    static_for<0, kQ>([&](auto Q) __attribute__((always_inline)) {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) f[opposite(Q) * np + c0 + l] = b.f[Q][l];
    });
  } else if constexpr (kPass == Pass::OddPlain) {
    const std::uint32_t* ba = d.block_addr + c0 / kLanes * 18;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) f[c0 + l] = b.f[0][l];
    static_for<1, kQ>([&](auto Q) __attribute__((always_inline)) {
      Real* dst = f + ba[opposite(Q) - 1];
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) dst[l] = b.f[Q][l];
    });
  } else {
    store_mixed_block(d, k, c0, b);
  }
}

// Moments, force, velocity u = (sum f c + F/2) / rho, and 1/eps (docs/physics.md 2.2, 2.4).
template <class Real, ForceMode kFM, bool kEps>
[[gnu::always_inline]] inline void moments(const KernelData<Real>& d, std::size_t c0, LaneBlock<Real>& b) {
  constexpr bool kForce = kFM != ForceMode::None;
  const std::size_t np = d.pop.np;
  Real rho_[kLanes], jx_[kLanes], jy_[kLanes], jz_[kLanes];
#pragma omp simd
  for (int l = 0; l < kLanes; ++l) { rho_[l] = b.f[0][l]; jx_[l] = jy_[l] = jz_[l] = Real(0); }
  static_for<1, kQ>([&](auto Q) __attribute__((always_inline)) {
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
        gx = Real(d.cell.force[c0 + l]);
        gy = Real(d.cell.force[np + c0 + l]);
        gz = Real(d.cell.force[2 * np + c0 + l]);
        k = Real(d.cell.friction[c0 + l]);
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
      d.cell.force[c0 + l] = double(gx - k * b.ux[l]);
      d.cell.force[np + c0 + l] = double(gy - k * b.uy[l]);
      d.cell.force[2 * np + c0 + l] = double(gz - k * b.uz[l]);
    }
    b.fx[l] = fx; b.fy[l] = fy; b.fz[l] = fz;
    b.ieps[l] = kEps ? Real(1.0 / d.cell.eps[c0 + l]) : Real(1);
  }
}

// f^eq of every direction (docs/physics.md 2.2).
template <class Real>
[[gnu::always_inline]] inline void equilibria(LaneBlock<Real>& b) {
  static_for<0, kQ>([&](auto Q) __attribute__((always_inline)) {
#pragma omp simd
    for (int l = 0; l < kLanes; ++l)
      b.feq[Q][l] = equilibrium<Real>(Q, b.rho[l], b.ux[l], b.uy[l], b.uz[l], b.ieps[l]);
  });
}

// Pi^neq = sum_q (f_q - feq_q) c_qa c_qb.
template <class Real>
[[gnu::always_inline]] inline void noneq_second_moment(LaneBlock<Real>& b) {
  static_for<0, 6>([&](auto M) __attribute__((always_inline)) {
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) b.pi[M][l] = Real(0);
  });
  static_for<1, kQ>([&](auto Q) __attribute__((always_inline)) {
    constexpr int q = Q;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      const Real ne = b.f[q][l] - b.feq[q][l];
      static_for<0, 6>([&](auto M) __attribute__((always_inline)) {
        constexpr int cc = kC[q][kPiA[M]] * kC[q][kPiB[M]];
        if constexpr (cc != 0) b.pi[M][l] += Real(cc) * ne;
      });
    }
  });
}

// The fused stream-collide over one pass's blocks, composed of the operator Op and the
// relaxation rate policy Rate.
template <class Real, class Op, class Rate, ForceMode kFM, bool kEps, Pass kPass>
void stream_collide_pass(const KernelData<Real>& d, std::size_t begin, std::size_t end) {
  constexpr bool kForce = kFM != ForceMode::None;
  LaneBlock<Real> b;
  for (std::size_t k = begin; k < end; ++k) {
    const std::size_t c0 = (kPass == Pass::OddMixed ? std::size_t(d.pop.mixed_blocks[k]) : k) * kLanes;
    if constexpr (kPass == Pass::OddMixed)
      if (k + kPrefetchMixed < end) prefetch_mixed_block(d.pop, k + kPrefetchMixed);
    load_block<Real, kPass>(d.pop, k, c0, b);
    moments<Real, kFM, kEps>(d, c0, b);
    equilibria(b);
    if constexpr (Rate::kNeedsPi || Op::kNeedsPi) noneq_second_moment(b);
    Rate::template relax<Real, kForce, Op::kNeedsPi>(d.rate, d.cell.gamma, c0, b);
    Op::template collide<Real, kForce>(b);
    store_block<Real, kPass>(d.pop, k, c0, b);
  }
}

// One step over the cells [begin, end) (multiples of kLanes). The odd step streams the plain
// blocks first, in order, and the mixed blocks after them. Cells are independent within a
// step (each reads and writes only its own 19 slots), so the order does not change the
// result. Why: interleaved, the mixed blocks (2 of 16 per row of the 128^3 box) slow the plain
// stream of the whole odd step, for a cause that is neither their gathers nor the per-block
// branch (docs/lbm.md "Odd step: plain blocks first, mixed blocks after").
template <class Real, class Op, class Rate, ForceMode kFM, bool kEps, bool kOdd>
void stream_collide(const KernelData<Real>& d, std::size_t begin, std::size_t end) {
  const std::size_t b0 = begin / kLanes, b1 = end / kLanes;
  if constexpr (!kOdd) {
    stream_collide_pass<Real, Op, Rate, kFM, kEps, Pass::Even>(d, b0, b1);
  } else {
    const std::uint32_t* mb = d.pop.mixed_blocks;
    const std::size_t m0 = std::lower_bound(mb, mb + d.pop.n_mixed, b0) - mb;
    const std::size_t m1 = std::lower_bound(mb, mb + d.pop.n_mixed, b1) - mb;
    std::size_t k = b0;
    for (std::size_t m = m0; m < m1; ++m) {
      stream_collide_pass<Real, Op, Rate, kFM, kEps, Pass::OddPlain>(d, k, mb[m]);
      k = std::size_t(mb[m]) + 1;
    }
    stream_collide_pass<Real, Op, Rate, kFM, kEps, Pass::OddPlain>(d, k, b1);
    stream_collide_pass<Real, Op, Rate, kFM, kEps, Pass::OddMixed>(d, m0, m1);
  }
}

// Instance tables, one translation unit per operator (kernel_bgk.cpp, ...).
template <class Real, class Op>
KernelFn<Real> select_kernel(Viscosity visc, ForceMode fm, bool eps, bool odd);

}  // namespace proppant::lbm
