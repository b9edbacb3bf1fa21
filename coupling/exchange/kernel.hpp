#pragma once
// The one smoothing kernel of the coupling (docs/coupling.md section 2): particle volume and
// the reaction of the fluid forces are spread onto the fluid cells with it, and the fluid
// fields are interpolated at the particles with the same weights.
//
// Kernel: separable cosine bell of half-width h (lattice units, per axis),
//   w(x) = prod_a (1 + cos(pi r_a / h)) / 2  for |r_a| < h,  r = x - (cell centre),
// h = max(kernel_width * d / dx, min_half_width_cells). The weights of one particle are
// evaluated at the centres of the fluid cells in its support and divided by their sum, so they
// sum to 1 over fluid cells only: nothing lands in solid cells and the deposited volume equals
// the particle's volume to round-off, also for a grain larger than a cell (h then spans several
// cells) and next to walls (renormalization). Periodic axes of the grid wrap. The coupler hands
// the kernel its support (exchange/support.hpp): the fluid cells bounded also by the DEM's
// planes, with the axes those cut no longer wrapped (docs/coupling.md 2.1). If the support
// holds no fluid cell (a particle inside a wall voxel), the support is doubled up to 3 times;
// a particle that still finds none, or lies outside the grid, has an empty stencil and is
// counted by the caller.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "lbm/labels.hpp"

namespace proppant::coupling::exchange {

// What the kernel needs of the fluid grid: dimensions, placement, periodicity and the map from
// voxel to fluid cell (lbm::FluidGraph::cell_of_grid, -1 for non-fluid voxels).
struct FluidCells {
  std::array<int, 3> n{0, 0, 0};
  double dx = 1;
  std::array<double, 3> origin{0, 0, 0};
  std::array<bool, 3> periodic{false, false, false};
  std::span<const std::int32_t> cell_of_grid;
  std::size_t n_fluid = 0;

  static FluidCells of(const lbm::LabelGrid& grid, std::span<const std::int32_t> cell_of_grid,
                       std::size_t n_fluid);
};

// The fluid cells of one particle's support and their normalized weights (sum 1).
struct Stencil {
  std::vector<std::int32_t> cell;
  std::vector<double> weight;
  void clear() { cell.clear(); weight.clear(); }
  bool empty() const { return cell.empty(); }
};

// Per-axis cosine-bell weight of a distance r (cells) at half-width h (cells).
double bell(double r, double h);

// Half-width in cells of a particle of diameter d (m): max(kernel_width d / dx, min_cells).
double half_width_cells(double d, double dx, double kernel_width, double min_cells);

// Fills `out` with the stencil of a point x (SI position) of half-width h (cells). Returns false
// (and leaves `out` empty) if no fluid cell is found.
bool build_stencil(const FluidCells& fc, const std::array<double, 3>& x, double h, Stencil& out);

}  // namespace proppant::coupling::exchange
