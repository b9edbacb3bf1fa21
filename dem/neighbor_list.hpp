#pragma once
// Neighbour search: linked cells + Verlet lists with a skin (docs/physics.md section 3.7;
// docs/dem.md "Neighbour search"). At every rebuild the particles are sorted by cell along a Morton
// (Z-order) curve, so neighbours in space are neighbours in memory, then a half list (each pair
// once, owned by the lower index) is built over the 27 surrounding cells. Cells are sized by the
// largest particle (2 R_max + skin), which keeps the search exact for any size ratio; a 5:1
// mixture only costs more distance checks at rebuild time.
// Contact history (the tangential spring) lives beside the list and is carried over a rebuild
// through the index map old -> new (compaction of removed particles, then the sort), i.e. by
// particle identity.
#include <cstdint>
#include <vector>

#include "dem/particles.hpp"
#include "dem/walls.hpp"

namespace proppant::dem {

struct PairList {
  std::vector<std::uint32_t> offset;   // size N+1
  std::vector<std::uint32_t> partner;  // j > i for row i
  std::vector<Vec3> history;           // tangential displacement, 0 when not in contact
  // 1 while history[k] may be non-zero: an open pair only touches this byte, not its history.
  std::vector<std::uint8_t> active;
  std::vector<std::vector<std::uint32_t>> scratch;  // per thread: rows being built (kept)
  std::size_t bytes() const;
};

struct WallList {
  std::vector<std::uint32_t> offset;   // size N+1
  std::vector<std::int32_t> surface;   // candidate wall surfaces of row i
  std::vector<Vec3> history;
  std::size_t bytes() const;
};

struct CellGrid {
  Vec3 origin;
  double cell = 1;
  std::array<int, 3> n{1, 1, 1};
  std::vector<std::uint32_t> start;    // per linear cell: first particle index (size cells+1)
  std::vector<std::uint32_t> rank;     // Morton rank of each linear cell
  std::size_t bytes() const;
};

// A contact that survives a rebuild: owner a, partner b (particle index or wall surface).
struct SavedContact {
  std::uint32_t a;
  std::int64_t b;
  Vec3 h;
};

// Chooses the cell grid for the current (compacted) particles and returns the permutation that
// sorts them along the Morton curve of their cells; fills grid.start for the sorted order.
std::vector<std::uint32_t> cell_sort_order(const ParticleData& pd, double cell, CellGrid& grid,
                                           int threads);
void build_pair_list(const ParticleData& pd, const CellGrid& grid, double skin, PairList& list,
                     int threads);

// Surfaces grouped with their primitives (CSR), from a WallSet.
struct SurfaceIndex {
  std::vector<std::uint32_t> offset;
  std::vector<std::uint32_t> prim;
  explicit SurfaceIndex(const WallSet& walls = WallSet{});
};
void build_wall_list(const ParticleData& pd, const WallSet& walls, const SurfaceIndex& surfaces,
                     double skin, WallList& list, int threads);

// The contact histories of the list into `saved` (cleared first; its memory is kept from
// rebuild to rebuild).
void save_pair_contacts(const PairList& list, std::vector<SavedContact>& saved);
void save_wall_contacts(const WallList& list, std::vector<SavedContact>& saved);
// old_to_new maps old particle indices to new ones (-1: removed).
void restore_pair_contacts(const std::vector<SavedContact>& saved,
                           const std::vector<std::int64_t>& old_to_new, PairList& list);
void restore_wall_contacts(const std::vector<SavedContact>& saved,
                           const std::vector<std::int64_t>& old_to_new, WallList& list);

}  // namespace proppant::dem
