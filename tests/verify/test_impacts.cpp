#include <doctest/doctest.h>

#include "verify/dem/verification.hpp"

using namespace proppant::dem;

TEST_CASE("binary and wall impacts reproduce e and the Hertz contact time") {
  for (bool wall : {false, true}) {
    const auto el = normal_impact_phases(1.0, DampingModel::spec_beta, 0.1, 0.5, 0.325e-3, wall, 4);
    CHECK(el.mean.contact_time / el.mean.hertz_time == doctest::Approx(1).epsilon(0.02));
    CHECK(el.max_rel_err < 0.01);
    for (double e : {0.5, 0.9}) {
      const auto d = normal_impact_phases(e, DampingModel::hertz_calibrated, 0.1, 0.5, 0.325e-3, wall, 4);
      CHECK(d.mean_rel_err < 0.01);
    }
  }
  // The error shrinks with the timestep.
  const auto coarse = normal_impact_phases(0.5, DampingModel::spec_beta, 0.4, 0.5, 0.325e-3, false, 4);
  const auto fine = normal_impact_phases(0.5, DampingModel::spec_beta, 0.05, 0.5, 0.325e-3, false, 4);
  CHECK(fine.mean_rel_err < 0.3 * coarse.mean_rel_err);
}

TEST_CASE("sphere on an incline: static, rolling, sliding as friction predicts") {
  const auto st = incline_run(0.3, 0.02);
  CHECK(std::abs(st.accel) < 0.02 * st.g_sin);
  const auto roll = incline_run(10, 0.02);
  CHECK(roll.accel == doctest::Approx(roll.accel_pred).epsilon(0.01));
  CHECK(roll.spin_accel == doctest::Approx(roll.spin_accel_pred).epsilon(0.01));
  const auto slide = incline_run(25, 0.02);
  CHECK(slide.accel == doctest::Approx(slide.accel_pred).epsilon(0.01));
  CHECK(slide.spin_accel == doctest::Approx(slide.spin_accel_pred).epsilon(0.01));
}

TEST_CASE("oblique impact: gross sliding follows psi2 = psi1 - 1") {
  CHECK(oblique_rebound(5.0, 0.2, false) == doctest::Approx(4.0).epsilon(0.0125));
  CHECK(std::abs(oblique_rebound(0.7, 0.2, false) - oblique_rebound(0.7, 0, true)) < 0.05);
}
