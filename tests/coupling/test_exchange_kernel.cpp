// The smoothing kernel, solid-fraction deposition and interpolation (docs/coupling.md 2, 4).
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "coupling/exchange/deposition.hpp"
#include "coupling/exchange/interpolation.hpp"
#include "coupling/exchange/kernel.hpp"
#include "lbm/fluid_graph.hpp"
#include "lbm/labels.hpp"
#include "placed_grid.hpp"

using namespace proppant;
using namespace proppant::coupling::exchange;
using namespace exchange_test;

namespace {
// A slot: walls at y = 0 and y = ny-1 (one voxel each), fluid between, x and z open or periodic.
lbm::LabelGrid slot(int nx, int ny, int nz, double dx, bool periodic) {
  lbm::LabelGrid g({nx, ny, nz}, dx, lbm::kFluid);
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      g.at(i, 0, k) = lbm::kSolid;
      g.at(i, ny - 1, k) = lbm::kSolid;
    }
  g.periodic = {periodic, false, periodic};
  return g;
}

}  // namespace

TEST_CASE("kernel weights of a particle sum to one over fluid cells only") {
  auto p = place(slot(12, 10, 12, 1e-3, false));
  Stencil s;
  // Touching the wall at y = 1 mm (the first fluid layer starts there).
  REQUIRE(build_stencil(p.fc, {6e-3, 1.3e-3, 6e-3}, 2.5, s));
  double sum = 0;
  for (std::size_t k = 0; k < s.cell.size(); ++k) {
    CHECK(s.cell[k] >= 0);
    CHECK(s.weight[k] > 0);
    sum += s.weight[k];
    const auto gi = p.graph.grid_of_cell[s.cell[k]];
    CHECK(p.grid.label[gi] == lbm::kFluid);
  }
  CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
}

TEST_CASE("deposited solid volume equals the particles' volume to round-off (walls, grains larger than a cell)") {
  // 2 mm grains on 1 mm cells (case 6), 0.65 mm grains, and grains touching both walls.
  auto p = place(slot(20, 10, 16, 1e-3, false));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(1e-3, 19e-3), uy(1.0e-3, 9.0e-3), uz(1e-3, 15e-3);
  std::vector<std::array<double, 3>> pos;
  std::vector<double> h, vol;
  for (int i = 0; i < 300; ++i) {
    const double d = i % 3 == 0 ? 2e-3 : 0.65e-3;
    pos.push_back({ux(rng), uy(rng), uz(rng)});
    h.push_back(half_width_cells(d, 1e-3, 3.0, 1.0));
    vol.push_back(sphere_volume(d));
  }
  std::vector<Stencil> st;
  build_stencils(p.fc, pos, h, {}, st);
  std::vector<double> alpha(p.fc.n_fluid, 0.0);
  const auto r = deposit_solid_fraction(st, vol, 1e-9, alpha);
  CHECK(r.missed == 0);
  double total = 0;
  for (double a : alpha) total += a * 1e-9;
  double expect = 0;
  for (double v : vol) expect += v;
  CHECK(total == doctest::Approx(expect).epsilon(1e-13));
  CHECK(r.volume_deposited == doctest::Approx(expect).epsilon(1e-13));
}

TEST_CASE("a particle centred in a wall voxel still deposits its volume in the fluid") {
  auto p = place(slot(10, 8, 10, 1e-3, false));
  Stencil s;
  // Centre inside the wall layer y in [0, 1 mm): the support still reaches fluid cells.
  REQUIRE(build_stencil(p.fc, {5e-3, 0.5e-3, 5e-3}, 1.0, s));
  double sum = 0;
  for (double w : s.weight) sum += w;
  CHECK(sum == doctest::Approx(1.0).epsilon(1e-14));
}

TEST_CASE("a particle outside a non-periodic grid has an empty stencil and is counted as missed") {
  auto p = place(slot(8, 8, 8, 1e-3, false));
  std::vector<std::array<double, 3>> pos{{4e-3, 4e-3, 4e-3}, {1e6, 1e6, 1e6}};
  std::vector<double> h{1.5, 1.5}, vol{1e-10, 2e-10};
  std::vector<Stencil> st;
  build_stencils(p.fc, pos, h, {}, st);
  std::vector<double> alpha(p.fc.n_fluid);
  const auto r = deposit_solid_fraction(st, vol, 1e-9, alpha);
  CHECK(r.missed == 1);
  CHECK(r.volume_missed == doctest::Approx(2e-10));
  CHECK(r.volume_deposited == doctest::Approx(1e-10).epsilon(1e-13));
}

TEST_CASE("kernel wraps periodic axes: the same weights across the seam") {
  auto p = place(slot(8, 8, 8, 1.0, true));
  Stencil a, b;
  REQUIRE(build_stencil(p.fc, {0.2, 4.0, 4.0}, 2.0, a));
  REQUIRE(build_stencil(p.fc, {8.2, 4.0, 4.0}, 2.0, b));
  REQUIRE(a.cell.size() == b.cell.size());
  for (std::size_t k = 0; k < a.cell.size(); ++k) {
    CHECK(a.cell[k] == b.cell[k]);
    CHECK(a.weight[k] == doctest::Approx(b.weight[k]).epsilon(1e-12));
  }
}

TEST_CASE("interpolation reproduces constants exactly and linear fields to 0.022 cells at half-width 2") {
  // The cosine bell at cell centres sums to h for every offset (unit sum after normalization:
  // constants exact); its first moment is not zero, the centre of the weights lies within
  // 0.0211 cells of the point at h = 2 (computed over 100 offsets, docs/coupling.md 2.1).
  auto p = place(slot(16, 16, 16, 1.0, true));
  CellFields f;
  f.resize(p.fc.n_fluid);
  for (std::size_t c = 0; c < p.fc.n_fluid; ++c) {
    const auto gi = p.graph.grid_of_cell[c];
    const double x = gi % 16 + 0.5, y = (gi / 16) % 16 + 0.5;
    f.u[0][c] = 0.01 + 0.002 * x - 0.001 * y;
    f.u[1][c] = 0.02;
    f.rho[c] = 1.0 + 0.003 * x;
  }
  pressure_gradient(p.fc, f);
  Stencil s;
  REQUIRE(build_stencil(p.fc, {7.3, 8.6, 7.9}, 2.0, s));
  const auto r = interpolate(s, f);
  CHECK(r.u_f[1] == doctest::Approx(0.02).epsilon(1e-13));
  CHECK(std::abs(r.u_f[0] - (0.01 + 0.002 * 7.3 - 0.001 * 8.6)) < 0.022 * (0.002 + 0.001));
  CHECK(r.grad_p[0] == doctest::Approx(0.001).epsilon(1e-12));  // c_s^2 * 0.003, central difference
  CHECK(r.eps == doctest::Approx(1.0).epsilon(1e-14));
}

TEST_CASE("fluid fraction floor applies to the fluid equations only, not to the solid fraction") {
  std::vector<double> alpha{0.0, 0.5, 0.9, 1.4}, eps(4);
  fluid_fraction(alpha, 0.3, eps);
  CHECK(eps[0] == 1.0);
  CHECK(eps[1] == doctest::Approx(0.5));
  CHECK(eps[2] == doctest::Approx(0.3));
  CHECK(eps[3] == doctest::Approx(0.3));
  CHECK(alpha[3] == 1.4);
}
