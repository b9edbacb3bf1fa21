// D3Q19 descriptor, equilibrium and Guo source moments (docs/physics.md sections 2, 4).
#include <doctest/doctest.h>

#include <cmath>

#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"

using namespace proppant::lbm;

TEST_CASE("d3q19 weights, opposites and isotropy") {
  double sw = 0, s2[3][3] = {};
  for (int q = 0; q < kQ; ++q) {
    sw += kW[q];
    for (int a = 0; a < 3; ++a) {
      CHECK(kC[opposite(q)][a] == -kC[q][a]);
      for (int b = 0; b < 3; ++b) s2[a][b] += kW[q] * kC[q][a] * kC[q][b];
    }
  }
  CHECK(sw == doctest::Approx(1.0).epsilon(1e-15));
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) CHECK(s2[a][b] == doctest::Approx(a == b ? kCs2 : 0.0).epsilon(1e-15));
}

TEST_CASE("equilibrium moments: rho, rho u, rho u u / eps + rho c_s^2 I") {
  const double rho = 1.03, u[3] = {0.05, -0.02, 0.03};
  for (double eps : {1.0, 0.7}) {
    double m0 = 0, m1[3] = {}, m2[3][3] = {};
    for (int q = 0; q < kQ; ++q) {
      const double f = equilibrium<double>(q, rho, u[0], u[1], u[2], 1.0 / eps);
      m0 += f;
      for (int a = 0; a < 3; ++a) {
        m1[a] += f * kC[q][a];
        for (int b = 0; b < 3; ++b) m2[a][b] += f * kC[q][a] * kC[q][b];
      }
    }
    CHECK(m0 == doctest::Approx(rho).epsilon(1e-14));
    for (int a = 0; a < 3; ++a) {
      CHECK(m1[a] == doctest::Approx(rho * u[a]).epsilon(1e-14));
      for (int b = 0; b < 3; ++b)
        CHECK(m2[a][b] == doctest::Approx(rho * u[a] * u[b] / eps + (a == b ? rho * kCs2 : 0.0)).epsilon(1e-13));
    }
  }
}

TEST_CASE("guo source moments: 0, F, (uF + Fu)/eps") {
  const double u[3] = {0.04, 0.01, -0.03}, F[3] = {1e-4, -2e-4, 3e-4};
  for (double eps : {1.0, 0.6}) {
    double m0 = 0, m1[3] = {}, m2[3][3] = {};
    for (int q = 0; q < kQ; ++q) {
      const double s = guo_source<double>(q, u[0], u[1], u[2], F[0], F[1], F[2], 1.0 / eps);
      m0 += s;
      for (int a = 0; a < 3; ++a) {
        m1[a] += s * kC[q][a];
        for (int b = 0; b < 3; ++b) m2[a][b] += s * kC[q][a] * kC[q][b];
      }
    }
    CHECK(std::abs(m0) < 1e-18);
    for (int a = 0; a < 3; ++a) {
      CHECK(m1[a] == doctest::Approx(F[a]).epsilon(1e-13));
      for (int b = 0; b < 3; ++b)
        CHECK(m2[a][b] == doctest::Approx((u[a] * F[b] + F[a] * u[b]) / eps).epsilon(1e-12));
    }
  }
}
