// The lattice self-response of the exchange kernel (coupling/exchange/self_response.hpp,
// docs/coupling.md 5.6).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <cstdio>

#include "coupling/exchange/self_response.hpp"

using namespace proppant::coupling::exchange;

TEST_CASE("self response: kappa does not depend on the calibration's viscosity (steady TRT at fixed Lambda)") {
  SelfResponseQuery q;
  q.half_width = 2;
  q.period = 16;
  const auto a = lattice_self_response(q);
  q.tau = 0.7;
  const auto b = lattice_self_response(q);
  MESSAGE("kappa(tau=1) = " << a.kappa << " (" << a.steps << " steps), kappa(tau=0.7) = " << b.kappa << " (" << b.steps << ")");
  CHECK(a.kappa > 0);
  CHECK(std::abs(b.kappa / a.kappa - 1) < 1e-3);
}

TEST_CASE("self response: the periodic images' share follows Hasimoto's 1/L between two boxes") {
  // Measured in boxes of 16 and 24 cells and brought to unbounded, kappa agrees: the 1/L
  // correction is the whole box dependence at these sizes.
  SelfResponseQuery q;
  q.half_width = 2;
  q.period = 16;
  const auto a = lattice_self_response(q);
  q.period = 24;
  const auto b = lattice_self_response(q);
  const double ua = a.kappa_box + 2.837 / (6 * std::numbers::pi * 16), ub = b.kappa_box + 2.837 / (6 * std::numbers::pi * 24);
  MESSAGE("kappa_box(16) = " << a.kappa_box << ", kappa_box(24) = " << b.kappa_box << ", unbounded " << ua << " / " << ub);
  CHECK(b.kappa_box > a.kappa_box);
  CHECK(std::abs(ub / ua - 1) < 0.02);
}

TEST_CASE("self response: wider kernels respond less, roughly as 1/h (the Stokes response of a blob of width h)") {
  SelfResponseQuery q;
  q.period = 0;
  // h = 1.5 and 2: both calibrate in the smallest cube (16 cells), so the test stays cheap.
  q.half_width = 1.5;
  const double k15 = lattice_self_response(q).kappa;
  q.half_width = 2;
  const double k2 = lattice_self_response(q).kappa;
  MESSAGE("kappa(h=1.5) = " << k15 << ", kappa(h=2) = " << k2);
  CHECK(k2 < k15);
  CHECK(k15 / k2 > (2 / 1.5) * 0.8);
  CHECK(k15 / k2 < (2 / 1.5) * 1.2);
}


TEST_CASE("self response: the share of the disturbance left at a moving kernel falls with its Reynolds number (Oseen)") {
  // A small cube and a narrow kernel keep the calibrations cheap; the steady Stokes value is the
  // largest, and the grid's interpolation lies between its measured neighbours.
  SelfResponseQuery q;
  q.half_width = 1.5;
  q.period = 12;
  KernelResponse r(q);
  r.measure_up_to(1.5);
  const auto k = r.measured();
  REQUIRE(k.size() == 3);  // Re_h = 0, 1, 2: up to the first grid point at or above 1.5
  MESSAGE("kappa at Re_h 0, 1, 2: " << k[0] << ", " << k[1] << ", " << k[2]);
  CHECK(k[0] > 0);
  CHECK(k[1] < k[0]);
  CHECK(k[2] < k[1]);
  CHECK(k[2] < 0.92 * k[0]);  // measured 14 % below Stokes
  CHECK(r.kappa(0) == k[0]);
  CHECK(r.kappa(2) == k[2]);
  CHECK(r.kappa(1.5) < k[1]);
  CHECK(r.kappa(1.5) > k[2]);
  CHECK(r.kappa(100) == k[2]);  // beyond the measured points: the last one
}
