#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "coupling/voxel_walls.hpp"
#include "dem/system.hpp"

using namespace proppant;
using dem::Vec3;

namespace {
// 14 x 10 x 6 voxels of 1 mm, solid border; fluid box [1,12] x [1,8] x [1,4] minus a pillar
// [7,12] x [5,8] x [1,4] (floor and ceiling become L-shaped: at least two rectangles each,
// the pillar adds a convex vertical edge at x = 7 mm, y = 5 mm). Inlet voxels on the x = 0 face.
lbm::LabelGrid l_shaped() {
  lbm::LabelGrid g({14, 10, 6}, 1e-3, lbm::kSolid);
  for (int k = 1; k <= 4; ++k)
    for (int j = 1; j <= 8; ++j)
      for (int i = 1; i <= 12; ++i)
        if (!(i >= 7 && j >= 5)) g.at(i, j, k) = lbm::kFluid;
  for (int k = 1; k <= 4; ++k)
    for (int j = 1; j <= 8; ++j) g.at(0, j, k) = lbm::inlet_label(0);
  return g;
}

struct Probe {
  double fz = 0, fx = 0, fy = 0;
  std::uint64_t contacts = 0;
};

Probe probe(dem::DemSystem& sys, const Vec3& x) {
  sys.particles().pos[0] = x;
  sys.particles().vel[0] = {0.01, 0.004, 0};
  sys.refresh();
  return {sys.particles().force[0].z, sys.particles().force[0].x, sys.particles().force[0].y,
          sys.counters().wall_contacts};
}

dem::DemSystem one_sphere(const lbm::LabelGrid& g, double r) {
  dem::DemConfig cfg;
  cfg.gravity = {};
  cfg.dt = 1e-6;
  cfg.threads = 1;
  dem::DemSystem sys(dem::MaterialTable({dem::thesis_sand()}, dem::thesis_wall()),
                     walls_from_labels(g), cfg);
  sys.add_particle({0.003, 0.003, 0.002}, {}, r);
  return sys;
}
}  // namespace

TEST_CASE("voxel walls: coplanar faces merge into rectangles, convex edge and corners found") {
  VoxelWallStats st;
  const auto walls = walls_from_labels(l_shaped(), &st);
  CHECK(st.faces > 0);
  CHECK(st.rectangles < st.faces / 10);
  CHECK(st.edges == 1);   // the pillar's vertical edge; everything else is concave
  CHECK(st.corners == 0);
  // No wall across the inlet: the x = 0 inlet voxels open to the outside.
  for (const auto& w : walls.primitives())
    if (w.kind == dem::WallKind::rect && w.axis == 0) CHECK(w.point.x > 0.5e-3);
}

TEST_CASE("a sphere sliding on a voxelized floor feels one flat wall") {
  const double r = 0.3e-3, gap = 0.29e-3;  // overlap 10 um
  auto sys = one_sphere(l_shaped(), r);
  const double z = 1e-3 + gap;
  const Probe ref = probe(sys, {1.5e-3, 2.5e-3, z});
  REQUIRE(ref.contacts == 1);
  REQUIRE(ref.fz > 0);
  // Along x across every voxel boundary (exactly on them too), then along y across the border
  // between the L's rectangles (y = 5 mm for x < 7 mm) and back.
  std::vector<Vec3> path;
  for (int s = 0; s <= 220; ++s) path.push_back({1.5e-3 + s * 0.05e-3, 2.5e-3, z});
  for (int s = 0; s <= 100; ++s) path.push_back({4.0e-3, 2.5e-3 + s * 0.05e-3, z});
  for (int s = 0; s <= 40; ++s) path.push_back({2.0e-3 + s * 0.1e-3, 5.0e-3, z});  // on the border
  for (const auto& x : path) {
    const Probe p = probe(sys, x);
    CHECK(p.contacts == 1);
    CHECK(std::abs(p.fz / ref.fz - 1) < 1e-9);
  }
}

TEST_CASE("rounding the pillar's convex edge is smooth: one contact, constant distance") {
  const double r = 0.3e-3, gap = 0.29e-3;
  auto sys = one_sphere(l_shaped(), r);
  // Along the pillar's -y face (y = 5 mm, x from 9 to 7 mm), around the vertical edge at
  // (7, 5) mm on a circle of radius `gap`, then along its -x face (x = 7 mm, y from 5 to 7 mm).
  const Probe ref = probe(sys, {9e-3, 5.0e-3 - gap, 2.5e-3});
  REQUIRE(ref.contacts == 1);
  const double fn = std::hypot(ref.fx, ref.fy);
  for (int s = 0; s <= 130; ++s) {
    Vec3 x;
    if (s < 20) x = {9e-3 - s * 0.1e-3, 5.0e-3 - gap, 2.5e-3};
    else if (s <= 110) {
      const double a = (s - 20) * std::numbers::pi / 180;
      x = {7e-3 - gap * std::sin(a), 5e-3 - gap * std::cos(a), 2.5e-3};
    } else x = {7e-3 - gap, 5e-3 + (s - 110) * 0.1e-3, 2.5e-3};
    const Probe p = probe(sys, x);
    CHECK(p.contacts == 1);
    CHECK(std::hypot(p.fx, p.fy) == doctest::Approx(fn).epsilon(1e-3));
  }
}
