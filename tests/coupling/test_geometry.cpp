// Voxel geometry from boxes: fluid cell counts and patch areas of the thesis networks are exact.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "coupling/driver/patches.hpp"
#include "coupling/geometry.hpp"

using namespace proppant;

TEST_CASE("planar slot at 1 mm has L*H*e/dx^3 fluid voxels and inlet/outlet of area H*e") {
  const double dx = 1e-3;
  auto g = geom::planar_slot(0.2, 0.1, 0.008, dx);
  CHECK(g.n == std::array<int, 3>{202, 10, 102});
  CHECK(g.count(lbm::kFluid) == 200u * 8u * 100u);
  CHECK(driver::find_patch(g, lbm::inlet_label(0)).voxels.size() == 800u);
  CHECK(driver::find_patch(g, lbm::outlet_label(0)).voxels.size() == 800u);
  CHECK(g.count(lbm::inlet_label(0)) == 800u);
  // The inlet is the voxel layer just before x = 0.
  CHECK(g.at(0, 1, 1) == lbm::inlet_label(0));
  CHECK(g.at(1, 1, 1) == lbm::kFluid);
  CHECK(g.at(0, 0, 1) == lbm::kSolid);
  CHECK(g.origin[0] == doctest::Approx(-dx));
}

TEST_CASE("T fracture: primary plus secondary with two wing outlets of area H*e") {
  const double dx = 1e-3;
  auto g = geom::t_fracture(0.2, 0.1, 0.008, 0.2, dx);
  CHECK(g.count(lbm::kFluid) == 200u * 8u * 100u + 8u * 408u * 100u);
  CHECK(driver::find_patch(g, lbm::inlet_label(0)).voxels.size() == 800u);
  CHECK(driver::find_patch(g, lbm::outlet_label(0)).voxels.size() == 800u);
  CHECK(driver::find_patch(g, lbm::outlet_label(1)).voxels.size() == 800u);
  CHECK(g.count(lbm::outlet_label(2)) == 0u);
  // Half-scale T at 1 mm: every length halved except e.
  auto h = geom::t_fracture(0.1, 0.05, 0.008, 0.1, dx);
  CHECK(h.count(lbm::kFluid) == 100u * 8u * 50u + 8u * 208u * 50u);
}

TEST_CASE("bypass swaps roles: inlet at a wing end, outlets at the other wing and the primary end") {
  auto g = geom::bypass_fracture(0.2, 0.1, 0.008, 0.2, 1e-3);
  CHECK(driver::find_patch(g, lbm::inlet_label(0)).voxels.size() == 800u);
  CHECK(driver::find_patch(g, lbm::outlet_label(0)).voxels.size() == 800u);
  CHECK(driver::find_patch(g, lbm::outlet_label(1)).voxels.size() == 800u);
}

TEST_CASE("a patch on a face covered by another fluid box is rejected") {
  auto boxes = geom::t_boxes(0.02, 0.01, 0.004, 0.02);
  std::vector<geom::Patch> p{{"bad", "primary", 0, +1, false}};
  CHECK_THROWS_WITH_AS(geom::build_label_grid(boxes, p, 1e-3),
                       doctest::Contains("is not on a boundary of the fluid"), geom::GeometryError);
}

TEST_CASE("boxes off the voxel lattice are rejected with the coordinate named") {
  std::vector<geom::Box> b{{"slot", {0, 0, 0}, {0.0105, 0.004, 0.01}}};
  CHECK_THROWS_WITH_AS(geom::build_label_grid(b, {}, 1e-3), doctest::Contains("max.x"),
                       geom::GeometryError);
}

TEST_CASE("label grid round-trips through .vti and raw files") {
  auto g = geom::t_fracture(0.02, 0.01, 0.004, 0.02, 1e-3);
  const auto dir = std::filesystem::temp_directory_path() / "proppant_test_geometry";
  std::filesystem::create_directories(dir);
  const std::string vti = (dir / "t.vti").string();
  geom::write_label_vti(vti, g);
  auto r = geom::read_label_vti(vti, "labels");
  CHECK(r.n == g.n);
  CHECK(r.dx == doctest::Approx(g.dx));
  CHECK(r.origin[1] == doctest::Approx(g.origin[1]));
  CHECK(r.label == g.label);
  const std::string raw = (dir / "t.raw").string();
  {
    std::ofstream f(raw, std::ios::binary);
    f.write(reinterpret_cast<const char*>(g.label.data()), static_cast<std::streamsize>(g.size()));
  }
  auto q = geom::read_label_raw(raw, g.n, g.dx, g.origin);
  CHECK(q.label == g.label);
  CHECK_THROWS_WITH_AS(geom::read_label_raw(raw, {g.n[0] + 1, g.n[1], g.n[2]}, g.dx, g.origin),
                       doctest::Contains("bytes but dims"), geom::GeometryError);
  CHECK_THROWS_WITH_AS(geom::read_label_vti(vti, "phase"), doctest::Contains("no array named 'phase'"),
                       geom::GeometryError);
  std::filesystem::remove_all(dir);
}
