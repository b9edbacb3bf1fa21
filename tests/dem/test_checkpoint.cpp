// DEM save/restore (dem/checkpoint.hpp): a channel with insertion and an outlet, run straight vs
// saved mid-way and restored into a freshly built system, gives bit-identical particles; the
// restored system also carries the counters, the random stream (later insertions) and histories.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "../fuzz/dem_state_entry.hpp"
#include "dem/checkpoint.hpp"
#include "dem/insertion.hpp"
#include "dem/size_distribution.hpp"
#include "dem/system.hpp"

using namespace proppant::dem;

namespace {

DemSystem channel(int outlets = 1) {
  DemConfig cfg;
  cfg.dt = 2e-6;
  cfg.threads = 1;
  WallSet walls;
  walls.add_box_container({0, 0, 0}, {0.02, 0.004, 0.01});
  DemSystem sys(MaterialTable({thesis_sand()}, thesis_wall()), walls, cfg);
  InsertionPatch in;
  in.axis = 0;
  in.position = 0;
  in.side = +1;
  in.lo = {0, 0, 0.002};
  in.hi = {0, 0.004, 0.01};
  in.velocity = {1.0, 0, 0};
  in.rate = 2e5;
  in.sizes = parse_size_distribution("30/70").value.value();
  in.seed = 7;
  sys.add_inlet(in);
  for (int k = 0; k < outlets; ++k) {
    OutletRegion out;
    out.lo = {0.008, -1, -1};
    out.hi = {1, 1, 1};
    sys.add_outlet(out);
  }
  return sys;
}

void check_identical(const DemSystem& a, const DemSystem& b) {
  const auto &pa = a.particles(), &pb = b.particles();
  REQUIRE(pa.size() == pb.size());
  bool same = true;
  for (std::size_t i = 0; i < pa.size(); ++i)
    same &= pa.pos[i].x == pb.pos[i].x && pa.pos[i].y == pb.pos[i].y && pa.pos[i].z == pb.pos[i].z &&
            pa.vel[i].x == pb.vel[i].x && pa.omega[i].z == pb.omega[i].z && pa.id[i] == pb.id[i];
  CHECK(same);
  CHECK(a.time() == b.time());
  CHECK(a.counters().created == b.counters().created);
  CHECK(a.counters().removed == b.counters().removed);
  CHECK(a.counters().rebuilds == b.counters().rebuilds);
  CHECK(a.pair_list().history.size() == b.pair_list().history.size());
}

}  // namespace

TEST_CASE("a DEM run with insertion saved mid-way and restored continues bit for bit") {
  DemSystem straight = channel();
  straight.run(6000);
  DemSystem first = channel();
  first.run(3000);
  const auto bytes = save_state(first);
  DemSystem resumed = channel();
  restore_state(resumed, bytes);
  check_identical(first, resumed);
  resumed.run(3000);
  check_identical(straight, resumed);
  CHECK(straight.counters().inserted[0] > 800);    // insertions continued from the saved random stream
  CHECK(straight.counters().removed[0] > 0);       // and particles left through the outlet
  std::size_t touching = 0;
  for (const auto& h : resumed.pair_list().history) touching += (h.x != 0 || h.y != 0 || h.z != 0);
  CHECK(touching > 0);                              // contact histories were live at the restart
  CHECK(resumed.counters().created == resumed.inside() + resumed.counters().removed[0]);
}

TEST_CASE("DEM state of another configuration or damaged bytes is refused") {
  DemSystem a = channel();
  a.run(500);
  auto bytes = save_state(a);
  DemSystem two_outlets = channel(2);
  CHECK_THROWS_WITH_AS(restore_state(two_outlets, bytes), doctest::Contains("saved with 1 outlets, this system has 2"),
                       std::runtime_error);
  for (std::size_t n : {std::size_t(0), std::size_t(3), bytes.size() / 2, bytes.size() - 1}) {
    DemSystem c = channel();
    CHECK_THROWS_AS(restore_state(c, std::span<const std::uint8_t>(bytes.data(), n)), std::runtime_error);
  }
}

// The fuzz corpus of the DEM state reader (tests/fuzz/dem_state_entry.hpp, tools/fuzz.sh
// dem_state): every damaged record is refused or restores a system that runs.
TEST_CASE("the DEM state fuzz corpus is refused or runs, without a crash") {
  const std::filesystem::path dir = std::filesystem::path(PROPPANT_TEST_DATA) / "fuzz" / "dem_state";
  REQUIRE(std::filesystem::is_directory(dir));
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    std::ifstream f(e.path(), std::ios::binary);
    const std::vector<std::uint8_t> b((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    INFO(e.path().string());
    proppant::fuzz::dem_state(b.data(), b.size());
    ++n;
  }
  CHECK(n > 10);
}
