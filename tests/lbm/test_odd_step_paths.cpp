// The AA odd step's address paths (lbm/stream_collide.hpp, docs/lbm.md): blocks whose 18
// directions are all consecutive take plain vector loads/stores inside the kernel, the others
// go through the out-of-line mixed-block helpers (plain or gather per direction).
// All must stream exactly as the per-cell addresses of FluidGraph say.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "lbm/collision.hpp"
#include "lbm/d3q19.hpp"
#include "lbm/equilibrium.hpp"
#include "lbm/fluid_graph.hpp"
#include "lbm/stream_collide.hpp"

using namespace proppant::lbm;

namespace {

std::size_t count_plain_blocks(const FluidGraph& fg) {
  std::size_t plain = 0;
  for (std::size_t b = 0; b < fg.n_pad / kLanes; ++b) {
    bool all = true;
    for (int q = 0; q < 18; ++q) all = all && fg.block_addr[b * 18 + q] != kGatherBlock;
    plain += all;
  }
  return plain;
}

// Largest difference between one BGK odd step of the kernel (run in two ranges, as two threads
// would, split at a mixed block) and a per-cell reference that reads f_q from addr[q] and writes
// f*_q to addr[opposite(q)].
double odd_step_error(const FluidGraph& fg) {
  const std::size_t np = fg.n_pad;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.03, 0.07);
  std::vector<double> f(kQ * np);
  for (auto& v : f) v = u(rng);
  const double omega = 1 / 0.7;
  std::vector<double> ref = f;
  for (std::size_t x = 0; x < fg.n_fluid; ++x) {
    double g[kQ], rho = 0, j[3] = {0, 0, 0};
    for (int q = 0; q < kQ; ++q) {
      g[q] = q == 0 ? f[x] : f[fg.addr[(q - 1) * np + x]];
      rho += g[q];
      for (int c = 0; c < 3; ++c) j[c] += kC[q][c] * g[q];
    }
    for (int q = 0; q < kQ; ++q) {
      const double feq = equilibrium<double>(q, rho, j[0] / rho, j[1] / rho, j[2] / rho);
      const double out = g[q] - omega * (g[q] - feq);
      ref[q == 0 ? x : fg.addr[(opposite(q) - 1) * np + x]] = out;
    }
  }
  KernelData<double> d;
  d.pop = population_arrays(f.data(), fg);
  d.rate.omega = omega;
  const std::size_t split = fg.mixed_blocks[fg.mixed_blocks.size() / 2] * kLanes;
  const auto odd = select_kernel<double, BGK>(Viscosity::Newtonian, ForceMode::None, false, true);
  odd(d, 0, split);
  odd(d, split, np);
  double worst = 0;
  for (int q = 0; q < kQ; ++q)
    for (std::size_t x = 0; x < fg.n_fluid; ++x)
      worst = std::max(worst, std::abs(f[q * np + x] - ref[q * np + x]));
  return worst;
}

void require_mixed_tables(const FluidGraph& fg) {
  // The kernel streams the mixed blocks after the plain ones, from this list.
  REQUIRE(fg.mixed_blocks.size() == fg.n_pad / kLanes - count_plain_blocks(fg));
  for (std::size_t m = 1; m < fg.mixed_blocks.size(); ++m) REQUIRE(fg.mixed_blocks[m - 1] < fg.mixed_blocks[m]);
  REQUIRE(fg.mixed_addr.size() == fg.mixed_blocks.size() * 18 * kLanes);
}

}  // namespace

TEST_CASE("odd step: every block path streams as the per-cell addresses say (BGK)") {
  // 24 x 8 x 8, periodic in x and y, walls below and above: the middle block of each row is
  // all-consecutive, the blocks at the x wrap gather, the wall layers bounce back in place.
  LabelGrid grid({24, 8, 8}, 1.0, kFluid);
  grid.periodic = {true, true, false};
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 24; ++i) {
      grid.at(i, j, 0) = kSolid;
      grid.at(i, j, 7) = kSolid;
    }
  const FluidGraph fg = build_fluid_graph(grid);
  const std::size_t plain = count_plain_blocks(fg);
  REQUIRE(plain > 0);
  REQUIRE(plain < fg.n_pad / kLanes);
  require_mixed_tables(fg);
  REQUIRE(fg.n_gather_dirs > 0);
  CHECK(odd_step_error(fg) < 1e-15);
}

TEST_CASE("odd step: rows ended by walls stream as the per-cell addresses say (BGK)") {
  // 10 x 6 x 6, walls at i = 0 and i = 9, periodic in y and z, numbered x fastest: every fluid
  // row is one 8-cell block (as the thesis T's wings in that order), whose x directions bounce
  // back in place on one lane and stream from the neighbours on the other seven, so every block
  // is mixed.
  LabelGrid grid({10, 6, 6}, 1.0, kFluid);
  grid.periodic = {false, true, true};
  for (int k = 0; k < 6; ++k)
    for (int j = 0; j < 6; ++j) {
      grid.at(0, j, k) = kSolid;
      grid.at(9, j, k) = kSolid;
    }
  const FluidGraph fg = build_fluid_graph(grid, CellOrder::Scan);
  REQUIRE(fg.n_fluid == 8 * 6 * 6);
  require_mixed_tables(fg);
  REQUIRE(fg.mixed_blocks.size() == fg.n_fluid / kLanes);
  REQUIRE(fg.n_gather_dirs > 0);
  CHECK(odd_step_error(fg) < 1e-15);
}
