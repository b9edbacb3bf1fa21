// A grain placed overlapping another (docs/stability.md "Stiff and extreme scenes"): released at
// rest, the pair is pushed apart by the Hertz force and must separate with finite states and no
// more kinetic energy than the elastic energy stored in the overlap (docs/physics.md section 3:
// U = 8/15 E* sqrt(R*) delta^(5/2)); the restitution's damping takes part of it.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "dem/system.hpp"
#include "dem/timestep.hpp"

using namespace proppant::dem;

namespace {
struct Release {
  double separation_speed;  // relative normal speed after the contact ended, m/s
  double stored_speed;      // relative speed the stored elastic energy alone would give, m/s
  bool finite;
  bool separated;
};

Release release(double youngs, double overlap_over_radius) {
  Material sand;
  sand.youngs = youngs;
  const MaterialTable table({sand}, sand);
  const double R = 0.325e-3;
  DemConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.threads = 1;
  cfg.dt = auto_timestep(table, R, 1.0).dt;
  DemSystem sys(table, WallSet{}, cfg);
  const double delta = overlap_over_radius * R;
  sys.add_particle({0, 0, 0}, {0, 0, 0}, R);
  sys.add_particle({2 * R - delta, 0, 0}, {0, 0, 0}, R);
  const double e_star = youngs / (2 * (1 - sand.poisson * sand.poisson));
  const double stored = 8.0 / 15.0 * e_star * std::sqrt(R / 2) * std::pow(delta, 2.5);
  const double m = sand.density * 4.0 / 3.0 * std::numbers::pi * R * R * R;
  Release r{};
  r.stored_speed = std::sqrt(2 * stored / (m / 2));
  // Long enough for the contact (a Hertz contact at the stored speed lasts far less) and a rebuild.
  for (int k = 0; k < 4000; ++k) sys.step();
  const auto& p = sys.particles();
  r.finite = true;
  for (std::size_t i = 0; i < p.size(); ++i)
    r.finite = r.finite && std::isfinite(p.pos[i].x) && std::isfinite(p.vel[i].x);
  r.separated = std::abs(p.pos[1].x - p.pos[0].x) > 2 * R;
  r.separation_speed = std::abs(p.vel[1].x - p.vel[0].x);
  return r;
}
}  // namespace

TEST_CASE("a grain released overlapping another separates, finite, with no more energy than the overlap stored") {
  for (const double youngs : {2.5e7, 7e10})
    for (const double ov : {0.05, 0.2, 0.5}) {
      const auto r = release(youngs, ov);
      CAPTURE(youngs);
      CAPTURE(ov);
      CAPTURE(r.separation_speed);
      CAPTURE(r.stored_speed);
      CHECK(r.finite);
      CHECK(r.separated);
      CHECK(r.separation_speed <= r.stored_speed * (1 + 1e-6));
      CHECK(r.separation_speed > 0.1 * r.stored_speed);  // pushed apart, not stuck or frozen
    }
}
