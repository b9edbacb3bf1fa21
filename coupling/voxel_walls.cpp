#include "coupling/voxel_walls.hpp"

#include <map>
#include <tuple>

namespace proppant {

namespace {

using lbm::LabelGrid;

bool open_label(lbm::Label l) { return l == lbm::kFluid || lbm::is_inlet(l) || lbm::is_outlet(l); }

struct Voxels {
  const LabelGrid& g;
  // Wraps periodic axes; -1 outside a non-periodic grid.
  bool wrap(int& c, int a) const {
    if (c >= 0 && c < g.n[a]) return true;
    if (!g.periodic[a]) return false;
    c = (c % g.n[a] + g.n[a]) % g.n[a];
    return true;
  }
  // 1 open, 0 solid, -1 outside the grid.
  int state(std::array<int, 3> c) const {
    for (int a = 0; a < 3; ++a)
      if (!wrap(c[a], a)) return -1;
    return open_label(g.at(c[0], c[1], c[2])) ? 1 : 0;
  }
  bool is_open(const std::array<int, 3>& c) const { return state(c) == 1; }
  bool is_patch(std::array<int, 3> c) const {
    for (int a = 0; a < 3; ++a)
      if (!wrap(c[a], a)) return false;
    const auto l = g.at(c[0], c[1], c[2]);
    return lbm::is_inlet(l) || lbm::is_outlet(l);
  }
  double coord(int a, int i) const { return g.origin[a] + i * g.dx; }
};

void add_faces(const Voxels& vx, dem::WallSet& walls, VoxelWallStats& st) {
  const auto& n = vx.g.n;
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int p = 0; p <= n[a]; ++p) {
      if (vx.g.periodic[a] && p == n[a]) continue;  // the p = 0 plane already is that face
      for (int side : {+1, -1}) {
        // Face at plane p between voxel p-1 (below) and p (above); side +1: open above.
        std::vector<char> mask(static_cast<std::size_t>(n[u]) * n[v], 0);
        bool any = false;
        for (int jv = 0; jv < n[v]; ++jv)
          for (int ju = 0; ju < n[u]; ++ju) {
            std::array<int, 3> lo{}, hi{};
            lo[a] = p - 1; hi[a] = p; lo[u] = hi[u] = ju; lo[v] = hi[v] = jv;
            const auto& open_c = side > 0 ? hi : lo;
            const auto& other = side > 0 ? lo : hi;
            const int so = vx.state(open_c), sx = vx.state(other);
            // open voxel against solid, or against the outside unless it is a patch voxel
            const bool wall = so == 1 && (sx == 0 || (sx == -1 && !vx.is_patch(open_c)));
            if (wall) { mask[ju + static_cast<std::size_t>(n[u]) * jv] = 1; any = true; ++st.faces; }
          }
        if (!any) continue;
        const int surface = walls.new_surface();
        const double pos = vx.coord(a, p);
        for (int jv = 0; jv < n[v]; ++jv)
          for (int ju = 0; ju < n[u]; ++ju) {
            auto at = [&](int x, int y) -> char& { return mask[x + static_cast<std::size_t>(n[u]) * y]; };
            if (!at(ju, jv)) continue;
            int u1 = ju;
            while (u1 < n[u] && at(u1, jv)) ++u1;
            int v1 = jv + 1;
            for (; v1 < n[v]; ++v1) {
              bool full = true;
              for (int x = ju; x < u1 && full; ++x) full = at(x, v1);
              if (!full) break;
            }
            for (int y = jv; y < v1; ++y)
              for (int x = ju; x < u1; ++x) at(x, y) = 0;
            dem::Vec3 lo, hi;
            lo[u] = vx.coord(u, ju); hi[u] = vx.coord(u, u1);
            lo[v] = vx.coord(v, jv); hi[v] = vx.coord(v, v1);
            walls.add_rect(a, pos, side, lo, hi, surface);
            ++st.rectangles;
          }
      }
    }
  }
}

void add_edges(const Voxels& vx, dem::WallSet& walls, VoxelWallStats& st) {
  const auto& n = vx.g.n;
  for (int a = 0; a < 3; ++a) {
    const int u = (a + 1) % 3, v = (a + 2) % 3;
    for (int pv = 0; pv <= n[v]; ++pv)
      for (int pu = 0; pu <= n[u]; ++pu)
        for (int qu = 0; qu < 2; ++qu)
          for (int qv = 0; qv < 2; ++qv) {
            // Solid voxel in quadrant (qu, qv) of the 2 x 2 around grid line (pu, pv).
            const int su = qu ? +1 : -1, sv = qv ? +1 : -1;  // where the solid lies
            int run_start = -1;
            auto flush = [&](int end) {
              if (run_start < 0) return;
              dem::Vec3 pt;
              pt[u] = vx.coord(u, pu);
              pt[v] = vx.coord(v, pv);
              std::array<int, 3> open{};
              open[u] = -su;
              open[v] = -sv;
              walls.add_edge(a, vx.coord(a, run_start), vx.coord(a, end), pt, open);
              ++st.edges;
              run_start = -1;
            };
            for (int c = 0; c < n[a]; ++c) {
              std::array<int, 3> x{}, nu{}, nv{}, diag{};
              x[a] = nu[a] = nv[a] = diag[a] = c;
              x[u] = pu - 1 + qu; x[v] = pv - 1 + qv;
              nu[u] = pu - qu; nu[v] = x[v];       // neighbour across the u line
              nv[u] = x[u]; nv[v] = pv - qv;       // neighbour across the v line
              diag[u] = nu[u]; diag[v] = nv[v];
              const bool convex = vx.state(x) == 0 && vx.is_open(nu) && vx.is_open(nv) && vx.is_open(diag);
              if (convex && run_start < 0) run_start = c;
              if (!convex) flush(c);
            }
            flush(n[a]);
          }
  }
}

void add_corners(const Voxels& vx, dem::WallSet& walls, VoxelWallStats& st) {
  const auto& n = vx.g.n;
  for (int k = 0; k <= n[2]; ++k)
    for (int j = 0; j <= n[1]; ++j)
      for (int i = 0; i <= n[0]; ++i) {
        int solid = 0, open = 0;
        std::array<int, 3> which{};
        for (int q = 0; q < 8; ++q) {
          const std::array<int, 3> c{i - 1 + (q & 1), j - 1 + ((q >> 1) & 1), k - 1 + ((q >> 2) & 1)};
          const int s = vx.state(c);
          if (s == 0) { ++solid; which = {q & 1, (q >> 1) & 1, (q >> 2) & 1}; }
          if (s == 1) ++open;
        }
        if (solid != 1 || open != 7) continue;
        walls.add_corner({vx.coord(0, i), vx.coord(1, j), vx.coord(2, k)},
                         {which[0] ? -1 : +1, which[1] ? -1 : +1, which[2] ? -1 : +1});
        ++st.corners;
      }
}

}  // namespace

dem::WallSet walls_from_labels(const lbm::LabelGrid& grid, VoxelWallStats* stats) {
  dem::WallSet walls;
  VoxelWallStats st;
  const Voxels vx{grid};
  add_faces(vx, walls, st);
  add_edges(vx, walls, st);
  add_corners(vx, walls, st);
  if (stats) *stats = st;
  return walls;
}

}  // namespace proppant
