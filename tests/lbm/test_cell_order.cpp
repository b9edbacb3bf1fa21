// Numbering of the fluid cells (lbm/fluid_graph.hpp CellOrder): along each cell's longest fluid
// run, so that a T's wings (thin in x, long in y) stream along y with plain vector loads. The
// order is a memory layout only: every cell's update is local, so a flow through a T with
// inlet, outlets, power law and both AA parities gives the same fields, bit for bit.
#include <doctest/doctest.h>

#include <cstddef>

#include "lbm/solver.hpp"

using namespace proppant::lbm;

namespace {

// A small T in the voxel convention of the case files: primary along x (6 cells across in y,
// 8 high), inlet on its x- face, a secondary slot along y (6 cells in x) at its far end, whose
// two ends are outlets; one solid voxel layer around everything.
LabelGrid six_cell_t() {
  const int e = 6, h = 8, lp = 40, w = 30;  // aperture, height, primary length, half-wing
  const int nx = lp + e + 2, ny = 2 * w + e + 2, nz = h + 2;
  LabelGrid g({nx, ny, nz}, 1.0, kSolid);
  for (int k = 1; k <= h; ++k) {
    for (int i = 1; i <= lp; ++i)
      for (int j = w + 1; j <= w + e; ++j) g.at(i, j, k) = kFluid;
    for (int i = lp + 1; i <= lp + e; ++i)
      for (int j = 1; j <= 2 * w + e; ++j) g.at(i, j, k) = kFluid;
    for (int j = w + 1; j <= w + e; ++j) g.at(0, j, k) = inlet_label(0);
    for (int i = lp + 1; i <= lp + e; ++i) {
      g.at(i, 0, k) = outlet_label(0);
      g.at(i, ny - 1, k) = outlet_label(1);
    }
  }
  return g;
}

SolverConfig power_law_trt(CellOrder order) {
  SolverConfig cfg;
  cfg.collision = Collision::TRT;
  cfg.power_law = true;
  cfg.power_law_params = {0.02, 0.727, 2e-3, 0.2};
  cfg.cell_order = order;
  return cfg;
}

}  // namespace

TEST_CASE("cell order: a T's wings are numbered along their length, so few blocks gather") {
  const LabelGrid g = six_cell_t();
  const FluidGraph scan = build_fluid_graph(g, CellOrder::Scan);
  const FluidGraph runs = build_fluid_graph(g, CellOrder::LongestRun);
  REQUIRE(runs.n_fluid == scan.n_fluid);
  // Every fluid voxel numbered once.
  std::size_t mapped = 0;
  for (std::size_t gi = 0; gi < g.size(); ++gi)
    if (runs.cell_of_grid[gi] >= 0) {
      ++mapped;
      CHECK(runs.grid_of_cell[static_cast<std::size_t>(runs.cell_of_grid[gi])] == gi);
    }
  CHECK(mapped == runs.n_fluid);
  const double blocks = static_cast<double>(runs.n_pad) / kLanes;
  const double mixed_scan = scan.mixed_blocks.size() / blocks, mixed_runs = runs.mixed_blocks.size() / blocks;
  MESSAGE("mixed blocks: scan " << mixed_scan << ", longest run " << mixed_runs);
  // x-fastest: each wing row is 6 cells, so every wing block mixes two rows.
  CHECK(mixed_scan > 0.6);
  CHECK(mixed_runs < 0.5 * mixed_scan);
}

TEST_CASE("cell order: the fields of a power-law flow through a T do not depend on the numbering") {
  const LabelGrid g = six_cell_t();
  Solver<double> a(g, power_law_trt(CellOrder::Scan)), b(g, power_law_trt(CellOrder::LongestRun));
  for (Solver<double>* s : {&a, &b}) {
    s->set_inlet_velocity(0, {0.05, 0, 0});
    s->set_outlet_density(0, 1.0);
    s->set_outlet_density(1, 1.0);
    s->initialize_uniform();
    s->run(151);  // odd: ends on the other parity than it started
  }
  REQUIRE(a.check().ok);
  std::size_t differ = 0;
  double speed = 0;
  for (std::size_t gi = 0; gi < g.size(); ++gi) {
    const auto ca = a.cell_of(gi), cb = b.cell_of(gi);
    REQUIRE((ca < 0) == (cb < 0));
    if (ca < 0) continue;
    const CellState sa = a.cell_state(static_cast<std::size_t>(ca));
    const CellState sb = b.cell_state(static_cast<std::size_t>(cb));
    differ += sa.rho != sb.rho || sa.u != sb.u || sa.tau != sb.tau;
    speed = std::max(speed, std::abs(sa.u[1]));
  }
  CHECK(speed > 1e-3);  // the flow has turned into the wings
  CHECK(differ == 0);
}
