// Equilibrium criterion (coupling/monitors/equilibrium.hpp): the first time after which the
// dune maximum grows by less than the tolerance over the window.
#include <doctest/doctest.h>

#include <cmath>

#include "coupling/monitors/equilibrium.hpp"

using proppant::monitors::Equilibrium;

TEST_CASE("equilibrium: a saturating growth is found where the window's growth falls below the tolerance") {
  // h = 1 - exp(-t): h(t0 + 1) <= 1.02 h(t0) when e^-t0 (1.02 - e^-1) <= 0.02, i.e.
  // t0 >= ln((1.02 - e^-1) / 0.02) = 3.484; the first sample there is 3.5.
  Equilibrium eq(1.0, 0.02, 0.01);
  for (int i = 0; i <= 100; ++i) eq.add(0.1 * i, 1 - std::exp(-0.1 * i));
  REQUIRE(eq.time());
  CHECK(*eq.time() == doctest::Approx(3.5).epsilon(1e-9));
}

TEST_CASE("equilibrium: a dune still growing, or none at all, has not reached it") {
  Equilibrium grow(1.0, 0.02, 0.01), empty(1.0, 0.02, 0.01);
  for (int i = 0; i <= 50; ++i) {
    grow.add(0.1 * i, 0.1 * i);
    empty.add(0.1 * i, 0.0);
  }
  CHECK_FALSE(grow.time());
  CHECK_FALSE(empty.time());
}

TEST_CASE("equilibrium: not decided before a whole window has been seen after the plateau starts") {
  Equilibrium eq(1.0, 0.02, 0.01);
  for (int i = 0; i <= 5; ++i) eq.add(0.1 * i, 0.5);
  CHECK_FALSE(eq.time());
  for (int i = 6; i <= 10; ++i) eq.add(0.1 * i, 0.5);
  REQUIRE(eq.time());
  CHECK(*eq.time() == doctest::Approx(0.0));
}
