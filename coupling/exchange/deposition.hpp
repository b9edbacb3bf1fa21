#pragma once
// Solid fraction per fluid cell from particle volumes (docs/coupling.md section 2), the fluid
// fraction handed to the fluid equations with its floor, and the spreading of particle
// reactions as a force density -- all with the stencils of exchange/kernel.hpp.
//
// alpha_s(c) = sum_p V_p w_p(c) / dx^3. A coarse-grained parcel of diameter cg d deposits its
// own volume (cg^3 grains). Floor for the fluid equations: the Guo-Zhao equilibrium divides by
// eps, and a cell whose deposited alpha_s exceeds the packing limit (a bed pressed against a
// wall, where renormalization concentrates the weights) would make the fluid equations stiff
// or meaningless; eps_fluid = max(1 - alpha_s, eps_min_fluid). The solid fraction itself is
// kept unfloored (monitors, the conservation check).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "coupling/exchange/kernel.hpp"

namespace proppant::coupling::exchange {

struct DepositResult {
  double volume_particles = 0;   // sum of the volumes handed in, m^3
  double volume_deposited = 0;   // sum over the stencils of V_p * sum(weights), m^3 (equal to round-off)
  std::size_t missed = 0;        // particles with an empty stencil (outside the grid, in walls, parked)
  double volume_missed = 0;      // their volume, m^3
};

// Stencils of every particle (x: SI centres, h: half-width in cells per particle; skip[i] != 0
// gives particle i an empty stencil). stencils is resized to pos.size().
void build_stencils(const FluidCells& fc, std::span<const std::array<double, 3>> pos,
                    std::span<const double> half_width, std::span<const unsigned char> skip,
                    std::vector<Stencil>& stencils);

// The distinct cells of the stencils, in the order they first appear (particle by particle):
// the only cells a deposition writes or an interpolation reads. mark (length n_fluid) is all
// zero on entry and on return.
void stencil_cells(std::span<const Stencil> stencils, std::span<unsigned char> mark, std::vector<std::int32_t>& cells);

// alpha_s (length n_fluid) is overwritten with sum_p V_p w_p(c) / cell_volume.
DepositResult deposit_solid_fraction(std::span<const Stencil> stencils, std::span<const double> volume,
                                     double cell_volume, std::span<double> alpha_s);
// The same when alpha_s is known to be zero outside `nonzero` (the cells of the last
// deposition): only those are reset, so a step costs the particles' cells, not the grid's.
DepositResult deposit_solid_fraction(std::span<const Stencil> stencils, std::span<const double> volume,
                                     double cell_volume, std::span<double> alpha_s,
                                     std::span<const std::int32_t> nonzero);

// eps = max(1 - alpha_s, eps_min) per cell; the second form only at the listed cells.
void fluid_fraction(std::span<const double> alpha_s, double eps_min, std::span<double> eps);
void fluid_fraction(std::span<const double> alpha_s, double eps_min, std::span<double> eps,
                    std::span<const std::int32_t> cells);

// Adds sum_p value_p w_p(c) * scale to field[axis][c] for each axis: spreads per-particle
// vectors (reaction forces) onto the cells. Returns sum_p value_p * scale * sum(weights) per
// axis (equal to the total handed in when every stencil is non-empty).
std::array<double, 3> spread_vectors(std::span<const Stencil> stencils,
                                     std::span<const std::array<double, 3>> value, double scale,
                                     std::array<std::span<double>, 3> field);

// deposit_solid_fraction and spread_vectors in one pass over the stencils, into one array
// interleaved per cell (alpha_s, then the three field components: acc[4 c + 0..3]), which is
// overwritten. Same sums in the same order as the two separate calls.
struct DepositSpreadResult {
  DepositResult deposit;
  std::array<double, 3> spread{0, 0, 0};
};
DepositSpreadResult deposit_and_spread(std::span<const Stencil> stencils, std::span<const double> volume,
                                       double cell_volume, std::span<const std::array<double, 3>> value,
                                       double scale, std::span<double> acc);

}  // namespace proppant::coupling::exchange
