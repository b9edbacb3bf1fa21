// The Smagorinsky closure (lbm/smagorinsky.hpp) and its exact plate-flow profile (slot_flow.hpp).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "verify/lbm/slot_flow.hpp"
#include "lbm/smagorinsky.hpp"
#include "lbm/solver.hpp"

using namespace proppant::lbm;

TEST_CASE("smagorinsky: total tau solves tau = tau_0 + 3 C^2 A / tau and is tau_0 without the closure") {
  for (double tau0 : {0.5009, 0.52, 1.3})
    for (double A : {0.0, 1e-6, 3e-3, 0.4}) {
      const double c2 = 0.01, t = smagorinsky_tau(tau0, A, c2);
      CHECK(t == doctest::Approx(tau0 + 3 * c2 * A / t).epsilon(1e-14));
      CHECK(t >= tau0);
      CHECK(smagorinsky_tau(tau0, A, 0.0) == tau0);
    }
  // Eddy viscosity (tau - tau_0)/3 = C^2 gamma with gamma = A / tau.
  const double t = smagorinsky_tau(0.501, 0.02, 0.04);
  CHECK((t - 0.501) / 3 == doctest::Approx(0.04 * 0.02 / t).epsilon(1e-13));
}

TEST_CASE("smagorinsky: the exact profile without the closure is the clamped power-law one") {
  const PowerLawParams p{2e-3, 0.727, 1e-4, 1.0};
  const double G = 1e-5, e = 8;
  const SmagorinskyPoiseuille a(p, 0.0, G, e);
  const ClampedPoiseuille b(p, G, e);
  for (double d : {0.0, 1.0, 2.5, 3.9}) CHECK(a(d) == doctest::Approx(b(d)).epsilon(1e-7));
  // With the closure the flow is slower everywhere (more viscosity) and still zero at the wall.
  const SmagorinskyPoiseuille c(p, 0.01, G, e);
  CHECK(c(0.0) < a(0.0));
  CHECK(std::abs(c(4.0)) < 1e-15);
}

TEST_CASE("smagorinsky: solver reports the total viscosity nu_0 + C^2 gamma in a sheared cell") {
  // Steady Newtonian plate flow under the closure: the cell state's viscosity must be the
  // molecular one plus C^2 times its own shear rate.
  LabelGrid g({1, 10, 1}, 1.0, kFluid);
  g.periodic = {true, false, true};
  g.at(0, 0, 0) = kSolid;
  g.at(0, 9, 0) = kSolid;
  SolverConfig cfg;
  cfg.collision = Collision::RecursiveRegularized;
  cfg.tau = 0.51;
  cfg.smagorinsky = 0.2;
  cfg.body_force = {2e-5, 0, 0};
  Solver<double> s(g, cfg);
  s.run(4000);
  const auto st = s.cell_state(s.cell_of(g.index(0, 1, 0)));
  REQUIRE(st.shear_rate > 0);
  CHECK(st.nu == doctest::Approx(0.01 / 3 + 0.04 * st.shear_rate).epsilon(1e-10));
  CHECK(st.nu > 0.01 / 3 * 1.01);  // the closure is really on at the wall
  // The divergence guard's tau range is the total one, not the molecular 0.51.
  const auto d = s.check();
  REQUIRE(d.ok);
  double lo = 1e300, hi = 0;
  for (std::size_t c = 0; c < s.num_fluid_cells(); ++c) {
    lo = std::min(lo, s.cell_state(c).tau);
    hi = std::max(hi, s.cell_state(c).tau);
  }
  CHECK(d.min_tau == doctest::Approx(lo).epsilon(1e-12));
  CHECK(d.max_tau == doctest::Approx(hi).epsilon(1e-12));
  CHECK(d.max_tau > 0.51 * 1.001);
  // A run's guard asks for the range on failure only: the same verdict and Mach, no range while
  // the fluid is sound, and on failure the same diagnosis, range included, as the full check.
  const auto quick = s.check(Solver<double>::TauRange::on_failure);
  CHECK(quick.ok);
  CHECK(quick.max_mach == d.max_mach);
  CHECK(quick.min_tau == 0);
  CHECK(quick.max_tau == 0);
  s.initialize([](int, int j, int, double& rho, Vec3& u) {
    rho = 1.0;
    u = {j == 4 ? NAN : 0.01 * j, 0, 0};
  });
  const auto full_bad = s.check();
  const auto quick_bad = s.check(Solver<double>::TauRange::on_failure);
  REQUIRE_FALSE(full_bad.ok);
  REQUIRE_FALSE(quick_bad.ok);
  CHECK(quick_bad.message() == full_bad.message());
  CHECK(quick_bad.ijk == std::array<int, 3>{0, 4, 0});
  CHECK(quick_bad.min_tau == full_bad.min_tau);
  CHECK(quick_bad.max_tau == full_bad.max_tau);
  CHECK(full_bad.max_tau > 0.51);
}

TEST_CASE("smagorinsky: constant outside [0, 1] is refused") {
  LabelGrid g({4, 4, 4}, 1.0, kFluid);
  g.periodic = {true, true, true};
  SolverConfig cfg;
  cfg.smagorinsky = -0.1;
  CHECK_THROWS_AS(Solver<double>(g, cfg), std::invalid_argument);
}
