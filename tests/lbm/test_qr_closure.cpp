// The QR eddy-viscosity closure (lbm/qr_closure.hpp) and its place in the solver.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "lbm/qr_closure.hpp"
#include "lbm/solver.hpp"

using namespace proppant::lbm;

TEST_CASE("qr closure: the invariant is zero in simple shear and in any unidirectional flow, positive in biaxial stretching") {
  // Simple shear (slot) and a duct's strain u_x(y, z): S has a zero eigenvalue, det S = 0.
  CHECK(qr_invariant(0, 0, 0, 2e-3, 0, 0, 1.0) == 0.0);
  CHECK(qr_invariant(0, 0, 0, 2e-3, -7e-4, 0, 1.0) == 0.0);
  // Pi1 = -2 rho c_s^2 tau S: stretching along y and z, compression along x (a jet meeting a
  // wall) has S = s diag(-2, 1, 1), det S = -2 s^3 < 0, so r = -det S > 0 and Pi1 ~ -S gives
  // det(dev Pi1) > 0. Its R is 3 det / (rho D:D) = 3 (2 p^3) / (6 p^2) = p for D = p diag(2, -1, -1).
  const double p = 1e-3;
  CHECK(qr_invariant(2 * p, -p, -p, 0, 0, 0, 1.0) == doctest::Approx(p).epsilon(1e-13));
  // The opposite sign (uniaxial stretching) gives R < 0: no eddy viscosity.
  CHECK(qr_invariant(-2 * p, p, p, 0, 0, 0, 1.0) < 0);
  // Invariant under a rotation of the axes: the same strain rotated 45 degrees about z.
  const double dxx = 0.5 * (2 * p - p), dxy = 0.5 * (2 * p + p);  // R(45) D R(45)^T, xy block
  CHECK(qr_invariant(dxx, dxx, -p, dxy, 0, 0, 1.0) == doctest::Approx(p).epsilon(1e-12));
  CHECK(qr_invariant(0, 0, 0, 0, 0, 0, 1.0) == 0.0);
}

TEST_CASE("qr closure: total tau solves tau = tau_0 + 3 C R / tau, and is tau_0 without the closure or where R <= 0") {
  for (double tau0 : {0.5009, 0.52, 1.3})
    for (double R : {0.0, 1e-6, 3e-3, 0.4}) {
      const double C = 0.1, t = qr_tau(tau0, R, C);
      CHECK(t == doctest::Approx(tau0 + 3 * C * R / t).epsilon(1e-14));
      CHECK(t >= tau0);
      CHECK(qr_tau(tau0, R, 0.0) == tau0);
      CHECK(qr_tau(tau0, -R, C) == tau0);
    }
}

TEST_CASE("qr closure: the solver refuses it with another operator, with the Smagorinsky closure and outside [0, 1]") {
  LabelGrid g({4, 4, 4}, 1.0, kFluid);
  g.periodic = {true, true, true};
  SolverConfig cfg;
  cfg.power_law = false;
  cfg.tau = 0.6;
  cfg.qr = 0.1;
  cfg.collision = Collision::RecursiveRegularized;
  CHECK_THROWS_AS(Solver<double>(g, cfg), std::invalid_argument);
  cfg.collision = Collision::CentralMoment;
  cfg.smagorinsky = 0.1;
  CHECK_THROWS_AS(Solver<double>(g, cfg), std::invalid_argument);
  cfg.smagorinsky = 0;
  cfg.qr = 1.5;
  CHECK_THROWS_AS(Solver<double>(g, cfg), std::invalid_argument);
  cfg.qr = 0.1;
  Solver<double> s(g, cfg);  // a Newtonian fluid under the closure runs the clamped power law
  s.run(10);
  CHECK(s.check().ok);
  CHECK(s.cell_state(0).tau == doctest::Approx(0.6).epsilon(1e-12));  // at rest: R = 0
}
