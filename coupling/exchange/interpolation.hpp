#pragma once
// Fluid fields at the particles (docs/coupling.md section 4), with the kernel weights of
// exchange/kernel.hpp.
//
// The LBM's velocity (Guo-Zhao volume-averaged equations) is the superficial velocity
// U = eps u_f; the interstitial velocity at a particle is the ratio of the kernel averages,
// u_f = <U> / <eps> (fluid flux over fluid volume). The viscosity is the average of the cells'
// own (power-law) viscosities. The pressure is the lattice pressure p = c_s^2 (rho - 1), the
// quantity whose gradient drives the volume-averaged momentum equation; its gradient per cell
// is a central difference (one-sided next to a non-fluid voxel, zero across a cell with no
// fluid neighbour on that axis), then averaged with the kernel.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "coupling/exchange/kernel.hpp"

namespace proppant::coupling::exchange {

// Per fluid cell, lattice units.
struct CellFields {
  std::vector<double> rho, eps, nu;                 // density, fluid fraction, kinematic viscosity
  std::array<std::vector<double>, 3> u;             // superficial velocity
  std::array<std::vector<double>, 3> grad_p;        // gradient of c_s^2 rho
  void resize(std::size_t n);
};

// grad_p from rho by central differences over the fluid cells (periodic axes wrap); with
// `only` non-empty, at the cells c with bit 1 of only[c] set (the others keep their values).
void pressure_gradient(const FluidCells& fc, CellFields& f, std::span<const unsigned char> only = {});
// The same at the listed fluid cells only (grid_of_cell: the voxel of every fluid cell).
void pressure_gradient(const FluidCells& fc, CellFields& f, std::span<const std::int32_t> cells,
                       std::span<const std::uint32_t> grid_of_cell);

// Lattice values at a particle.
struct FluidAtParticle {
  std::array<double, 3> u_f{0, 0, 0};      // interstitial velocity <U> / <eps>
  std::array<double, 3> grad_p{0, 0, 0};
  double nu = 0;                           // kinematic viscosity
  double eps = 1;                          // kernel average of the (floored) fluid fraction
  double rho = 1;
};

FluidAtParticle interpolate(const Stencil& s, const CellFields& f);

// The same fields interleaved per cell (u, grad p, eps, nu, rho: kPacked doubles), so that the
// gather of one stencil cell touches one or two cache lines instead of nine arrays.
struct PackedCellFields {
  static constexpr std::size_t kPacked = 9;
  std::vector<double> v;
  // Packs the cells c with needed.empty() or needed[c] != 0.
  void pack(const CellFields& f, std::span<const unsigned char> needed);
  void pack(const CellFields& f, std::span<const std::int32_t> cells);  // only the listed cells
};

// Same sums, in the same order, as interpolate(s, CellFields).
FluidAtParticle interpolate(const Stencil& s, const PackedCellFields& f);

}  // namespace proppant::coupling::exchange
