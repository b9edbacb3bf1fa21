#include "dem/neighbor_list.hpp"

#include <stdexcept>

#include <algorithm>
#include <cmath>
#include <omp.h>

#include "dem/buffers.hpp"

namespace proppant::dem {

std::size_t PairList::bytes() const {
  std::size_t b = offset.capacity() * 4 + partner.capacity() * 4 +
                  history.capacity() * sizeof(Vec3) + active.capacity();
  for (const auto& s : scratch) b += s.capacity() * 4;
  return b;
}
std::size_t WallList::bytes() const {
  return offset.capacity() * 4 + surface.capacity() * 4 + history.capacity() * sizeof(Vec3);
}
std::size_t CellGrid::bytes() const { return start.capacity() * 4 + rank.capacity() * 4; }

namespace {

// Tiled Morton order: 4x4x4 tiles, Z-order inside a tile, the tiles in row order with the axis
// of the most tiles slowest. Computed arithmetically, so the cell sort is a counting sort with
// no comparison sort. Why the longest axis slowest: the thread chunks are contiguous ranges of
// this order, so they become slabs across the longest axis with the smallest interfaces (in
// the 0.2 m x 8 mm slot, x-fastest makes them long interleaved strips: ~4 % of the touching
// pairs cross a 2-way split, each a reaction queued for the other thread;
// docs/journal/dem-throughput.md).
constexpr int kTile = 4;
std::uint32_t tile_morton(int x, int y, int z) {
  std::uint32_t m = 0;
  for (int b = 0; b < 2; ++b)
    m |= (((x >> b) & 1u) << (3 * b)) | (((y >> b) & 1u) << (3 * b + 1)) |
         (((z >> b) & 1u) << (3 * b + 2));
  return m;
}

struct RankMap {
  std::array<int, 3> tiles;  // per axis
  std::array<int, 3> axis;   // axes from fastest to slowest
  std::uint32_t operator()(int x, int y, int z) const {
    const std::array<int, 3> c{x, y, z};
    const std::uint32_t t = static_cast<std::uint32_t>(
        c[axis[0]] / kTile +
        tiles[axis[0]] * (c[axis[1]] / kTile + tiles[axis[1]] * (c[axis[2]] / kTile)));
    return t * (kTile * kTile * kTile) + tile_morton(x % kTile, y % kTile, z % kTile);
  }
  std::size_t size() const {
    return static_cast<std::size_t>(tiles[0]) * tiles[1] * tiles[2] * kTile * kTile * kTile;
  }
};

RankMap rank_map(const CellGrid& g) {
  RankMap m{{(g.n[0] + kTile - 1) / kTile, (g.n[1] + kTile - 1) / kTile,
             (g.n[2] + kTile - 1) / kTile},
            {0, 1, 2}};
  std::stable_sort(m.axis.begin(), m.axis.end(),
                   [&](int a, int b) { return m.tiles[a] < m.tiles[b]; });
  return m;
}

std::array<int, 3> cell_of(const CellGrid& g, const Vec3& x) {
  std::array<int, 3> c;
  for (int a = 0; a < 3; ++a)
    c[a] = std::clamp(static_cast<int>((x[a] - g.origin[a]) / g.cell), 0, g.n[a] - 1);
  return c;
}

}  // namespace

std::vector<std::uint32_t> cell_sort_order(const ParticleData& pd, double cell, CellGrid& grid,
                                           int threads) {
  const std::size_t n = pd.size();
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], pd.pos[i][a]);
      hi[a] = std::max(hi[a], pd.pos[i][a]);
      finite &= std::isfinite(pd.pos[i][a]);
    }
  if (n == 0) lo = hi = Vec3{};
  // A non-finite position would make the coarsening below loop for ever, or (NaN, which min and
  // max skip) give no cell at all (both found by tests/fuzz/fuzz_dem_state): stop with a message.
  for (int a = 0; a < 3; ++a) finite &= std::isfinite(hi[a] - lo[a]);
  if (!finite)
    throw std::runtime_error("DEM: a particle position is not finite at a neighbour-list rebuild (the particles have blown up)");
  // Keep the number of cells O(N): a stray particle far away coarsens the grid, it cannot make
  // the grid explode.
  const double max_cells = 8.0 * static_cast<double>(n) + 4096;
  for (;;) {
    double cells = 1;
    for (int a = 0; a < 3; ++a) cells *= std::floor((hi[a] - lo[a]) / cell) + 1;
    if (cells <= max_cells) break;
    cell *= 1.25;
  }
  grid.cell = cell;
  grid.origin = lo;
  for (int a = 0; a < 3; ++a) grid.n[a] = static_cast<int>(std::floor((hi[a] - lo[a]) / cell)) + 1;
  const RankMap rm = rank_map(grid);
  const std::size_t nr = rm.size();
  grid.rank.resize(n);
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = cell_of(grid, pd.pos[i]);
    grid.rank[i] = rm(c[0], c[1], c[2]);
  }
  // Counting sort by rank; grid.start[r] = first sorted index in rank r.
  grid.start.assign(nr + 1, 0);
  for (std::size_t i = 0; i < n; ++i) ++grid.start[grid.rank[i] + 1];
  for (std::size_t r = 0; r < nr; ++r) grid.start[r + 1] += grid.start[r];
  std::vector<std::uint32_t> order(n), fill(grid.start.begin(), grid.start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) order[fill[grid.rank[i]]++] = static_cast<std::uint32_t>(i);
  return order;
}

namespace {

// The candidates of one cell: the particles of its neighbour cells of equal or higher Morton
// rank (every lower-ranked cell holds only lower indices: the half list needs j > i), the own
// cell first, in ascending rank and hence ascending index, so rows need no sort.
struct CellCandidates {
  std::vector<double> x, y, z, r;
  std::vector<std::uint32_t> idx;
  std::vector<std::uint8_t> fixed;
  void gather(const ParticleData& pd, const CellGrid& grid, const RankMap& rm,
              const std::array<int, 3>& c) {
    std::array<std::uint32_t, 27> ranks;
    int nr = 0;
    const std::uint32_t own = rm(c[0], c[1], c[2]);
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = c[0] + dx, y = c[1] + dy, z = c[2] + dz;
          if (x < 0 || x >= grid.n[0] || y < 0 || y >= grid.n[1] || z < 0 || z >= grid.n[2]) continue;
          const std::uint32_t r2 = rm(x, y, z);
          if (r2 >= own && grid.start[r2] != grid.start[r2 + 1]) ranks[nr++] = r2;
        }
    std::sort(ranks.begin(), ranks.begin() + nr);
    std::size_t m = 0;
    for (int q = 0; q < nr; ++q) m += grid.start[ranks[q] + 1] - grid.start[ranks[q]];
    for (auto* v : {&x, &y, &z, &r}) v->resize(m);
    idx.resize(m);
    fixed.resize(m);
    std::size_t k = 0;
    for (int q = 0; q < nr; ++q)
      for (std::uint32_t j = grid.start[ranks[q]]; j < grid.start[ranks[q] + 1]; ++j, ++k) {
        x[k] = pd.pos[j].x;
        y[k] = pd.pos[j].y;
        z[k] = pd.pos[j].z;
        r[k] = pd.radius[j];
        idx[k] = j;
        fixed[k] = pd.inv_mass[j] == 0;
      }
  }
};

}  // namespace

void build_pair_list(const ParticleData& pd, const CellGrid& grid, double skin, PairList& list,
                     int threads) {
  const std::size_t n = pd.size();
  const RankMap rm = rank_map(grid);
  list.offset.assign(n + 1, 0);
  const int nt = threads > 0 ? threads : omp_get_max_threads();
  // Blocks of rows taken one at a time (a descheduled thread holds up only its block); the
  // rows do not depend on the split.
  const int nb = static_cast<int>(std::clamp<std::size_t>(n / 512, 1, 64));
  auto& local = list.scratch;
  if (local.size() < static_cast<std::size_t>(nb)) local.resize(nb);
#pragma omp parallel num_threads(nt)
  {
    CellCandidates cand;
#pragma omp for schedule(dynamic, 1)
    for (int b = 0; b < nb; ++b) {
      const std::size_t i0 = n * b / nb, i1 = n * (b + 1) / nb;
      auto& out = local[b];
      out.clear();
      std::uint32_t cell = ~0u;  // rank of the cell whose candidates `cand` holds
      for (std::size_t i = i0; i < i1; ++i) {
        const Vec3 xi = pd.pos[i];
        const double ri = pd.radius[i];
        const std::uint8_t fixed_i = pd.inv_mass[i] == 0;
        const auto c = cell_of(grid, xi);
        const std::uint32_t r = rm(c[0], c[1], c[2]);
        if (r != cell) {  // the particles of a cell are consecutive (sorted by rank)
          cand.gather(pd, grid, rm, c);
          cell = r;
        }
        // The own cell's particles come first in `cand`: j > i starts after i's own place.
        const std::size_t k0 = i - grid.start[r] + 1, m = cand.idx.size();
        const std::size_t before = out.size();
        out.resize(before + (m > k0 ? m - k0 : 0));
        std::uint32_t* w = out.data() + before;
        std::size_t cnt = 0;
        for (std::size_t k = k0; k < m; ++k) {
          // Write always, advance by the test (no branch); two fixed bodies never interact.
          const Vec3 d{cand.x[k] - xi.x, cand.y[k] - xi.y, cand.z[k] - xi.z};
          const double cut = ri + cand.r[k] + skin;
          w[cnt] = cand.idx[k];
          cnt += (norm2(d) < cut * cut) & !(fixed_i & cand.fixed[k]);
        }
        out.resize(before + cnt);
        list.offset[i + 1] = static_cast<std::uint32_t>(cnt);
      }
    }
  }
  for (std::size_t i = 0; i < n; ++i) list.offset[i + 1] += list.offset[i];
  const std::size_t m = list.offset[n];
  reserve_headroom(list.partner, m);
  reserve_headroom(list.history, m);
  reserve_headroom(list.active, m);
  list.partner.resize(m);
  list.history.assign(m, Vec3{});
  list.active.assign(m, 0);
#pragma omp parallel for num_threads(nt) schedule(dynamic, 1)
  for (int b = 0; b < nb; ++b)
    std::copy(local[b].begin(), local[b].end(), list.partner.begin() + list.offset[n * b / nb]);
}

SurfaceIndex::SurfaceIndex(const WallSet& walls) {
  const auto& p = walls.primitives();
  offset.assign(walls.surface_count() + 1, 0);
  for (const auto& w : p) ++offset[w.surface + 1];
  for (int s = 0; s < walls.surface_count(); ++s) offset[s + 1] += offset[s];
  prim.resize(p.size());
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (std::size_t k = 0; k < p.size(); ++k) prim[fill[p[k].surface]++] = static_cast<std::uint32_t>(k);
}

void build_wall_list(const ParticleData& pd, const WallSet& walls, const SurfaceIndex& surfaces,
                     double skin, WallList& list, int threads) {
  const std::size_t n = pd.size();
  const int ns = walls.surface_count();
  const auto& prims = walls.primitives();
  list.offset.assign(n + 1, 0);
  // Two passes (count, fill) keep the rows in particle order without per-thread copies.
  for (int pass = 0; pass < 2; ++pass) {
#pragma omp parallel for num_threads(threads) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (pd.inv_mass[i] == 0) continue;
      const double reach = pd.radius[i] + skin;
      std::uint32_t k = pass ? list.offset[i] : 0;
      for (int s = 0; s < ns; ++s) {
        bool near = false;
        for (std::uint32_t q = surfaces.offset[s]; q < surfaces.offset[s + 1] && !near; ++q)
          near = wall_reach_distance(prims[surfaces.prim[q]], pd.pos[i]) < reach;
        if (!near) continue;
        if (pass) list.surface[k] = s;
        ++k;
      }
      if (!pass) list.offset[i + 1] = k;
    }
    if (!pass) {
      for (std::size_t i = 0; i < n; ++i) list.offset[i + 1] += list.offset[i];
      reserve_headroom(list.surface, list.offset[n]);
      reserve_headroom(list.history, list.offset[n]);
      list.surface.resize(list.offset[n]);
      list.history.assign(list.offset[n], Vec3{});
    }
  }
}

void save_pair_contacts(const PairList& list, std::vector<SavedContact>& saved) {
  saved.clear();
  const std::size_t n = list.offset.empty() ? 0 : list.offset.size() - 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k)
      if (norm2(list.history[k]) > 0)
        saved.push_back({static_cast<std::uint32_t>(i), list.partner[k], list.history[k]});
}

void save_wall_contacts(const WallList& list, std::vector<SavedContact>& saved) {
  saved.clear();
  const std::size_t n = list.offset.empty() ? 0 : list.offset.size() - 1;
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = list.offset[i]; k < list.offset[i + 1]; ++k)
      if (norm2(list.history[k]) > 0)
        saved.push_back({static_cast<std::uint32_t>(i), list.surface[k], list.history[k]});
}

void restore_pair_contacts(const std::vector<SavedContact>& saved,
                           const std::vector<std::int64_t>& old_to_new, PairList& list) {
  for (const auto& s : saved) {
    const std::int64_t a = old_to_new[s.a], b = old_to_new[s.b];
    if (a < 0 || b < 0) continue;
    // The half list stores the pair under the lower index; xi_ji = -xi_ij.
    const std::uint32_t i = static_cast<std::uint32_t>(std::min(a, b));
    const std::uint32_t j = static_cast<std::uint32_t>(std::max(a, b));
    const auto first = list.partner.begin() + list.offset[i];
    const auto last = list.partner.begin() + list.offset[i + 1];
    const auto it = std::lower_bound(first, last, j);
    if (it != last && *it == j) {
      list.history[it - list.partner.begin()] = a < b ? s.h : -s.h;
      list.active[it - list.partner.begin()] = 1;
    }
  }
}

void restore_wall_contacts(const std::vector<SavedContact>& saved,
                           const std::vector<std::int64_t>& old_to_new, WallList& list) {
  for (const auto& s : saved) {
    const std::int64_t a = old_to_new[s.a];
    if (a < 0) continue;
    for (std::uint32_t k = list.offset[a]; k < list.offset[a + 1]; ++k)
      if (list.surface[k] == s.b) list.history[k] = s.h;
  }
}

}  // namespace proppant::dem
