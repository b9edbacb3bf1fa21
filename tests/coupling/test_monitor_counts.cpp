// Particle accounting (coupling/monitors/counts.hpp): injected = inside + removed per outlet at
// every step while grains are inserted and leave through two outlets.
#include <doctest/doctest.h>

#include "coupling/monitors/counts.hpp"

using namespace proppant;

TEST_CASE("counts: injected = inside + removed per outlet, every step, with two outlets") {
  dem::DemConfig cfg;
  cfg.gravity = {0, 0, 0};
  cfg.dt = 1e-5;
  cfg.threads = 1;
  dem::DemSystem sys(dem::MaterialTable({dem::thesis_sand()}, dem::thesis_wall()), dem::WallSet{}, cfg);
  dem::InsertionPatch in;
  in.axis = 0;
  in.position = 0;
  in.side = +1;
  in.lo = {0, 0, 0};
  in.hi = {0, 0.01, 0.01};
  in.velocity = {1.0, 0, 0};
  in.rate = 2e4;
  in.sizes = dem::SizeDistribution::monodisperse(0.5e-3);
  sys.add_inlet(in);
  dem::OutletRegion a, b;
  a.lo = {0.002, 0, 0};
  a.hi = {1, 0.005, 1};
  b.lo = {0.002, 0.005, 0};
  b.hi = {1, 1, 1};
  sys.add_outlet(a);
  sys.add_outlet(b);
  bool always = true;
  for (int s = 0; s < 800; ++s) {
    sys.step();
    always &= monitors::particle_counts(sys).exact();
  }
  const auto c = monitors::particle_counts(sys);
  CHECK(always);
  CHECK(c.injected > 50);
  REQUIRE(c.removed.size() == 2);
  CHECK(c.removed[0] > 0);
  CHECK(c.removed[1] > 0);
  CHECK(c.injected == c.inside + c.removed[0] + c.removed[1]);
  // A broken count is seen as such.
  auto broken = c;
  broken.inside += 1;
  CHECK_FALSE(broken.exact());
}
