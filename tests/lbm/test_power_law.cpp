// Power-law relaxation: the implicit shear-rate relation gamma tau(gamma) = A (lbm/power_law.hpp).
#include <doctest/doctest.h>

#include <cmath>

#include "lbm/power_law.hpp"
#include "verify/lbm/slot_flow.hpp"

using namespace proppant::lbm;

namespace {
// Reference root by bisection in log space on the clamped relation.
double bisect(const PowerLaw& pl, double A) {
  double lo = -80, hi = 80;
  for (int i = 0; i < 300; ++i) {
    const double m = 0.5 * (lo + hi), g = std::exp(m);
    (g * (0.5 + 3 * pl.viscosity(g)) < A ? lo : hi) = m;
  }
  return std::exp(0.5 * (lo + hi));
}
}  // namespace

TEST_CASE("power law: Newton shear rate solves gamma * tau(gamma) = A on every branch") {
  for (double n : {0.5, 0.727, 1.4}) {
    const PowerLaw pl({0.01, n, 2e-3, 0.3});
    for (double A = 1e-9; A < 1e3; A *= 3.7) {
      double tau = 0;
      const double g = pl.shear_rate(A, 0.0, tau);
      CHECK(g == doctest::Approx(bisect(pl, A)).epsilon(1e-10));
      CHECK(tau == doctest::Approx(0.5 + 3 * pl.viscosity(g)).epsilon(1e-9));
      CHECK(tau >= 0.5 + 3 * 2e-3 - 1e-12);
      CHECK(tau <= 0.5 + 3 * 0.3 + 1e-12);
      // A warm start (also a bad one) reaches the same root.
      double tau2 = 0;
      CHECK(pl.shear_rate(A, 3.0 * g, tau2) == doctest::Approx(g).epsilon(1e-10));
      CHECK(pl.shear_rate(A, 1e-3 * g, tau2) == doctest::Approx(g).epsilon(1e-10));
    }
  }
}

TEST_CASE("power law: kernel Halley solve from a warm start matches the bracketed Newton") {
  for (double n : {0.5, 0.727, 1.4}) {
    const PowerLaw pl({0.01, n, 2e-3, 0.3});
    int accepted = 0, rejected = 0;
    for (double A = 1e-9; A < 1e3; A *= 3.7) {
      double tref = 0;
      const double g = pl.shear_rate(A, 0.0, tref);
      const bool clamped = pl.clamped_tau(A) > 0;
      // Warm starts a flow step away (|ln gamma change| <= 0.03): accepted, converged.
      for (double shift : {0.0, 1e-3, -0.01, 0.03}) {
        double x = std::log(g) + shift;
        const double tau = pl.warm_tau(A, x);
        REQUIRE(tau > 0);
        CHECK(tau == doctest::Approx(tref).epsilon(1e-9));
        if (!clamped) CHECK(x == doctest::Approx(std::log(g)).epsilon(1e-9).scale(1));
        ++accepted;
      }
      // Starts between warm and cold: whatever the solve accepts is converged (the second step's
      // exponentials come from a series that holds only for a small first step).
      for (double shift : {-1.0, -0.5, 0.2, 0.3, 0.5, 1.0}) {
        double x = std::log(g) + shift;
        const double tau = pl.warm_tau(A, x);
        if (tau > 0) CHECK(tau == doctest::Approx(tref).epsilon(1e-9));
      }
      // A cold start (a factor e^8 off) is refused by the two-step solve unless clamped; the
      // bracketed retry converges from any start.
      for (double shift : {-8.0, 8.0}) {
        double x = std::log(g) + shift;
        const double tau = pl.warm_tau(A, x);
        if (clamped) CHECK(tau == doctest::Approx(tref));
        else if (!(tau > 0)) ++rejected;
        double xb = 0;
        const double tb = pl.bracketed_tau(A, std::log(g) + shift, xb);
        REQUIRE(tb > 0);
        CHECK(tb == doctest::Approx(tref).epsilon(1e-9));
      }
    }
    CHECK(accepted > 0);
    CHECK(rejected > 0);
  }
}

TEST_CASE("power law: clamps select the Newtonian branches") {
  const PowerLaw pl({0.01, 0.727, 2e-3, 0.3});
  double tau = 0;
  pl.shear_rate(1e-12, 0, tau);
  CHECK(tau == doctest::Approx(0.5 + 3 * 0.3));
  pl.shear_rate(1e6, 0, tau);
  CHECK(tau == doctest::Approx(0.5 + 3 * 2e-3));
}

TEST_CASE("slot profile: the clamped Poiseuille with inactive clamps is the pure power law") {
  // u(wall) = 0 and the power law's centreline velocity.
  const PowerLawParams p{1.0, 0.727, 0.0, 1e30};
  const ClampedPoiseuille c(p, 2.0, 1.0);
  CHECK(std::abs(c(0.5)) < 1e-14);
  const double umax = 0.727 / 1.727 * std::pow(2.0, 1 / 0.727) * std::pow(0.5, 1 + 1 / 0.727);
  CHECK(c(0.0) == doctest::Approx(umax).epsilon(1e-12));
}
