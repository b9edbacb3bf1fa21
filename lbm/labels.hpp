#pragma once
// Voxel label grid: the fracture network as the LBM (and, through coupling/, the DEM walls)
// sees it. docs/physics.md section 5.
//
// Convention: a label is one byte. 0 = solid (wall), 1 = fluid. Boundary voxels are non-fluid
// voxels adjacent to fluid where a boundary condition replaces plain bounce-back:
// inlet k (k = 0..63) is 64 + k, outlet k is 128 + k. Links from a fluid cell into a solid voxel
// are half-way bounce-back walls; into an inlet voxel, a velocity condition; into an outlet
// voxel, a pressure condition. Cell (i, j, k) covers [origin + (i, j, k) dx, origin + (i+1, j+1, k+1) dx).
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace proppant::lbm {

using Label = std::uint8_t;
inline constexpr Label kSolid = 0;
inline constexpr Label kFluid = 1;
inline constexpr int kMaxPatches = 64;
constexpr Label inlet_label(int k) { return static_cast<Label>(64 + k); }
constexpr Label outlet_label(int k) { return static_cast<Label>(128 + k); }
constexpr bool is_inlet(Label l) { return l >= 64 && l < 128; }
constexpr bool is_outlet(Label l) { return l >= 128 && l < 192; }
constexpr int patch_index(Label l) { return l & 63; }

struct LabelGrid {
  std::array<int, 3> n{0, 0, 0};          // cells per axis
  double dx = 1.0;                        // voxel size, m (1 in pure lattice problems)
  std::array<double, 3> origin{0, 0, 0};  // position of the low corner of cell (0,0,0), m
  std::array<bool, 3> periodic{false, false, false};
  std::vector<Label> label;               // x fastest: index = i + n0 * (j + n1 * k)

  LabelGrid() = default;
  LabelGrid(std::array<int, 3> dims, double voxel, Label fill = kSolid)
      : n(dims), dx(voxel), label(static_cast<std::size_t>(dims[0]) * dims[1] * dims[2], fill) {}

  std::size_t size() const { return label.size(); }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(n[0]) *
           (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * k);
  }
  bool inside(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < n[0] && j < n[1] && k < n[2];
  }
  Label& at(int i, int j, int k) { return label[index(i, j, k)]; }
  Label at(int i, int j, int k) const { return label[index(i, j, k)]; }
  std::size_t count(Label l) const {
    std::size_t c = 0;
    for (Label v : label) c += (v == l);
    return c;
  }
};

}  // namespace proppant::lbm
