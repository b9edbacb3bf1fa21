// The vectorizable exp/log of the power-law solve against libm.
#include <doctest/doctest.h>

#include <cmath>

#include "lbm/fast_math.hpp"

using namespace proppant::lbm;

TEST_CASE("fast_exp and fast_log agree with libm to ~1e-15") {
  double worst_e = 0, worst_l = 0;
  for (double x = -300; x <= 300; x += 0.0371) {
    worst_e = std::max(worst_e, std::abs(fast_exp(x) / std::exp(x) - 1));
    const double y = std::exp(x);
    worst_l = std::max(worst_l, std::abs(fast_log(y) - std::log(y)) / std::max(1.0, std::abs(std::log(y))));
  }
  CHECK(worst_e < 1e-15);
  CHECK(worst_l < 1e-15);
  CHECK(fast_log(1.0) == 0.0);
  CHECK(fast_exp(0.0) == 1.0);
  CHECK(vmin(2.0, 3.0) == 2.0);
  CHECK(vmax(2.0, 3.0) == 3.0);
}
