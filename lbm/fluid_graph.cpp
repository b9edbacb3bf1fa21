#include "lbm/fluid_graph.hpp"

#include <limits>
#include <stdexcept>

#include "lbm/d3q19.hpp"

namespace proppant::lbm {

namespace {

// Grid index of voxel (i,j,k) + c, wrapped on periodic axes; -1 outside a non-periodic edge.
long long neighbour(const LabelGrid& g, int i, int j, int k, const std::array<int, 3>& c) {
  int p[3] = {i + c[0], j + c[1], k + c[2]};
  for (int a = 0; a < 3; ++a) {
    if (p[a] >= 0 && p[a] < g.n[a]) continue;
    if (!g.periodic[a]) return -1;
    p[a] = (p[a] + g.n[a]) % g.n[a];
  }
  return static_cast<long long>(g.index(p[0], p[1], p[2]));
}

// Per fluid voxel (indexed by its x-fastest rank) the axis of its longest run of fluid voxels
// (x on ties): the class CellOrder::LongestRun numbers it in.
std::vector<std::uint8_t> longest_run_axis(const LabelGrid& g, const std::vector<std::int64_t>& rank,
                                           std::size_t n_fluid) {
  std::vector<std::uint32_t> best(n_fluid, 0);
  std::vector<std::uint8_t> axis(n_fluid, 0);
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    int p[3];
    for (p[c] = 0; p[c] < g.n[c]; ++p[c])
      for (p[b] = 0; p[b] < g.n[b]; ++p[b]) {
        // Runs along axis a of this line; a periodic line that is fluid throughout counts whole.
        int start = 0;
        for (p[a] = 0; p[a] <= g.n[a]; ++p[a]) {
          const bool fluid = p[a] < g.n[a] && g.label[g.index(p[0], p[1], p[2])] == kFluid;
          if (fluid) continue;
          const std::uint32_t len = static_cast<std::uint32_t>(p[a] - start);
          const int end = p[a];
          for (p[a] = start; p[a] < end; ++p[a]) {
            const std::size_t r = static_cast<std::size_t>(rank[g.index(p[0], p[1], p[2])]);
            if (len > best[r]) { best[r] = len; axis[r] = static_cast<std::uint8_t>(a); }
          }
          p[a] = end;
          start = end + 1;
        }
      }
  }
  return axis;
}

// Numbers the fluid voxels: x fastest (CellOrder::Scan), then for LongestRun renumbered class
// by class, each voxel's longest-run axis fastest. Fills cell_of_grid, grid_of_cell, n_fluid.
void number_cells(const LabelGrid& grid, CellOrder order, FluidGraph& fg) {
  fg.cell_of_grid.assign(grid.size(), -1);
  for (std::size_t g = 0; g < grid.size(); ++g)
    if (grid.label[g] == kFluid) {
      fg.cell_of_grid[g] = static_cast<std::int32_t>(fg.grid_of_cell.size());
      fg.grid_of_cell.push_back(static_cast<std::uint32_t>(g));
    }
  fg.n_fluid = fg.grid_of_cell.size();
  if (fg.n_fluid == 0) throw std::invalid_argument("build_fluid_graph: no fluid voxel");
  if (order != CellOrder::LongestRun) return;
  std::vector<std::int64_t> rank(fg.cell_of_grid.begin(), fg.cell_of_grid.end());
  const std::vector<std::uint8_t> axis = longest_run_axis(grid, rank, fg.n_fluid);
  std::size_t next = 0;
  for (int a = 0; a < 3; ++a) {  // the voxels of class a, axis a fastest
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    int p[3];
    for (p[c] = 0; p[c] < grid.n[c]; ++p[c])
      for (p[b] = 0; p[b] < grid.n[b]; ++p[b])
        for (p[a] = 0; p[a] < grid.n[a]; ++p[a]) {
          const std::size_t g = grid.index(p[0], p[1], p[2]);
          if (rank[g] < 0 || axis[static_cast<std::size_t>(rank[g])] != a) continue;
          fg.cell_of_grid[g] = static_cast<std::int32_t>(next);
          fg.grid_of_cell[next++] = static_cast<std::uint32_t>(g);
        }
  }
}

// The pull addresses of every cell and direction (a fluid neighbour's population, or the
// cell's own opposite one: bounce-back), and the links into inlet and outlet voxels.
void stream_addresses(const LabelGrid& grid, FluidGraph& fg) {
  const std::size_t np = fg.n_pad;
  fg.addr.resize(18 * np);
  // Dummy padding cells bounce everything back onto themselves: they stay at rest forever.
  for (std::size_t x = fg.n_fluid; x < np; ++x)
    for (int q = 1; q < kQ; ++q) fg.addr[(q - 1) * np + x] = static_cast<std::uint32_t>(q * np + x);

  for (std::size_t x = 0; x < fg.n_fluid; ++x) {
    const std::size_t g = fg.grid_of_cell[x];
    const int i = static_cast<int>(g % grid.n[0]);
    const int j = static_cast<int>((g / grid.n[0]) % grid.n[1]);
    const int k = static_cast<int>(g / (static_cast<std::size_t>(grid.n[0]) * grid.n[1]));
    BoundaryCell bc{static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(fg.links.size()), 0};
    for (int q = 1; q < kQ; ++q) {
      const auto& c = kC[q];
      const long long nb = neighbour(grid, i, j, k, {-c[0], -c[1], -c[2]});
      const Label l = nb < 0 ? kSolid : grid.label[nb];
      std::uint32_t a;
      if (l == kFluid) {
        a = static_cast<std::uint32_t>(opposite(q) * np + fg.cell_of_grid[nb]);
      } else {
        a = static_cast<std::uint32_t>(q * np + x);
        if (is_inlet(l) || is_outlet(l)) {
          const int p = patch_index(l);
          const bool out = is_outlet(l);
          fg.links.push_back({static_cast<std::uint8_t>(q), static_cast<std::uint8_t>(out),
                              static_cast<std::uint8_t>(p), static_cast<std::uint32_t>(nb)});
          if (out) fg.n_outlets = std::max(fg.n_outlets, p + 1);
          else fg.n_inlets = std::max(fg.n_inlets, p + 1);
        }
      }
      fg.addr[(q - 1) * np + x] = a;
    }
    bc.count = static_cast<std::uint32_t>(fg.links.size()) - bc.first;
    if (bc.count) fg.boundary_cells.push_back(bc);
  }
}

// Per block of kLanes cells and direction: the first address when the block's addresses are
// consecutive (a contiguous load), else kGatherBlock; the mixed blocks' addresses packed.
void block_addresses(FluidGraph& fg) {
  const std::size_t np = fg.n_pad;
  const std::size_t nblocks = np / kLanes;
  fg.block_addr.resize(18 * nblocks);
  for (std::size_t b = 0; b < nblocks; ++b) {
    bool mixed = false;
    for (int q = 1; q < kQ; ++q) {
      const std::uint32_t* a = &fg.addr[(q - 1) * np + b * kLanes];
      bool run = true;
      for (int l = 1; l < kLanes; ++l) run = run && a[l] == a[0] + static_cast<std::uint32_t>(l);
      fg.block_addr[b * 18 + q - 1] = run ? a[0] : kGatherBlock;
      fg.n_gather_dirs += run ? 0 : 1;
      mixed = mixed || !run;
    }
    if (mixed) fg.mixed_blocks.push_back(static_cast<std::uint32_t>(b));
  }
  fg.mixed_addr.reserve(fg.mixed_blocks.size() * 18 * kLanes);
  for (const std::uint32_t b : fg.mixed_blocks)
    for (int q = 1; q < kQ; ++q)
      for (int l = 0; l < kLanes; ++l) fg.mixed_addr.push_back(fg.addr[(q - 1) * np + b * kLanes + l]);
}

}  // namespace

std::size_t padded_stride(std::size_t n_fluid) {
  const std::size_t n = (n_fluid + kLanes - 1) / kLanes * kLanes;
  if (n < kStrideSkewMin) return n;
  // Skew the q-stride so that n_pad = 24 (mod 512): 8 n_pad bytes = 192 (mod 4096). A stride
  // that is a multiple of 4 KiB (any 2^k box) puts the 19 population streams (and the 18
  // address streams) in the same L1 set and makes loads alias stores of other streams.
  const std::size_t r = n % 512;
  return n + (r <= 24 ? 24 - r : 512 + 24 - r);
}

FluidGraph build_fluid_graph(const LabelGrid& grid, CellOrder order) {
  FluidGraph fg;
  if (grid.label.size() != grid.size() || grid.size() == 0)
    throw std::invalid_argument("build_fluid_graph: empty label grid");
  number_cells(grid, order, fg);
  fg.n_pad = padded_stride(fg.n_fluid);
  if (static_cast<double>(fg.n_pad) * kQ >= static_cast<double>(std::numeric_limits<std::uint32_t>::max()))
    throw std::invalid_argument("build_fluid_graph: too many fluid cells for 32-bit addresses");
  stream_addresses(grid, fg);
  block_addresses(fg);
  return fg;
}

}  // namespace proppant::lbm
