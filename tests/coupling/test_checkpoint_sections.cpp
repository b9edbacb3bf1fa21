// The checkpoint's run-level units: when a run checkpoints (coupling/checkpoint/schedule.hpp) and
// the coupled sections a restart reads back (coupling/checkpoint/coupled_state.hpp).
#include <doctest/doctest.h>

#include "coupling/checkpoint/coupled_state.hpp"
#include "coupling/checkpoint/run_counters.hpp"
#include "coupling/checkpoint/schedule.hpp"

using namespace proppant::checkpoint;

namespace {
Reader read_back(const Writer& w) {
  Header h;
  h.program_version = "test";
  const auto bytes = w.serialize(h);
  return Reader::parse(bytes, "mem.ckpt");
}
CoupledSections sample_sections() {
  CoupledSections c;
  c.solid_fraction = {0, 0.25, 0.5, 0};
  c.momentum = {1, -2, 3, -1, 2, -3};
  c.spinup_time = 0.5;
  c.dune_bytes = 77;
  c.equilibrium.push_back({{0.1, 0.2}, {1e-3, 1e-3}, 1, -1});
  c.equilibrium.push_back({{}, {}, 0, 0.3});
  return c;
}
}  // namespace

TEST_CASE("the checkpoint schedule saves every interval, after the wall-clock interval, at the last step and on a signal") {
  // 0.01 s at dt = 1e-3 s: every 10 steps; 60 wall seconds; a run of 95 steps.
  Schedule s(0.01, 1e-3, 60, 95, 0);
  CHECK(s.enabled());
  CHECK_FALSE(s.due(9, 1, false));
  CHECK(s.due(10, 1, false));
  CHECK(s.due(11, 1, true));
  CHECK(s.due(13, 61, false));
  s.written(61);
  CHECK_FALSE(s.due(14, 100, false));
  CHECK(s.due(14, 121, false));
  CHECK(s.due(95, 62, false));
  Schedule none(0, 1e-3, 0, 95, 0);
  CHECK_FALSE(none.enabled());
  CHECK_FALSE(none.due(10, 1e9, false));
  CHECK_FALSE(none.due(95, 1, false));
  CHECK(none.due(50, 1, true));  // a signal always checkpoints
}

TEST_CASE("the run counters and coupled sections read back exactly") {
  Writer w;
  RunCounters c;
  c.step = 40;
  c.boundary_time = 0.0375;
  c.outputs = 3;
  c.pvd = {{0, "a.vti"}, {0.1 / 3, "b.vtp"}};
  c.pvd_parts = {0, 1};
  c.monitor_bytes = 999;
  save_counters(w, c);
  w.add_value("dem.state", 1);
  save_coupled(w, sample_sections());
  const auto r = read_back(w);
  const auto c2 = restore_counters(r);
  CHECK(c2.step == 40);
  CHECK(c2.boundary_time == 0.0375);
  CHECK(c2.outputs == 3);
  REQUIRE(c2.pvd.size() == 2);
  CHECK(c2.pvd[1].first == 0.1 / 3);
  CHECK(c2.pvd[1].second == "b.vtp");
  CHECK(c2.pvd_parts == std::vector<int>{0, 1});
  CHECK(c2.monitor_bytes == 999);
  const auto s = restore_coupled(r, 4);
  const auto e = sample_sections();
  CHECK(s.solid_fraction == e.solid_fraction);
  CHECK(s.momentum == e.momentum);
  CHECK(s.spinup_time == 0.5);
  CHECK(s.dune_bytes == 77);
  REQUIRE(s.equilibrium.size() == 2);
  CHECK(s.equilibrium[0].t == e.equilibrium[0].t);
  CHECK(s.equilibrium[0].next == 1);
  CHECK(s.equilibrium[1].t_eq == 0.3);
}

TEST_CASE("coupled sections of another grid, without particles or with an inconsistent monitor are refused") {
  {
    Writer w;
    w.add_value("dem.state", 1);
    save_coupled(w, sample_sections());
    CHECK_THROWS_WITH_AS(restore_coupled(read_back(w), 5), doctest::Contains("coupled.solid_fraction"), CheckpointError);
  }
  {
    Writer w;
    save_coupled(w, sample_sections());
    CHECK_THROWS_WITH_AS(restore_coupled(read_back(w), 4), doctest::Contains("fluid-only"), CheckpointError);
  }
  {
    auto bad = sample_sections();
    bad.equilibrium[0].next = 3;  // beyond its 2 samples
    Writer w;
    w.add_value("dem.state", 1);
    save_coupled(w, bad);
    CHECK_THROWS_WITH_AS(restore_coupled(read_back(w), 4), doctest::Contains("equilibrium monitor 0"), CheckpointError);
  }
  {
    Writer w;
    RunCounters c;
    c.step = -5;
    save_counters(w, c);
    CHECK_THROWS_WITH_AS(restore_counters(read_back(w)), doctest::Contains("negative step"), CheckpointError);
  }
}
