#pragma once
// DEM wall primitives from the voxel label grid (docs/physics.md sections 3 and 5): the solid
// surface seen from the open voxels (fluid, inlet and outlet voxels are open; inlet/outlet
// voxels on the grid border open to the outside, they are never walls).
//
// - Faces: every fluid/solid voxel face; coplanar faces with the same open side are merged into
//   maximal rectangles (greedy row-then-column sweep), which tile the face region exactly and
//   share one surface id per plane, so a sphere sliding along a flat voxelized wall sees one
//   flat wall (the half-open rectangle rule of dem/walls.hpp: one claim, same distance).
// - Convex edges: where a solid voxel's corner line pokes into the open space (in the 2 x 2
//   voxels around a grid line, a solid voxel whose two neighbours there are open), merged along
//   the line; they claim the sphere only beyond both faces, so rounding the edge is smooth.
// - Convex corners: grid vertices with exactly one solid voxel among the eight around them.
// Concave edges and corners need nothing: the faces that meet there each push.
#include "dem/walls.hpp"
#include "lbm/labels.hpp"

namespace proppant {

struct VoxelWallStats {
  std::size_t faces = 0;       // voxel faces between open and solid voxels
  std::size_t rectangles = 0;  // after merging
  std::size_t edges = 0, corners = 0;
};

dem::WallSet walls_from_labels(const lbm::LabelGrid& grid, VoxelWallStats* stats = nullptr);

}  // namespace proppant
