// The kernel's support bounded by the DEM's planes (docs/coupling.md 2.1, exchange/support.hpp):
// a particle next to a DEM plane in open fluid deposits nothing behind it and its weights sum to
// one, with both schemes; a periodic axis a DEM plane cuts is not wrapped. The coupler with the
// DEM's planes: tests/coupling/test_coupler.cpp.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "coupling/exchange/kernel.hpp"
#include "coupling/exchange/separable.hpp"
#include "coupling/exchange/support.hpp"
#include "dem/walls.hpp"
#include "lbm/labels.hpp"
#include "placed_grid.hpp"

using namespace proppant;
using namespace proppant::coupling::exchange;
using namespace exchange_test;

namespace {
constexpr double kSupportDx = 1e-3;
constexpr int kSupportN = 12;

// Open fluid, periodic on every axis: only the DEM's planes bound the support.
Placed open_periodic_box() {
  lbm::LabelGrid g({kSupportN, kSupportN, kSupportN}, kSupportDx, lbm::kFluid);
  g.periodic = {true, true, true};
  return place(std::move(g));
}

// A distributor at z = 2 mm (normal +z) and a side wall at x = 0 (normal +x).
std::vector<SupportPlane> distributor_and_side_wall() {
  return {{{0, 0, 2 * kSupportDx}, {0, 0, 1}}, {{0, 0, 0}, {1, 0, 0}}};
}

struct CellIjk {
  int i, j, k;
};
CellIjk cell_ijk(const Placed& p, std::int32_t cell) {
  const auto g = p.graph.grid_of_cell[static_cast<std::size_t>(cell)];
  return {static_cast<int>(g % kSupportN), static_cast<int>((g / kSupportN) % kSupportN), static_cast<int>(g / (kSupportN * kSupportN))};
}

// The separable scheme's weights of one particle: its deposit of 1.
std::vector<double> separable_weights_of(const FluidCells& fc, const std::array<double, 3>& x, double h) {
  SeparableExchange ex;
  ex.set_grid(fc);
  const std::vector<std::array<double, 3>> pos{x};
  const std::vector<double> hw{h};
  ex.set_particles(pos, hw, {});
  REQUIRE(!ex.empty(0));
  const std::vector<double> one{1.0};
  return deposit_field(ex, one, fc.n_fluid);
}
}  // namespace

TEST_CASE("kernel support: DEM planes exclude the cells behind them and stop the wrap of the axes they cut") {
  auto p = open_periodic_box();
  std::vector<std::int32_t> storage;
  const auto planes = distributor_and_side_wall();
  const FluidCells s = kernel_support(p.fc, planes, storage);
  CHECK(!s.periodic[0]);  // the side wall at x = 0 cuts x
  CHECK(s.periodic[1]);
  CHECK(!s.periodic[2]);  // the distributor cuts z
  std::size_t excluded = 0;
  for (std::size_t g = 0; g < s.cell_of_grid.size(); ++g) {
    const int k = static_cast<int>(g / (kSupportN * kSupportN));
    CHECK((s.cell_of_grid[g] < 0) == (k < 2));  // centres at 0.5 and 1.5 mm lie behind z = 2 mm
    excluded += s.cell_of_grid[g] < 0;
  }
  CHECK(excluded == 2u * kSupportN * kSupportN);
  CHECK(s.n_fluid == p.fc.n_fluid);  // excluded cells remain fluid cells of the LBM

  // Without planes the support is the fluid grid itself.
  std::vector<std::int32_t> none;
  const FluidCells same = kernel_support(p.fc, {}, none);
  CHECK(none.empty());
  CHECK(same.cell_of_grid.data() == p.fc.cell_of_grid.data());
  CHECK(same.periodic == p.fc.periodic);

  // A tilted plane excludes by its half-space alone and leaves the wrap alone.
  std::vector<std::int32_t> tilted_map;
  const std::vector<SupportPlane> tilted{{{6 * kSupportDx, 0, 6 * kSupportDx}, {1, 0, 1}}};
  const FluidCells t = kernel_support(p.fc, tilted, tilted_map);
  CHECK(t.periodic == p.fc.periodic);
  for (std::size_t g = 0; g < t.cell_of_grid.size(); ++g) {
    const double x = (g % kSupportN + 0.5) * kSupportDx, z = (g / (kSupportN * kSupportN) + 0.5) * kSupportDx;
    CHECK((t.cell_of_grid[g] < 0) == (x - 6 * kSupportDx + z - 6 * kSupportDx < 0));
  }

  const std::vector<SupportPlane> bad{{{0, 0, 0}, {0, 0, 0}}};
  CHECK_THROWS_AS(kernel_support(p.fc, bad, storage), std::invalid_argument);
}

TEST_CASE("kernel support: the DEM's infinite planes, not the voxel walls' rectangles") {
  dem::WallSet walls;
  walls.add_box_container({0, 0, 0}, {0.02, 0.004, 0.01});
  walls.add_plane({0, 0, 0.002}, {0, 0, 2});
  const auto planes = support_planes(walls);
  REQUIRE(planes.size() == 1);
  CHECK(planes[0].point[2] == 0.002);
  CHECK(planes[0].normal[2] == doctest::Approx(1.0));
}

TEST_CASE("pair kernel next to a DEM plane in open fluid: nothing behind the plane, weights sum to one, no wrap across it") {
  auto p = open_periodic_box();
  std::vector<std::int32_t> storage;
  const auto planes = distributor_and_side_wall();
  const FluidCells s = kernel_support(p.fc, planes, storage);
  const double h = 2.5;
  // A grain resting on the distributor, next to the side wall.
  const std::array<double, 3> x{0.3 * kSupportDx, 6 * kSupportDx, 2.3 * kSupportDx};
  Stencil free, bounded;
  REQUIRE(build_stencil(p.fc, x, h, free));
  REQUIRE(build_stencil(s, x, h, bounded));
  // Unbounded, the bell reaches below the distributor and wraps to the far side of the wall.
  bool below = false, wrapped = false;
  for (auto c : free.cell) {
    below = below || cell_ijk(p, c).k < 2;
    wrapped = wrapped || cell_ijk(p, c).i >= kSupportN / 2;
  }
  CHECK(below);
  CHECK(wrapped);
  double sum = 0;
  for (std::size_t m = 0; m < bounded.cell.size(); ++m) {
    const CellIjk q = cell_ijk(p, bounded.cell[m]);
    CHECK(q.k >= 2);
    CHECK(q.i < kSupportN / 2);
    sum += bounded.weight[m];
  }
  CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
}

TEST_CASE("separable scheme next to a DEM plane in open fluid: nothing behind the plane, weights sum to one, no wrap across it") {
  auto p = open_periodic_box();
  std::vector<std::int32_t> storage;
  const auto planes = distributor_and_side_wall();
  const FluidCells s = kernel_support(p.fc, planes, storage);
  const std::array<double, 3> x{0.3 * kSupportDx, 6 * kSupportDx, 2.3 * kSupportDx};
  for (double h : {1.0, 2.5}) {
    CAPTURE(h);
    const auto free = separable_weights_of(p.fc, x, h);
    const auto w = separable_weights_of(s, x, h);
    double below_free = 0, wrapped_free = 0, sum = 0;
    for (std::size_t c = 0; c < w.size(); ++c) {
      const CellIjk q = cell_ijk(p, static_cast<std::int32_t>(c));
      if (q.k < 2) {
        below_free += free[c];
        CHECK(w[c] == 0.0);
      }
      if (q.i >= kSupportN / 2) {
        wrapped_free += free[c];
        CHECK(w[c] == 0.0);
      }
      sum += w[c];
    }
    CHECK(below_free > 0.05);   // what the plane keeps out
    CHECK(wrapped_free > 0.05);
    CHECK(sum == doctest::Approx(1.0).epsilon(1e-13));

    // The adjoint: a field that is 1 behind the planes and 0 in front is not read, and a
    // constant is read exactly.
    SeparableExchange ex;
    ex.set_grid(s);
    const std::vector<std::array<double, 3>> pos{x};
    const std::vector<double> hw{h};
    ex.set_particles(pos, hw, {});
    std::vector<double> behind(p.fc.n_fluid, 0.0), one(p.fc.n_fluid, 1.0), r0(1), r1(1);
    for (std::size_t c = 0; c < behind.size(); ++c) {
      const CellIjk q = cell_ijk(p, static_cast<std::int32_t>(c));
      behind[c] = q.k < 2 || q.i >= kSupportN / 2 ? 1.0 : 0.0;
    }
    const std::span<const double> f[2] = {behind, one};
    const std::span<double> o[2] = {r0, r1};
    ex.interpolate(f, o);
    CHECK(r0[0] == 0.0);
    CHECK(r1[0] == doctest::Approx(1.0).epsilon(1e-13));
  }
}

