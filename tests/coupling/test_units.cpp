// SI <-> lattice conversions and the thesis's dimensionless groups.
#include <doctest/doctest.h>

#include <cmath>

#include "coupling/dimensionless.hpp"
#include "coupling/units.hpp"

using namespace proppant;

TEST_CASE("units convert SI to lattice and back") {
  Units u = Units::from_velocity_cap(1e-3, 0.33, 0.1, 1000);
  CHECK(u.dt() == doctest::Approx(0.1 * 1e-3 / 0.33));
  CHECK(u.velocity_to_lattice(0.33) == doctest::Approx(0.1));
  CHECK(u.velocity_to_si(u.velocity_to_lattice(0.2)) == doctest::Approx(0.2));
  // Thesis T-fracture regime: mu_min = 1e-3 Pa s at 8 cells across 8 mm -> tau - 1/2 ~ 1e-3.
  CHECK(u.tau_of_viscosity(1e-3) - 0.5 == doctest::Approx(3 * 1e-6 * u.dt() / 1e-6));
  CHECK(u.tau_of_viscosity(1e-3) - 0.5 < 2e-3);
  CHECK(u.gauge_pressure_from_density(u.density_from_gauge_pressure(12.5)) == doctest::Approx(12.5));
  CHECK(u.force_density_to_si(u.force_density_to_lattice(9810.0)) == doctest::Approx(9810.0));
  CHECK(u.dynamic_viscosity_to_si(u.dynamic_viscosity_to_lattice(0.6)) == doctest::Approx(0.6));
  // Power law: nu_lat(gamma_lat) from k_lat equals the SI power law converted.
  const double k = 0.0122, n = 0.727, g = 278.0;
  const double nu_si = k * std::pow(g, n - 1) / 1000;
  CHECK(u.consistency_to_lattice(k, n) * std::pow(u.shear_rate_to_lattice(g), n - 1) ==
        doctest::Approx(u.kinematic_viscosity_to_lattice(nu_si)));
}

TEST_CASE("thesis case 1 buoyancy number is about 1900 at mu = 1e-3 Pa s") {
  FlowScales s;  // thesis defaults: 0.33 m/s, e = 8 mm, d = 0.65 mm
  auto groups = dimensionless_groups(s);
  double B = 0, Re_f = 0;
  for (const auto& g : groups) {
    if (g.name == "B") B = g.value;
    if (g.name == "Re_f") Re_f = g.value;
  }
  CHECK(B == doctest::Approx(1900).epsilon(0.01));
  CHECK(Re_f == doctest::Approx(1000 * 0.33 * 0.016 / 1e-3));
}

TEST_CASE("slot profile: developed power-law profile has the given mean") {
  CHECK(slot_peak_velocity(0.1, 1.0) == doctest::Approx(0.15));  // plane Poiseuille: 1.5 v
  for (double n : {0.727, 1.0}) {
    double s = 0;
    const int m = 200000;
    for (int i = 0; i < m; ++i) s += slot_peak_velocity(0.3, n) * power_law_profile_shape(-0.5 + (i + 0.5) / m, n);
    CHECK(s / m == doctest::Approx(0.3).epsilon(1e-6));
  }
  CHECK(power_law_profile_shape(0.5, 0.727) == 0.0);
  CHECK(power_law_profile_shape(0.6, 0.727) == 0.0);  // beyond the wall
}

TEST_CASE("power-law slot wall shear rate and clamped viscosity") {
  // n = 1: wall shear rate of plane Poiseuille is 6 v / e.
  CHECK(slot_wall_shear_rate(0.1, 0.01, 1.0) == doctest::Approx(60.0));
  CHECK(power_law_viscosity(0.0122, 0.727, 1e9, 1e-3, 0.6) == doctest::Approx(1e-3));
  CHECK(power_law_viscosity(0.0122, 0.727, 1e-9, 1e-3, 0.6) == doctest::Approx(0.6));
  CHECK(power_law_viscosity(0.0122, 0.727, 100.0, 1e-3, 0.6) == doctest::Approx(0.0122 * std::pow(100.0, -0.273)));
}
