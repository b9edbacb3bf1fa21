#include <doctest/doctest.h>
#include <numbers>

#include "dem/contact_cohesion.hpp"
#include "dem/contact_kernel.hpp"
#include "dem/contact_normal.hpp"
#include "dem/contact_rolling.hpp"
#include "dem/contact_tangential.hpp"

using namespace proppant::dem;

TEST_CASE("Hertz normal force and dashpot") {
  const double es = 1e7, rs = 1e-4, d = 1e-6;
  const double sn = HertzNormal::stiffness(es, rs, d);
  CHECK(sn == doctest::Approx(2 * es * std::sqrt(rs * d)));
  CHECK(HertzNormal::force(sn, d, 0, 1, 5) == doctest::Approx(4.0 / 3.0 * es * std::sqrt(rs) * std::pow(d, 1.5)));
  const double damped = HertzNormal::force(sn, d, 0.2, 1e-6, 0.3);
  CHECK(damped - HertzNormal::force(sn, d, 0, 1e-6, 0.3) ==
        doctest::Approx(2 * std::sqrt(5.0 / 6.0) * 0.2 * std::sqrt(sn * 1e-6) * 0.3));
}

TEST_CASE("Mindlin tangential: elastic below the Coulomb limit, capped above, history rotated") {
  Vec3 xi{};
  const Vec3 n{0, 0, 1}, v{1e-3, 0, 0};
  const double st = 100, dt = 1e-4;
  Vec3 f = MindlinTangential::force(xi, n, v, v, st, 0, 1.0, dt);
  CHECK(f.x == doctest::Approx(-st * 1e-7));
  CHECK(xi.x == doctest::Approx(1e-7));
  // Large limit: the spring keeps growing linearly.
  for (int k = 0; k < 9; ++k) f = MindlinTangential::force(xi, n, v, v, st, 0, 1.0, dt);
  CHECK(f.x == doctest::Approx(-st * 1e-6));
  // Small limit: force on the cone, history reset to match it (sliding stores no energy).
  f = MindlinTangential::force(xi, n, v, v, st, 0, 2e-5, dt);
  CHECK(norm(f) == doctest::Approx(2e-5));
  CHECK(norm(xi) == doctest::Approx(2e-5 / st));
  // A normal that turned: the history is projected into the new tangent plane, length kept.
  Vec3 h{1e-6, 0, 0};
  const Vec3 n2{std::sqrt(0.5), 0, std::sqrt(0.5)};
  MindlinTangential::force(h, n2, Vec3{}, Vec3{}, st, 0, 1.0, dt);
  CHECK(dot(h, n2) == doctest::Approx(0).epsilon(1e-12));
  CHECK(norm(h) == doctest::Approx(1e-6));
}

TEST_CASE("EDEM rolling friction opposes the relative spin and never reverses it") {
  Vec3 w_hat;
  const Vec3 w{0, 5, 0};
  // Plenty of spin: the full torque mu_r |F_n| per unit radius.
  double k = RollingEdemA::torque_per_radius(0.01, 2.0, w, 1.0, 1e-6, w_hat);
  CHECK(k == doctest::Approx(0.02));
  CHECK(w_hat.y == doctest::Approx(1));
  // Almost stopped: capped so that one step brings omega_rel exactly to zero.
  const Vec3 tiny{0, 1e-9, 0};
  k = RollingEdemA::torque_per_radius(0.01, 2.0, tiny, 1e3, 1e-6, w_hat);
  CHECK(k * 1e3 * 1e-6 == doctest::Approx(1e-9));
  CHECK(RollingEdemA::torque_per_radius(0.01, 2.0, Vec3{}, 1.0, 1e-6, w_hat) == 0);
}

TEST_CASE("SJKR cohesion attracts in proportion to the contact area, and only when enabled") {
  CHECK(CohesionSjkr::force(1e4, 1e-4, 1e-6) == doctest::Approx(1e4 * std::numbers::pi * 1e-10));
  PairProperties pp = pair_properties(thesis_sand(), thesis_sand(), DampingModel::spec_beta);
  pp.cohesion = 1e6;
  Vec3 xi1{}, xi2{};
  const Vec3 n{1, 0, 0};
  const auto without = contact_law<false, false>(pp, {n, 1e-7, 1.6e-4, 3e-4, 3e-4}, {}, {2e-7, 0, 3e-4, 3e-4}, xi1, 1e-6);
  const auto with = contact_law<false, true>(pp, {n, 1e-7, 1.6e-4, 3e-4, 3e-4}, {}, {2e-7, 0, 3e-4, 3e-4}, xi2, 1e-6);
  // Force on i points away from j (-n) when repulsive; cohesion pulls it back towards +n.
  CHECK(without.force.x < 0);
  CHECK(with.force.x - without.force.x == doctest::Approx(CohesionSjkr::force(1e6, 1.6e-4, 1e-7)));
}
