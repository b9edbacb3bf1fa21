// Zone criteria (coupling/monitors/zones.hpp): a resting stack is bed from the floor up, a slow
// grain in mid-fluid is not bed, a moving grain on the bed is rolling, one high above is suspended.
#include <doctest/doctest.h>

#include "coupling/monitors/zones.hpp"

using namespace proppant;
using monitors::Segment;

namespace {
Segment slot() { return monitors::make_segment("slot", {0, 0, 0}, {0.02, 0.004, 0.01}, 1e-3); }
}  // namespace

TEST_CASE("zones: a slow stack on the floor is bed, moving grains on it roll, high ones are suspended") {
  const std::vector<Segment> segs{slot()};
  const double r = 0.5e-3;
  std::vector<dem::Vec3> x{{0.005, 0.002, r},            // on the floor, at rest
                           {0.005, 0.002, 3 * r},        // on the first, at rest
                           {0.005, 0.002, 5.2 * r},      // on the stack, moving: rolling
                           {0.005, 0.002, 0.008},        // high above, moving: suspended
                           {0.015, 0.002, 0.006},        // slow but in mid-fluid: not bed
                           {0.015, 0.002, r}};           // parked: skipped
  std::vector<dem::Vec3> v{{0, 0, 0}, {1e-3, 0, 0}, {0.05, 0, 0}, {0.1, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  std::vector<double> rad(x.size(), r);
  std::vector<std::uint8_t> parked{0, 0, 0, 0, 0, 1}, zone(x.size(), 9);
  monitors::ZoneCriteria c;
  c.v_rest = 0.01;
  monitors::BedTops tops;
  const auto z = monitors::classify_zones(segs, x, v, rad, parked, c, zone, tops);
  CHECK(zone[0] == monitors::kBed);
  CHECK(zone[1] == monitors::kBed);
  CHECK(zone[2] == monitors::kRolling);
  CHECK(zone[3] == monitors::kSuspended);
  CHECK(zone[4] == monitors::kSuspended);
  CHECK(z.bed == 2);
  CHECK(z.rolling == 1);
  CHECK(z.suspended == 2);  // the parked grain is not counted
  // The bed top in the stack's column is the top of the second grain.
  CHECK(tops.top[0][segs[0].column(x[0])] == doctest::Approx(4 * r));
  // The deposit includes the rolling grain on top of the stack.
  CHECK(tops.deposit[0][segs[0].column(x[0])] == doctest::Approx(6.2 * r));
}

TEST_CASE("zones: a grain outside every segment is suspended and changes no bed top") {
  const std::vector<Segment> segs{slot()};
  std::vector<dem::Vec3> x{{0.05, 0.002, 0.0005}}, v{{0, 0, 0}};
  std::vector<double> rad{0.5e-3};
  std::vector<std::uint8_t> parked{0}, zone{0};
  monitors::BedTops tops;
  const auto z = monitors::classify_zones(segs, x, v, rad, parked, {}, zone, tops);
  CHECK(zone[0] == monitors::kSuspended);
  CHECK(z.suspended == 1);
  for (double t : tops.top[0]) CHECK(t == 0);
}
