#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "dem/material.hpp"
#include "dem/timestep.hpp"

using namespace proppant::dem;

TEST_CASE("pair properties follow docs/physics.md section 3 for the thesis materials") {
  const auto pp = pair_properties(thesis_sand(), thesis_sand(), DampingModel::spec_beta);
  // 1/E* = 2 (1 - 0.0625) / 2.5e7, 1/G* = 2 * 2 (1.75)(1.25) / 2.5e7
  CHECK(pp.e_star == doctest::Approx(2.5e7 / 1.875).epsilon(1e-12));
  CHECK(pp.g_star == doctest::Approx(2.5e7 / 8.75).epsilon(1e-12));
  CHECK(pp.mu_s == doctest::Approx(0.1));
  CHECK(pp.mu_r == doctest::Approx(0.01));
  const auto pw = pair_properties(thesis_sand(), thesis_wall(), DampingModel::spec_beta);
  CHECK(pw.e_star > pp.e_star);
  CHECK(thesis_wall().youngs / (2 * (1 + thesis_wall().poisson)) == doctest::Approx(1e10));
  MaterialTable t({thesis_sand(), thesis_sand()}, thesis_wall());
  CHECK(t.pair(0, 1).e_star == doctest::Approx(pp.e_star));
  CHECK(t.any_rolling());
  CHECK_FALSE(t.any_cohesion());
}

TEST_CASE("spec damping ratio: Hertz restitution from the dimensionless contact") {
  CHECK(spec_beta(1.0) == 0.0);
  CHECK(spec_beta(0.5) == doctest::Approx(0.2154537619662468).epsilon(1e-12));
  CHECK(hertz_restitution(0.0) == doctest::Approx(1.0).epsilon(1e-6));
  // The 2 sqrt(5/6) factor makes EDEM's beta reproduce e for the Hertz spring closely.
  for (double e : {0.3, 0.5, 0.9}) CHECK(hertz_restitution(spec_beta(e)) == doctest::Approx(e).epsilon(1e-4));
  // Calibration inverts the contact ODE.
  for (double e : {0.2, 0.5, 0.9}) CHECK(hertz_restitution(calibrated_beta(e)) == doctest::Approx(e).epsilon(1e-8));
  // Heavy damping sticks: restitution 0 rather than an endless loop.
  CHECK(hertz_restitution(1.5) == 0.0);
}

TEST_CASE("Hertz contact time and Rayleigh time of the thesis sand") {
  const double r = 0.325e-3, m = 2660 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double es = 2.5e7 / 1.875;
  const double tc = hertz_contact_time(0.5 * m, 0.5 * r, es, 0.5);
  const double approx = 2.87 * std::pow(0.25 * m * m / (0.5 * r * es * es * 0.5), 0.2);
  CHECK(tc == doctest::Approx(approx).epsilon(0.002));  // the 2.87 of the usual rounded formula
  // dt = 0.2 T_R = 3.63e-6 s for 0.65 mm thesis sand (the LIGGGHTS reference timestep).
  CHECK(0.2 * rayleigh_time(r, 2660, 2.5e7, 0.25) == doctest::Approx(3.63e-6).epsilon(1e-3));
  MaterialTable t({thesis_sand()}, thesis_wall());
  const auto ts = auto_timestep(t, r, 0.5);
  CHECK(ts.dt == doctest::Approx(std::min(ts.dt_rayleigh, ts.dt_contact)));
  CHECK(ts.contact_time / ts.dt >= 20 - 1e-9);
  const auto slow = auto_timestep(t, r, 1e-3);
  CHECK(slow.dt == doctest::Approx(slow.dt_rayleigh));
}
