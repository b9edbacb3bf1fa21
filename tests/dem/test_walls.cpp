#include <doctest/doctest.h>

#include "dem/walls.hpp"

using namespace proppant::dem;

TEST_CASE("rectangles claim a half-open extent, so coplanar neighbours never both claim") {
  WallSet ws;
  const int s = ws.new_surface();
  ws.add_rect(2, 0.0, +1, {0, 0, 0}, {1, 1, 0}, s);
  ws.add_rect(2, 0.0, +1, {1, 0, 0}, {2, 1, 0}, s);
  const double r = 0.1;
  for (double x : {0.5, 0.999999, 1.0, 1.000001, 1.5}) {
    int claims = 0;
    double overlap = 0;
    for (const auto& w : ws.primitives()) {
      WallHit h;
      if (wall_hit(w, {x, 0.5, 0.09}, r, h)) { ++claims; overlap = h.overlap; CHECK(h.n.z == -1); }
    }
    CHECK(claims == 1);
    CHECK(overlap == doctest::Approx(0.01));
  }
  WallHit h;
  CHECK_FALSE(wall_hit(ws.primitives()[0], {0.5, 0.5, -0.2}, r, h));  // behind the face
  CHECK_FALSE(wall_hit(ws.primitives()[0], {0.5, 0.5, 0.2}, r, h));   // too far
}

TEST_CASE("convex edge and corner are claimed only outside the faces that meet there") {
  // Solid quarter space x < 0, z < 0: faces z = 0 (x < 0) and x = 0 (z < 0), edge along y.
  WallSet ws;
  ws.add_rect(2, 0.0, +1, {-1, -1, 0}, {0, 1, 0});
  ws.add_rect(0, 0.0, +1, {0, -1, -1}, {0, 1, 0});
  ws.add_edge(1, -1, 1, {0, 0, 0}, {+1, 0, +1});
  const double r = 0.1;
  // Walk a sphere over the edge at constant distance 0.09 from the solid: one contact, same overlap.
  for (double a = -0.2; a <= 0.2; a += 0.01) {
    // flat part (x < 0), then around the edge on a circle of radius 0.09
    const Vec3 c = a < 0 ? Vec3{a, 0, 0.09} : Vec3{0.09 * std::sin(a * 7), 0, 0.09 * std::cos(a * 7)};
    int claims = 0;
    double overlap = 0;
    for (const auto& w : ws.primitives()) {
      WallHit h;
      if (wall_hit(w, c, r, h)) { ++claims; overlap = h.overlap; }
    }
    CHECK(claims == 1);
    CHECK(overlap == doctest::Approx(0.01));
  }
  WallSet corner;
  corner.add_corner({0, 0, 0}, {+1, +1, +1});
  WallHit h;
  CHECK(wall_hit(corner.primitives()[0], {0.05, 0.05, 0.05}, 0.1, h));
  CHECK(h.distance == doctest::Approx(std::sqrt(3 * 0.0025)));
  CHECK_FALSE(wall_hit(corner.primitives()[0], {-0.05, 0.05, 0.05}, 0.1, h));
}

TEST_CASE("solid box and plane contact geometry") {
  WallSet ws;
  ws.add_box({0, 0, 0}, {1, 1, 1});
  ws.add_plane({0, 0, 0}, {0, 0, 2});
  WallHit h;
  CHECK(wall_hit(ws.primitives()[0], {1.05, 0.5, 0.5}, 0.1, h));
  CHECK(h.n.x == doctest::Approx(-1));
  CHECK(h.overlap == doctest::Approx(0.05));
  CHECK(wall_hit(ws.primitives()[0], {1.05, 1.05, 0.5}, 0.1, h));  // its edge
  CHECK(h.distance == doctest::Approx(std::sqrt(0.005)));
  CHECK(wall_hit(ws.primitives()[1], {3, 4, 0.02}, 0.1, h));
  CHECK(h.n.z == doctest::Approx(-1));
  CHECK(h.overlap == doctest::Approx(0.08));
  CHECK(wall_reach_distance(ws.primitives()[0], {2, 0.5, 0.5}) == doctest::Approx(1));
  CHECK(ws.surface_count() == 2);
}
