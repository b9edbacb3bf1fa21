#pragma once
// Inlet and outlet patches of the label grid as the driver needs them: the voxels of one patch
// label that face fluid, the inward normal, the fluid cells behind them, and the SI rectangle
// the patch covers (its plane is the fluid-side face of the patch voxels).
#include <array>
#include <cstddef>
#include <vector>

#include "lbm/labels.hpp"

namespace proppant::driver {

struct Patch {
  std::vector<std::array<int, 3>> voxels;     // patch voxels facing at least one fluid voxel
  std::vector<std::size_t> fluid_neighbours;  // grid index of the fluid voxel behind each
  std::array<int, 3> normal{0, 0, 0};         // inward (patch -> fluid); zero if the patch is empty
  int axis = 0;                               // axis of the normal
  std::array<int, 3> lo{0, 0, 0}, hi{-1, -1, -1};  // voxel bounding box (inclusive)
  std::array<double, 3> lo_m{0, 0, 0}, hi_m{0, 0, 0};  // SI bounding box of the voxels
  double plane_m = 0;  // coordinate along `axis` of the face between patch and fluid, m
  bool empty() const { return voxels.empty(); }
};

Patch find_patch(const lbm::LabelGrid& g, lbm::Label label);

}  // namespace proppant::driver
