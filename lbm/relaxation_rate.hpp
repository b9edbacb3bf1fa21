#pragma once
// The relaxation rate of the collision, a policy the stream-collide kernel is composed with
// (lbm/stream_collide.hpp): it fills a block's omega (= 1/tau), the TRT omega- and the trace rate
// omega_bulk (lbm/collision.hpp) before the collision operator reads them.
//   ConstantRate              a Newtonian fluid: one tau for every cell (docs/physics.md 2.3)
//   PowerLawRate<Closure>     tau per cell from the power law's implicit shear-rate relation
//                             (docs/physics.md 2.5, lbm/power_law.hpp), then the eddy viscosity of
//                             a closure on top: NoClosure, SmagorinskyClosure (docs/physics.md 2.6,
//                             lbm/smagorinsky.hpp) or QRClosure (docs/lbm-qr-closure.md,
//                             lbm/qr_closure.hpp).
// A rheology is one policy type plus one row of the table at the end (RateTable), which names it
// by a Viscosity value for the instance table (lbm/kernel_select.hpp) and the solver's selection.
#include <cmath>
#include <cstddef>
#include <tuple>
#include <type_traits>

#include "lbm/collision.hpp"
#include "lbm/power_law.hpp"
#include "lbm/qr_closure.hpp"
#include "lbm/smagorinsky.hpp"
#include "lbm/strain_rate.hpp"

namespace proppant::lbm {

// What the rates are made from, set once per run by the solver.
struct RelaxationParams {
  double omega = 1, omega_minus = 1;  // ConstantRate's rates
  double omega_bulk = 0;              // trace relaxation rate of the regularized operators; 0 = omega
  double magic = 3.0 / 16;            // TRT Lambda: omega- from a per-cell tau
  const PowerLaw* power_law = nullptr;  // PowerLawRate
  double smagorinsky_c2 = 0;          // C_s^2 (SmagorinskyClosure)
  double qr_c = 0;                    // C of the QR closure (QRClosure)
};

// Newtonian: the rates of the configuration, no per-cell work (the kernel then computes Pi^neq
// only if the operator needs it).
struct ConstantRate {
  static constexpr bool kNeedsPi = false;
  template <class Op>
  static constexpr bool kBuiltFor = true;  // the operators this rate has kernel instances with
  // kBulk: the operator reads omega_bulk (written here in any case).
  template <class Real, bool kForce, bool kBulk>
  [[gnu::always_inline]] static void relax(const RelaxationParams& r, Real*, std::size_t, LaneBlock<Real>& b) {
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      b.omega[l] = Real(r.omega);
      b.omega_minus[l] = Real(r.omega_minus);
      b.omega_bulk[l] = Real(r.omega_bulk > 0 ? r.omega_bulk : r.omega);
    }
  }
};

// Closures: an eddy viscosity on top of the molecular tau_0, from a per-cell invariant of the
// strain (input, from A and D = dev Pi1 of lbm/strain_rate.hpp) and tau_0 (total_tau), explicit
// per cell. input takes scalars: a struct passed to it from the kernel's `omp simd` lane loop
// would be kept in memory per lane, and the loop would no longer vectorize.
struct NoClosure {
  static constexpr bool kActive = false;
  template <class Op>
  static constexpr bool kBuiltFor = true;
  explicit NoClosure(const RelaxationParams&) {}
  [[gnu::always_inline]] double input(double, double, double, double, double, double, double, double) const {
    return 0;
  }
  [[gnu::always_inline]] double total_tau(double tau0, double) const { return tau0; }
};

// tau = (tau_0 + sqrt(tau_0^2 + 12 C_s^2 A)) / 2 (docs/physics.md 2.6).
struct SmagorinskyClosure {
  static constexpr bool kActive = true;
  template <class Op>
  static constexpr bool kBuiltFor = true;
  double c2;
  explicit SmagorinskyClosure(const RelaxationParams& r) : c2(r.smagorinsky_c2) {}
  [[gnu::always_inline]] double input(double A, double, double, double, double, double, double, double) const {
    return A;
  }
  [[gnu::always_inline]] double total_tau(double tau0, double A) const { return smagorinsky_tau(tau0, A, c2); }
};

// tau = (tau_0 + sqrt(tau_0^2 + 12 C max(R, 0))) / 2, R = 3 det D / (rho D:D)
// (docs/lbm-qr-closure.md).
struct QRClosure {
  static constexpr bool kActive = true;
  // Compiled for the central-moment operator only (docs/lbm-qr-closure.md); the solver refuses
  // it with any other.
  template <class Op>
  static constexpr bool kBuiltFor = requires { requires Op::kQRClosure; };
  double c;
  explicit QRClosure(const RelaxationParams& r) : c(r.qr_c) {}
  [[gnu::always_inline]] double input(double, double d0, double d1, double d2, double xy, double xz, double yz,
                                      double rho) const {
    return qr_invariant(d0, d1, d2, xy, xz, yz, rho);
  }
  [[gnu::always_inline]] double total_tau(double tau0, double R) const { return qr_tau(tau0, R, c); }
};

// The power law: per cell, A = gamma tau from Pi1 (lbm/strain_rate.hpp), tau from the implicit
// relation gamma tau(gamma) = A solved from the cell's last ln gamma (warm, in log_gamma[c0 + l],
// updated here), then the closure's total tau.
template <class Closure>
struct PowerLawRate {
  static constexpr bool kNeedsPi = true;
  template <class Op>
  static constexpr bool kBuiltFor = Closure::template kBuiltFor<Op>;
  template <class Real, bool kForce, bool kBulk>
  [[gnu::always_inline]] static void relax(const RelaxationParams& r, Real* log_gamma, std::size_t c0,
                                           LaneBlock<Real>& b) {
    const PowerLaw pl = *r.power_law;  // local copy: loop-invariant parameters in registers
    const Closure closure(r);
    double A[kLanes], x[kLanes], tau[kLanes], X[kLanes];
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      // By value: a local array whose address is taken in an `omp simd` loop becomes a per-lane
      // array in memory, and the loop no longer vectorizes.
      const StrainInvariant s =
          strain_invariant<kForce>({b.pi[0][l], b.pi[1][l], b.pi[2][l], b.pi[3][l], b.pi[4][l], b.pi[5][l]},
                                   double(b.rho[l]), {b.ux[l], b.uy[l], b.uz[l]}, {b.fx[l], b.fy[l], b.fz[l]},
                                   b.ieps[l]);
      A[l] = s.A;
      if constexpr (Closure::kActive)
        X[l] = closure.input(s.A, s.dev[0], s.dev[1], s.dev[2], s.dev[3], s.dev[4], s.dev[5], double(b.rho[l]));
      x[l] = double(log_gamma[c0 + l]);
      tau[l] = pl.warm_tau(s.A, x[l]);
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
        const double t = pl.bracketed_tau(A[l], double(log_gamma[c0 + l]), xn);
        const bool redo = !(tau[l] > 0);
        tau[l] = redo ? t : tau[l];
        x[l] = redo ? xn : x[l];
      }
      for (int l = 0; l < kLanes; ++l)
        if (!(tau[l] > 0)) {
          const double g = pl.shear_rate(A[l], std::exp(double(log_gamma[c0 + l])), tau[l]);
          x[l] = std::log(g);
        }
    }
    if constexpr (Closure::kActive) {
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) tau[l] = closure.total_tau(tau[l], X[l]);
    }
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      log_gamma[c0 + l] = Real(x[l]);
      b.omega[l] = Real(1.0 / tau[l]);
      // omega- = 1 / (1/2 + Lambda / (tau - 1/2)) with one division.
      b.omega_minus[l] = Real((tau[l] - 0.5) / (0.5 * (tau[l] - 0.5) + r.magic));
    }
    if constexpr (kBulk) {
      const Real ob = Real(r.omega_bulk);
#pragma omp simd
      for (int l = 0; l < kLanes; ++l) b.omega_bulk[l] = ob > Real(0) ? ob : b.omega[l];
    }
  }
};

// The rheologies by name, one row each: the Viscosity value the solver selects and the instance
// table (lbm/kernel_select.hpp, lbm/kernels_sanitizer.txt) lists, and the policy it stands for.
// A Newtonian fluid with a closure runs as a power law clamped to its one viscosity, so it needs
// no row of its own.
enum class Viscosity { Newtonian, PowerLaw, PowerLawSmagorinsky, PowerLawQR };

template <Viscosity kName, class Rate>
struct RateRow {
  static constexpr Viscosity kViscosity = kName;
  using type = Rate;
};

using RateTable = std::tuple<RateRow<Viscosity::Newtonian, ConstantRate>,
                             RateRow<Viscosity::PowerLaw, PowerLawRate<NoClosure>>,
                             RateRow<Viscosity::PowerLawSmagorinsky, PowerLawRate<SmagorinskyClosure>>,
                             RateRow<Viscosity::PowerLawQR, PowerLawRate<QRClosure>>>;

template <Viscosity kVisc, std::size_t I = 0>
constexpr auto rate_row() {
  using Row = std::tuple_element_t<I, RateTable>;
  if constexpr (Row::kViscosity == kVisc) return std::type_identity<typename Row::type>{};
  else return rate_row<kVisc, I + 1>();
}

// The policy named kVisc.
template <Viscosity kVisc>
using RatePolicy = typename decltype(rate_row<kVisc>())::type;

}  // namespace proppant::lbm
