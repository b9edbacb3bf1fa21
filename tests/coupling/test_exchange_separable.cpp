// The separable exchange scheme (docs/coupling.md section 6.2): conservation, walls, adjoint
// interpolation, independence of the thread count.
#include <doctest/doctest.h>
#include <omp.h>

#include <cmath>
#include <numbers>
#include <random>

#include "coupling/exchange/separable.hpp"
#include "lbm/fluid_graph.hpp"
#include "lbm/labels.hpp"
#include "placed_grid.hpp"

using namespace proppant;
using namespace proppant::coupling::exchange;
using namespace exchange_test;

namespace {
// A closed box: one wall voxel on every face, plus an inner solid pillar, so the fluid has
// walls, edges, corners and a concave corner where the pillar meets the floor.
lbm::LabelGrid closed_box(int nx, int ny, int nz, double dx) {
  lbm::LabelGrid g({nx, ny, nz}, dx, lbm::kFluid);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const bool face = i == 0 || j == 0 || k == 0 || i == nx - 1 || j == ny - 1 || k == nz - 1;
        const bool pillar = i >= nx / 2 && i < nx / 2 + 2 && j >= 3 && j < 5;
        if (face || pillar) g.at(i, j, k) = lbm::kSolid;
      }
  return g;
}

// Grains of 0.65 mm and 2 mm (larger than the 1 mm cell) scattered over the whole box including
// the wall voxels' inside, corners and the pillar; half-widths 3 d (2 and 6 cells) and 1 cell.
struct Scatter {
  std::vector<std::array<double, 3>> pos;
  std::vector<double> h, vol;
};
Scatter scatter(const Placed& p, int count, unsigned seed) {
  Scatter s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ux(0.0, p.fc.n[0] * 1e-3), uy(0.0, p.fc.n[1] * 1e-3), uz(0.0, p.fc.n[2] * 1e-3);
  for (int i = 0; i < count; ++i) {
    const double d = i % 3 == 0 ? 2e-3 : 0.65e-3;
    if (i % 7 == 0) {  // a corner of the fluid, 0.2 mm from two or three walls
      s.pos.push_back({1.2e-3, 1.2e-3, (i % 2 ? 1.2e-3 : (p.fc.n[2] - 1.2) * 1e-3)});
    } else {
      s.pos.push_back({ux(rng), uy(rng), uz(rng)});
    }
    s.h.push_back(i % 5 == 0 ? 1.0 : 3.0 * d / 1e-3);
    s.vol.push_back(sphere_volume(d));
  }
  return s;
}

std::vector<double> deposit_volume(SeparableExchange& ex, const Placed& p, const Scatter& s) {
  std::vector<double> v(s.vol.size());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = ex.empty(i) ? 0.0 : s.vol[i] / 1e-9;
  return deposit_field(ex, v, p.fc.n_fluid);
}
}  // namespace

TEST_CASE("separable deposition: volume conserved to 1e-12 with walls, corners and grains larger than a cell") {
  auto p = place(closed_box(20, 9, 14, 1e-3));
  const auto s = scatter(p, 400, 3);
  SeparableExchange ex;
  ex.set_grid(p.fc);
  ex.set_particles(s.pos, s.h, {});
  const auto alpha = deposit_volume(ex, p, s);
  double total = 0, expect = 0;
  std::size_t missed = 0;
  for (double a : alpha) total += a * 1e-9;
  for (std::size_t i = 0; i < s.vol.size(); ++i) {
    if (ex.empty(i)) ++missed;
    else expect += s.vol[i];
  }
  // Every grain finds fluid: those centred in the wall voxels or the pillar go to the nearest
  // fluid cell.
  CHECK(missed == 0);
  CHECK(std::abs(total / expect - 1) <= 1e-12);
  // Nothing negative; the output holds only fluid cells, so nothing can sit in a solid one.
  for (double a : alpha) CHECK(a >= 0);
}

TEST_CASE("separable deposition: a grain in a corner keeps its volume in the fluid cells near it") {
  auto p = place(closed_box(12, 9, 12, 1e-3));
  // 2 mm grain at the corner of the fluid (centre 1 mm from three walls), half-width 6 cells.
  Scatter s;
  s.pos = {{2e-3, 2e-3, 2e-3}};
  s.h = {6.0};
  s.vol = {sphere_volume(2e-3)};
  SeparableExchange ex;
  ex.set_grid(p.fc);
  ex.set_particles(s.pos, s.h, {});
  const auto alpha = deposit_volume(ex, p, s);
  double total = 0;
  for (std::size_t c = 0; c < alpha.size(); ++c) {
    total += alpha[c] * 1e-9;
    const auto gi = p.graph.grid_of_cell[c];
    const int i = static_cast<int>(gi % 12), j = static_cast<int>((gi / 12) % 9), k = static_cast<int>(gi / 108);
    // The bell's reach: 5 cells around the trilinear corners (cells 1 and 2 per axis).
    if (i > 7 || j > 7 || k > 7) CHECK(alpha[c] == 0.0);
  }
  CHECK(std::abs(total / s.vol[0] - 1) <= 1e-12);
}

TEST_CASE("separable deposition: a particle outside a closed grid is empty, a skipped one too") {
  auto p = place(closed_box(10, 9, 10, 1e-3));
  std::vector<std::array<double, 3>> pos{{5e-3, 2e-3, 5e-3}, {1, 1, 1}, {5e-3, 6e-3, 5e-3}};
  std::vector<double> h{2, 2, 2};
  std::vector<unsigned char> skip{0, 0, 1};
  SeparableExchange ex;
  ex.set_grid(p.fc);
  ex.set_particles(pos, h, skip);
  CHECK(!ex.empty(0));
  CHECK(ex.empty(1));
  CHECK(ex.empty(2));
}

TEST_CASE("separable interpolation is the adjoint of the deposition; constants are read exactly") {
  auto p = place(closed_box(20, 9, 14, 1e-3));
  const auto s = scatter(p, 200, 5);
  SeparableExchange ex;
  ex.set_grid(p.fc);
  ex.set_particles(s.pos, s.h, {});
  const std::size_t np = s.pos.size(), nc = p.fc.n_fluid;
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> q(np), f(nc), one(nc, 1.0), dep(nc, 0.0), at(np), at_one(np);
  for (auto& v : q) v = U(rng);
  for (auto& v : f) v = U(rng);
  {
    const std::span<const double> in[1] = {q};
    const std::span<double> out[1] = {dep};
    ex.deposit(in, out);
  }
  {
    const std::span<const double> in[2] = {f, one};
    const std::span<double> out[2] = {at, at_one};
    ex.interpolate(in, out);
  }
  // sum_c f(c) (W q)(c) = sum_p q_p (W^T f)(p): the momentum the fluid receives through the
  // deposition is weighted exactly as the velocities the particles read.
  double lhs = 0, rhs = 0, mag = 0;
  for (std::size_t c = 0; c < nc; ++c) {
    lhs += f[c] * dep[c];
    mag += std::abs(f[c] * dep[c]);
  }
  for (std::size_t i = 0; i < np; ++i) rhs += q[i] * at[i];
  CHECK(std::abs(lhs - rhs) <= 1e-13 * mag);
  for (std::size_t i = 0; i < np; ++i) CHECK(std::abs(at_one[i] - 1.0) <= 1e-14);
}

TEST_CASE("separable momentum spreading: the sum deposited equals the sum handed in, to round-off") {
  auto p = place(closed_box(20, 9, 14, 1e-3));
  const auto s = scatter(p, 300, 8);
  SeparableExchange ex;
  ex.set_grid(p.fc);
  ex.set_particles(s.pos, s.h, {});
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> U(-1e-6, 1e-6);
  std::vector<std::vector<double>> F(3, std::vector<double>(s.pos.size()));
  std::vector<std::vector<double>> out(3, std::vector<double>(p.fc.n_fluid, 0.0));
  double in_sum[3] = {0, 0, 0}, mag[3] = {0, 0, 0};
  for (int a = 0; a < 3; ++a)
    for (std::size_t i = 0; i < s.pos.size(); ++i) {
      F[a][i] = U(rng);
      in_sum[a] += F[a][i];
      mag[a] += std::abs(F[a][i]);
    }
  const std::span<const double> in[3] = {F[0], F[1], F[2]};
  const std::span<double> o[3] = {out[0], out[1], out[2]};
  const auto t = ex.deposit(in, o);
  for (int a = 0; a < 3; ++a) {
    double cells = 0;
    for (double v : out[a]) cells += v;
    CHECK(std::abs(cells - in_sum[a]) <= 1e-13 * mag[a]);
    CHECK(std::abs(t[a] - cells) <= 1e-13 * mag[a]);  // the returned total, summed in region order
  }
}

TEST_CASE("separable deposition and interpolation give identical results on 1 and 2 threads") {
  // Large enough (40 x 24 x 40 cells, all near particles) for the passes to run threaded.
  auto p = place(closed_box(40, 24, 40, 1e-3));
  const auto s = scatter(p, 4000, 4);
  std::vector<double> f(p.fc.n_fluid);
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  for (auto& v : f) v = U(rng);
  const auto run = [&](int threads) {
    omp_set_num_threads(threads);
    SeparableExchange ex;
    ex.set_grid(p.fc);
    ex.set_particles(s.pos, s.h, {});
    auto alpha = deposit_volume(ex, p, s);
    std::vector<double> at(s.pos.size());
    const std::span<const double> in[1] = {f};
    const std::span<double> out[1] = {at};
    ex.interpolate(in, out);
    alpha.insert(alpha.end(), at.begin(), at.end());
    return alpha;
  };
  const int before = omp_get_max_threads();
  const auto one = run(1), two = run(2);
  omp_set_num_threads(before);
  REQUIRE(one.size() == two.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < one.size(); ++i) differ += one[i] != two[i];
  CHECK(differ == 0);
}

TEST_CASE("separable scheme on a periodic grid: a uniform lattice of grains deposits a uniform fraction") {
  // One grain per cell centre on a fully periodic 8^3 grid: the trilinear step puts each on its
  // own cell, and every line normalization is the same constant, so alpha_s is uniform.
  lbm::LabelGrid g({8, 8, 8}, 1e-3, lbm::kFluid);
  g.periodic = {true, true, true};
  auto p = place(std::move(g));
  Scatter s;
  for (int k = 0; k < 8; ++k)
    for (int j = 0; j < 8; ++j)
      for (int i = 0; i < 8; ++i) {
        s.pos.push_back({(i + 0.5) * 1e-3, (j + 0.5) * 1e-3, (k + 0.5) * 1e-3});
        s.h.push_back(4.3);
        s.vol.push_back(0.4e-9);
      }
  SeparableExchange ex;
  ex.set_grid(p.fc);
  ex.set_particles(s.pos, s.h, {});
  const auto alpha = deposit_volume(ex, p, s);
  for (double a : alpha) CHECK(a == doctest::Approx(0.4).epsilon(1e-13));
}
