#include "coupling/driver/patches.hpp"

#include <algorithm>

namespace proppant::driver {

Patch find_patch(const lbm::LabelGrid& g, lbm::Label label) {
  static constexpr int kFace[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  Patch p;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        if (g.at(i, j, k) != label) continue;
        for (const auto& d : kFace) {
          const int a = i + d[0], b = j + d[1], c = k + d[2];
          if (!g.inside(a, b, c) || g.at(a, b, c) != lbm::kFluid) continue;
          if (p.voxels.empty()) p.normal = {d[0], d[1], d[2]};
          p.voxels.push_back({i, j, k});
          p.fluid_neighbours.push_back(g.index(a, b, c));
          const int v[3] = {i, j, k};
          for (int x = 0; x < 3; ++x) p.lo[x] = p.voxels.size() == 1 ? v[x] : std::min(p.lo[x], v[x]);
          for (int x = 0; x < 3; ++x) p.hi[x] = p.voxels.size() == 1 ? v[x] : std::max(p.hi[x], v[x]);
          break;
        }
      }
  if (p.voxels.empty()) return p;
  p.axis = p.normal[0] ? 0 : p.normal[1] ? 1 : 2;
  for (int x = 0; x < 3; ++x) {
    p.lo_m[x] = g.origin[x] + p.lo[x] * g.dx;
    p.hi_m[x] = g.origin[x] + (p.hi[x] + 1) * g.dx;
  }
  // Inward normal +1: the fluid is on the high side of the patch voxels, so the face is their high face.
  p.plane_m = p.normal[p.axis] > 0 ? p.hi_m[p.axis] : p.lo_m[p.axis];
  return p;
}

}  // namespace proppant::driver
