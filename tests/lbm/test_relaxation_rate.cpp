// The relaxation rate policies of the kernel (lbm/relaxation_rate.hpp) and the strain-rate
// invariant they and the solver share (lbm/strain_rate.hpp).
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <type_traits>

#include "lbm/collision_central.hpp"
#include "lbm/relaxation_rate.hpp"
#include "lbm/strain_rate.hpp"

using namespace proppant::lbm;

static_assert(std::is_same_v<RatePolicy<Viscosity::Newtonian>, ConstantRate>);
static_assert(std::is_same_v<RatePolicy<Viscosity::PowerLaw>, PowerLawRate<NoClosure>>);
static_assert(std::is_same_v<RatePolicy<Viscosity::PowerLawSmagorinsky>, PowerLawRate<SmagorinskyClosure>>);
static_assert(std::is_same_v<RatePolicy<Viscosity::PowerLawQR>, PowerLawRate<QRClosure>>);
// The QR closure has kernel instances with the central-moment operator only.
static_assert(RatePolicy<Viscosity::PowerLawQR>::kBuiltFor<CentralMoment>);
static_assert(!RatePolicy<Viscosity::PowerLawQR>::kBuiltFor<BGK>);
static_assert(RatePolicy<Viscosity::PowerLawSmagorinsky>::kBuiltFor<TRT>);

TEST_CASE("strain invariant: A = 3 |dev Pi1| / (sqrt 2 rho), trace dropped, Guo correction added") {
  const double rho = 1.2, s = 2e-3;
  const std::array<double, 3> u{0.05, 0, 0}, F{0, 1e-4, 0};
  // Simple shear Pi_xy = s: |dev Pi| = sqrt(2) s, so A = 3 s / rho.
  const std::array<double, 6> shear{0, 0, 0, s, 0, 0};
  CHECK(strain_invariant<false>(shear, rho, u, F, 1.0).A == doctest::Approx(3 * s / rho).epsilon(1e-14));
  // An isotropic part (acoustic noise) leaves A and the trace-free part as they are.
  const std::array<double, 6> noisy{5e-3, 5e-3, 5e-3, s, 0, 0};
  const StrainInvariant n = strain_invariant<false>(noisy, rho, u, F, 1.0);
  CHECK(n.A == doctest::Approx(3 * s / rho).epsilon(1e-12));
  CHECK(std::abs(n.dev[0]) < 1e-18);
  CHECK(n.dev[3] == s);
  // Guo: Pi1_xy = Pi_xy + (u_x F_y + F_x u_y) / (2 eps).
  const double ieps = 1 / 0.8;
  const double pxy = s + 0.5 * ieps * u[0] * F[1];
  CHECK(strain_invariant<true>(shear, rho, u, F, ieps).A == doctest::Approx(3 * pxy / rho).epsilon(1e-14));
}

namespace {
// A block of lanes in simple shear of strength s_l = (l + 1) 1e-4, no force.
LaneBlock<double> sheared_block() {
  LaneBlock<double> b{};
  for (int l = 0; l < kLanes; ++l) {
    b.rho[l] = 1.0;
    b.ieps[l] = 1.0;
    for (int m = 0; m < 6; ++m) b.pi[m][l] = 0;
    b.pi[3][l] = (l + 1) * 1e-4;
  }
  return b;
}
}  // namespace

TEST_CASE("relaxation rate: the power law with a closure relaxes at the closure's total tau") {
  const PowerLaw pl(PowerLawParams{0.02, 0.7, 1e-4, 1.0});  // every lane on the power-law branch
  RelaxationParams r;
  r.power_law = &pl;
  r.magic = 3.0 / 16;
  r.smagorinsky_c2 = 0.01;
  r.omega_bulk = 1.0;
  double log_gamma[kLanes];
  for (double& x : log_gamma) x = -1e30;  // no warm start: every lane takes the retry
  LaneBlock<double> plain = sheared_block(), closed = sheared_block();
  PowerLawRate<NoClosure>::relax<double, false, true>(r, log_gamma, 0, plain);
  for (double& x : log_gamma) x = -1e30;
  PowerLawRate<SmagorinskyClosure>::relax<double, false, true>(r, log_gamma, 0, closed);
  for (int l = 0; l < kLanes; ++l) {
    const double A = 3 * (l + 1) * 1e-4;  // simple shear, rho = 1
    double tau0 = 0;
    pl.shear_rate(A, 0.0, tau0);
    CHECK(1 / plain.omega[l] == doctest::Approx(tau0).epsilon(1e-9));
    const double tau = smagorinsky_tau(tau0, A, r.smagorinsky_c2);
    CHECK(tau > tau0);
    CHECK(1 / closed.omega[l] == doctest::Approx(tau).epsilon(1e-9));
    CHECK(closed.omega_minus[l] == doctest::Approx(1 / (0.5 + r.magic / (tau - 0.5))).epsilon(1e-12));
    CHECK(closed.omega_bulk[l] == 1.0);
    // The warm start is the power law's own shear rate A / tau0.
    CHECK(std::exp(log_gamma[l]) == doctest::Approx(A / tau0).epsilon(1e-9));
  }
}

TEST_CASE("relaxation rate: the constant rate gives every lane the configured rates") {
  RelaxationParams r;
  r.omega = 1 / 0.6;
  r.omega_minus = 1.3;
  LaneBlock<double> b = sheared_block();
  ConstantRate::relax<double, false, true>(r, nullptr, 0, b);
  for (int l = 0; l < kLanes; ++l) {
    CHECK(b.omega[l] == r.omega);
    CHECK(b.omega_minus[l] == 1.3);
    CHECK(b.omega_bulk[l] == r.omega);  // omega_bulk = 0: the shear rate
  }
}
