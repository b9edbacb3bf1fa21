#pragma once
// Fluid cells only, indirect addressing (docs/lbm.md): the fluid voxels of a LabelGrid are
// numbered along their longest fluid runs (CellOrder), padded to a multiple of kLanes with inert dummy cells, and
// every cell gets, per moving direction q = 1..18, one 32-bit address into the population array
// (q-major structure of arrays, f[q * n_pad + cell]). That address is what the AA pattern's odd
// step reads for direction q (and writes for opposite(q)):
//   neighbour x - c_q fluid:  opposite(q) * n_pad + cell(x - c_q)
//   otherwise (wall/patch):    q * n_pad + x          (half-way bounce-back in place)
// so the odd step needs no branch for walls. Links into inlet/outlet voxels are listed in
// `boundary` and corrected after each step (lbm/boundary.hpp).
#include <cstdint>
#include <vector>

#include "lbm/labels.hpp"

namespace proppant::lbm {

inline constexpr int kLanes = 8;  // cells per SIMD block in the kernel
inline constexpr std::uint32_t kGatherBlock = 0xFFFFFFFFu;

struct BoundaryLink {
  std::uint8_t q;        // incoming direction: x - c_q is the patch voxel
  std::uint8_t outlet;   // 0 inlet, 1 outlet
  std::uint8_t patch;    // patch index k
  std::uint32_t voxel;   // grid index of the patch voxel
};

struct BoundaryCell {
  std::uint32_t cell;
  std::uint32_t first, count;  // range in FluidGraph::links
};

struct FluidGraph {
  std::size_t n_fluid = 0, n_pad = 0;
  std::vector<std::uint32_t> grid_of_cell;  // n_fluid
  std::vector<std::int32_t> cell_of_grid;   // grid size, -1 for non-fluid
  std::vector<std::uint32_t> addr;          // 18 * n_pad, addr[(q-1) * n_pad + cell]
  // Odd-step fast path: per block of kLanes cells and direction q, the address of lane 0 when
  // the kLanes addresses of q are consecutive (interior of a box or slot: plain vector loads
  // and stores), else kGatherBlock (the kernel gathers/scatters through addr).
  std::vector<std::uint32_t> block_addr;    // 18 * n_pad / kLanes, block_addr[block * 18 + q - 1]
  std::size_t n_gather_dirs = 0;            // (block, q) pairs marked kGatherBlock
  std::vector<std::uint32_t> mixed_blocks;  // ascending indices of blocks with a kGatherBlock entry
  // Per mixed block (in mixed_blocks order) a copy of its addresses, mixed_addr[(m * 18 + q - 1)
  // * kLanes + lane]: the odd step's mixed pass reads them in order.
  std::vector<std::uint32_t> mixed_addr;
  std::vector<BoundaryCell> boundary_cells;
  std::vector<BoundaryLink> links;
  int n_inlets = 0, n_outlets = 0;          // 1 + highest patch index seen
};

// Population-array stride: n_fluid rounded up to kLanes, and for grids of at least
// kStrideSkewMin cells skewed off multiples of 4 KiB (extra inert dummy cells, < 512).
inline constexpr std::size_t kStrideSkewMin = 16384;
std::size_t padded_stride(std::size_t n_fluid);

// Cell numbering. The odd step's plain vector path needs the 8 lanes of a block to read 8
// consecutive addresses, which holds inside a run of fluid voxels along the fastest axis. In a
// thin segment lying across x (the wings of a T: 8 cells in x, 200 in y) x-fastest numbering
// makes rows of 8 and every block mixed; LongestRun gives each fluid voxel the axis along which
// its run of fluid voxels is longest (x on ties) and numbers the voxels of each axis class
// with that axis fastest, so each segment streams along its length. Scan is plain x-fastest.
// Every cell's update is local, so the fields do not depend on the order (tests/lbm).
enum class CellOrder { LongestRun, Scan };

// Builds the graph; periodic axes wrap, a non-periodic grid edge acts as a wall.
FluidGraph build_fluid_graph(const LabelGrid& grid, CellOrder order = CellOrder::LongestRun);

}  // namespace proppant::lbm
