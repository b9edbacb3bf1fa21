#include <doctest/doctest.h>

#include "dem/insertion.hpp"
#include "dem/size_distribution.hpp"
#include "dem/system.hpp"

using namespace proppant::dem;

TEST_CASE("size distributions parse mesh ranges, lists and diameters, with clear errors") {
  auto r = parse_size_distribution("30/70");
  REQUIRE(r.value);
  CHECK(r.value->min_diameter() == doctest::Approx(0.210e-3));
  CHECK(r.value->max_diameter() == doctest::Approx(0.595e-3));
  r = parse_size_distribution(" 10:0.3333, 20:0.3333 ,40:0.3334");
  REQUIRE(r.value);
  // equal mass fractions: number fractions ~ 1/d^3
  const auto& p = r.value->number_fractions();
  CHECK(p[2] / p[0] == doctest::Approx(std::pow(2.0 / 0.42, 3) * 0.3334 / 0.3333).epsilon(1e-9));
  CHECK(parse_size_distribution("0.65mm").value->min_diameter() == doctest::Approx(0.65e-3));
  CHECK(parse_size_distribution("40").value->min_diameter() == doctest::Approx(0.42e-3));
  CHECK(parse_size_distribution("70/30").error.find("coarser") != std::string::npos);
  CHECK(parse_size_distribution("30/33").error.find("mesh 33 is not in the US sieve table") != std::string::npos);
  CHECK(parse_size_distribution("10:0.5,40:0.4").error.find("sum to") != std::string::npos);
  CHECK(parse_size_distribution("ten").error.find("cannot read") != std::string::npos);
  CHECK(parse_size_distribution("10:x").error.find("mass fraction") != std::string::npos);
}

TEST_CASE("rate from loading: the thesis's 33567 /s at 0.4 lb/gal implies d = 0.65 mm") {
  const double q = 0.1 * 0.008 * 0.33;
  const double rate = particle_rate_from_loading(0.4, q, 2660, SizeDistribution::monodisperse(0.6467e-3));
  CHECK(rate == doctest::Approx(33567).epsilon(2e-3));
  CHECK(parcel_rate(rate, 2) == doctest::Approx(rate / 8));
}

namespace {
DemSystem channel(std::uint64_t seed, double s_cg) {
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
  in.coarse_grain = s_cg;
  in.seed = seed;
  sys.add_inlet(in);
  OutletRegion out;
  out.lo = {0.008, -1, -1};
  out.hi = {1, 1, 1};
  sys.add_outlet(out);
  return sys;
}
}  // namespace

TEST_CASE("insertion is seeded, non-overlapping, and exactly accounted with removal") {
  auto a = channel(3, 1), b = channel(3, 1), c = channel(4, 1);
  a.run(2000);  // 4 ms: 800 particles due
  b.run(2000);
  c.run(2000);
  const auto& pa = a.particles();
  CHECK(a.counters().inserted[0] == b.counters().inserted[0]);
  CHECK(a.counters().inserted[0] >= 700);
  CHECK(pa.pos[0].x == b.particles().pos[0].x);
  CHECK(pa.pos[0].x != c.particles().pos[0].x);
  // Right after each batch no two particles overlap: check the last batch's own members.
  double min_gap = 1;
  for (std::size_t i = 0; i < pa.size(); ++i)
    for (std::size_t j = i + 1; j < pa.size(); ++j)
      if (pa.insert_time[i] == a.time() - a.time() + pa.insert_time[j] && pa.pos[i].x < 0.002)
        min_gap = std::min(min_gap, norm(pa.pos[i] - pa.pos[j]) - pa.radius[i] - pa.radius[j]);
  CHECK(min_gap > -1e-7);
  for (std::size_t i = 0; i < pa.size(); ++i) {
    CHECK(2 * pa.radius[i] >= 0.21e-3 - 1e-12);
    CHECK(2 * pa.radius[i] <= 0.595e-3 + 1e-12);
  }
  a.run(8000);  // particles reach the outlet
  CHECK(a.counters().removed[0] > 0);
  CHECK(a.counters().created == a.inside() + a.counters().removed[0]);
  CHECK(a.counters().created == a.counters().inserted[0]);
  // Coarse graining: parcels of s d.
  auto g = channel(3, 2);
  g.run(500);
  CHECK(2 * g.particles().radius[0] >= 2 * 0.21e-3 - 1e-12);
}
