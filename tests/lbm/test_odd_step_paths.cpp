// The AA odd step's address paths (lbm/stream_collide.hpp, docs/lbm.md): blocks whose 18
// directions are all consecutive take plain vector loads/stores inside the kernel, the others
// go through the out-of-line mixed-block helpers (plain or gather per direction). Both must
// stream exactly as the per-cell addresses of FluidGraph say.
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
  const std::size_t np = fg.n_pad, nblocks = np / kLanes;
  std::size_t fast = 0;
  for (std::size_t b = 0; b < nblocks; ++b) {
    bool all = true;
    for (int q = 0; q < 18; ++q) all = all && fg.block_addr[b * 18 + q] != kGatherBlock;
    fast += all;
  }
  REQUIRE(fast > 0);
  REQUIRE(fast < nblocks);
  // The kernel streams the mixed blocks after the plain ones, from this list.
  REQUIRE(fg.mixed_blocks.size() == nblocks - fast);
  for (std::size_t m = 1; m < fg.mixed_blocks.size(); ++m) REQUIRE(fg.mixed_blocks[m - 1] < fg.mixed_blocks[m]);
  REQUIRE(fg.mixed_addr.size() == fg.mixed_blocks.size() * 18 * kLanes);

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.03, 0.07);
  std::vector<double> f(kQ * np);
  for (auto& v : f) v = u(rng);
  const double omega = 1 / 0.7;
  // Reference: per cell, read f_q from addr[q], BGK, write f*_q to addr[opposite(q)].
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
  d.f = f.data();
  d.addr = fg.addr.data();
  d.block_addr = fg.block_addr.data();
  d.mixed_blocks = fg.mixed_blocks.data();
  d.mixed_addr = fg.mixed_addr.data();
  d.n_mixed = fg.mixed_blocks.size();
  d.np = np;
  d.omega = omega;
  // In two ranges, as two threads would, split at a mixed block (each range must find its own
  // part of the mixed list).
  const std::size_t split = fg.mixed_blocks[fg.mixed_blocks.size() / 2] * kLanes;
  const auto odd = select_kernel<double, BGK>(Viscosity::Newtonian, ForceMode::None, false, true);
  odd(d, 0, split);
  odd(d, split, np);
  double worst = 0;
  for (int q = 0; q < kQ; ++q)
    for (std::size_t x = 0; x < fg.n_fluid; ++x)
      worst = std::max(worst, std::abs(f[q * np + x] - ref[q * np + x]));
  CHECK(worst < 1e-15);
}
