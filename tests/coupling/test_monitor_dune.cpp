// Dune profile (coupling/monitors/dune_profile.hpp) and segments: h(s) is the aperture mean of
// the column bed tops, its maximum and position; the T's boxes become segments along their
// longer horizontal axis.
#include <doctest/doctest.h>

#include "coupling/monitors/dune_profile.hpp"
#include "coupling/monitors/segments.hpp"

using namespace proppant;

TEST_CASE("dune profile: mean over the aperture columns, maximum at the first highest bin") {
  const auto seg = monitors::make_segment("p", {0, 0, 0}, {0.004, 0.002, 0.01}, 1e-3);
  REQUIRE(seg.ns == 4);
  REQUIRE(seg.nw == 2);
  // tops[is + ns * iw]
  std::vector<double> tops{1e-3, 2e-3, 3e-3, 0, 1e-3, 4e-3, 1e-3, 0};
  const auto p = monitors::dune_profile(seg, tops);
  REQUIRE(p.h.size() == 4);
  CHECK(p.h[0] == doctest::Approx(1e-3));
  CHECK(p.h[1] == doctest::Approx(3e-3));
  CHECK(p.h[2] == doctest::Approx(2e-3));
  CHECK(p.h[3] == doctest::Approx(0));
  CHECK(p.h_max == doctest::Approx(3e-3));
  CHECK(p.s_max == doctest::Approx(1.5e-3));
}

TEST_CASE("segments: the T's primary runs along x, the secondary along y, points find their box") {
  std::vector<geom::Box> boxes{{"primary", {0, 0, 0}, {0.1, 0.008, 0.05}}, {"secondary", {0.1, -0.1, 0}, {0.108, 0.108, 0.05}}};
  const auto segs = monitors::segments_from_boxes(boxes, 1e-3);
  REQUIRE(segs.size() == 2);
  CHECK(segs[0].s_axis == 0);
  CHECK(segs[0].ns == 100);
  CHECK(segs[0].nw == 8);
  CHECK(segs[1].s_axis == 1);
  CHECK(segs[1].ns == 208);
  CHECK(monitors::segment_of(segs, {0.05, 0.004, 0.01}) == 0);
  CHECK(monitors::segment_of(segs, {0.104, -0.05, 0.01}) == 1);
  CHECK(monitors::segment_of(segs, {0.05, 0.02, 0.01}) == -1);
  // Column of a point in the secondary: s from its low end (y = -0.1).
  const int c = segs[1].column({0.1035, -0.0995, 0.0});
  CHECK(c % segs[1].ns == 0);
  CHECK(c / segs[1].ns == 3);
}
