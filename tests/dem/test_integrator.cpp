#include <doctest/doctest.h>

#include "dem/integrator.hpp"
#include "dem/system.hpp"

using namespace proppant::dem;

namespace {
DemSystem lone_particle(double dt, Vec3 g) {
  DemConfig cfg;
  cfg.gravity = g;
  cfg.dt = dt;
  cfg.threads = 1;
  DemSystem sys(MaterialTable({thesis_sand()}, thesis_wall()), WallSet{}, cfg);
  sys.add_particle({0, 0, 0}, {0.1, 0, 0}, 0.325e-3);
  return sys;
}
}  // namespace

TEST_CASE("velocity Verlet is exact for free fall") {
  auto sys = lone_particle(1e-4, {0, 0, -9.81});
  sys.run(1000);
  const double t = sys.time();
  CHECK(sys.particles().pos[0].z == doctest::Approx(-0.5 * 9.81 * t * t).epsilon(1e-10));
  CHECK(sys.particles().pos[0].x == doctest::Approx(0.1 * t).epsilon(1e-12));
  CHECK(sys.particles().vel[0].z == doctest::Approx(-9.81 * t).epsilon(1e-10));
}

TEST_CASE("stiff drag relaxes to the target velocity without overshoot (exact exponential)") {
  auto sys = lone_particle(1e-5, {0, 0, -9.81});
  const double m = sys.particles().mass[0];
  const Vec3 u{0.3, 0, 0};
  // Drag relaxation time m/c = 1e-4 dt: far below the step.
  const double c = m / (1e-4 * sys.dt());
  double prev = sys.particles().vel[0].x;
  for (int s = 0; s < 50; ++s) {
    sys.drag_coefficient()[0] = c;
    sys.drag_velocity()[0] = u;
    sys.step();
    const Vec3 v = sys.particles().vel[0];
    CHECK(v.x <= u.x + 1e-12);  // monotone approach from below, never beyond the target
    CHECK(v.x >= prev - 1e-15);
    prev = v.x;
    CHECK(v.z == doctest::Approx(-9.81 * m / c).epsilon(1e-6));  // terminal: u + F/c
  }
  CHECK(sys.particles().vel[0].x == doctest::Approx(0.3).epsilon(1e-12));
  // The drag impulse is the momentum the fluid gave: m (v - v0) - m g t.
  const Vec3 J = sys.drag_impulse()[0];
  CHECK(J.x == doctest::Approx(m * (0.3 - 0.1)).epsilon(1e-9));
  CHECK(J.z == doctest::Approx(m * sys.particles().vel[0].z + m * 9.81 * sys.time()).epsilon(1e-6));
}

TEST_CASE("weak drag matches the analytic exponential relaxation") {
  auto sys = lone_particle(1e-5, {});
  const double m = sys.particles().mass[0], tau = 1e-3;
  for (int s = 0; s < 300; ++s) {
    sys.drag_coefficient()[0] = m / tau;
    sys.drag_velocity()[0] = {0, 0, 0};
    sys.step();
  }
  CHECK(sys.particles().vel[0].x == doctest::Approx(0.1 * std::exp(-sys.time() / tau)).epsilon(1e-10));
  CHECK(relax_factor(0) == 1);
  CHECK(relax_factor(1e-12) == doctest::Approx(1));
}

TEST_CASE("external force and torque arrays act on the particle") {
  auto sys = lone_particle(1e-5, {});
  const double m = sys.particles().mass[0], r = 0.325e-3;
  sys.external_force()[0] = {0, m * 2.0, 0};
  sys.external_torque()[0] = {0, 0, 0.4 * m * r * r * 3.0};
  sys.run(100);
  CHECK(sys.particles().vel[0].y == doctest::Approx(2.0 * sys.time()).epsilon(1e-10));
  CHECK(sys.particles().omega[0].z == doctest::Approx(3.0 * sys.time()).epsilon(1e-10));
}
