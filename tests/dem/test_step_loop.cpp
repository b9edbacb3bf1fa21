// DemSystem::run keeps one parallel region over the steps that need no serial work and fuses
// the closing half kick with the next drift; it must give exactly what single steps give.
#include <doctest/doctest.h>

#include "verify/dem/scenes.hpp"

using namespace proppant::dem;

TEST_CASE("run(n) equals n single steps bit for bit, across list rebuilds") {
  SlotScene s;
  s.particles = 800;
  s.length = 0.012;
  const MaterialTable t({thesis_sand()}, thesis_wall());
  DemConfig cfg;
  cfg.dt = 3.6e-6;
  cfg.threads = 2;
  auto a = make_slot_system(s, t, cfg);
  auto b = make_slot_system(s, t, cfg);
  a.run(500);
  for (int k = 0; k < 500; ++k) b.step();
  CHECK(a.counters().steps == 500);
  CHECK(a.counters().rebuilds > 2);  // the region was left and re-entered
  CHECK(a.counters().rebuilds == b.counters().rebuilds);
  CHECK(a.counters().pair_contacts > 50);
  CHECK(a.counters().pair_contacts == b.counters().pair_contacts);
  CHECK(a.time() == b.time());
  bool same = true;
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    same = same && a.particles().pos[i].x == b.particles().pos[i].x &&
           a.particles().pos[i].z == b.particles().pos[i].z &&
           a.particles().vel[i].z == b.particles().vel[i].z &&
           a.particles().omega[i].y == b.particles().omega[i].y;
  }
  CHECK(same);
}
