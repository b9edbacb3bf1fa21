#pragma once
// The kernel's support and the DEM's planes (docs/coupling.md section 2.1, "DEM planes").
//
// The exchange kernel renormalizes its weights over the cells it may use. Fluid walls bound
// that set (solid voxels are not fluid cells); a DEM plane that the fluid passes (a distributor,
// a wall for the grains only) bounds it too, because no grain can be behind it: a cell there
// that took part of a grain's volume would hold solid where there is none, and the grains next
// to the plane would see a solid fraction, and drag, lower than the bed's. So, for both exchange
// schemes:
//  1. a fluid cell whose centre lies behind a DEM plane (dot(centre - point, normal) < 0, the
//     normal pointing into the particles' side) is not in the support: no volume, no reaction,
//     not read by the interpolation, and, as a wall voxel, not a neighbour of the pressure
//     gradient (one-sided next to the plane, from the grains' side: a central difference would
//     straddle the bed's edge). A tilted plane excludes by this half-space test alone.
//  2. a periodic axis of the fluid grid that a DEM plane normal to that axis cuts (its position
//     within the grid's extent, boundaries included) is not wrapped by the kernel: the support
//     would cross the DEM wall through the periodic boundary.
// Excluded cells remain ordinary fluid for the LBM (eps = 1, no force). Only infinite planes
// (dem::WallKind::plane) count: the voxel walls of a scene (coupling/voxel_walls.cpp) are
// rectangles, edges and corners on fluid walls, where the fluid grid already bounds the support.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "coupling/exchange/kernel.hpp"
#include "dem/walls.hpp"

namespace proppant::coupling::exchange {

// A DEM plane as the kernel sees it: a point and the unit normal into the particles' side (SI).
struct SupportPlane {
  std::array<double, 3> point{0, 0, 0};
  std::array<double, 3> normal{0, 0, 1};
};

// The infinite planes of a DEM wall set.
std::vector<SupportPlane> support_planes(const dem::WallSet& walls);

// The kernel's support on `fluid` bounded by `planes` (rules 1 and 2 above). Without a plane
// that excludes a cell or stops a wrap, the result is `fluid` itself; otherwise its voxel map
// is written to `storage` (the caller keeps it alive as long as the result) with -1 at the
// excluded cells, and its `periodic` flags are the axes the kernel still wraps. Throws
// std::invalid_argument for a plane with a non-finite point or normal, or a zero normal.
FluidCells kernel_support(const FluidCells& fluid, std::span<const SupportPlane> planes,
                          std::vector<std::int32_t>& storage);

}  // namespace proppant::coupling::exchange
