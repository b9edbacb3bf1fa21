// The kernel's support bounded by the DEM's planes (docs/coupling.md section 2.1).
#include "coupling/exchange/support.hpp"

#include <cmath>
#include <stdexcept>

namespace proppant::coupling::exchange {

std::vector<SupportPlane> support_planes(const dem::WallSet& walls) {
  std::vector<SupportPlane> out;
  for (const auto& w : walls.primitives())
    if (w.kind == dem::WallKind::plane)
      out.push_back({{w.point.x, w.point.y, w.point.z}, {w.normal.x, w.normal.y, w.normal.z}});
  return out;
}

namespace {
// A plane's unit normal; a plane the kernel cannot place is an error of the scene.
std::array<double, 3> unit_normal(const SupportPlane& p) {
  double s = 0;
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(p.point[a]) || !std::isfinite(p.normal[a]))
      throw std::invalid_argument("exchange kernel: a DEM plane has a non-finite point or normal");
    s += p.normal[a] * p.normal[a];
  }
  if (!(s > 0)) throw std::invalid_argument("exchange kernel: a DEM plane has a zero normal");
  const double inv = 1.0 / std::sqrt(s);
  return {p.normal[0] * inv, p.normal[1] * inv, p.normal[2] * inv};
}

// The axis a plane is normal to, or -1 for a tilted plane.
int normal_axis(const std::array<double, 3>& n) {
  for (int a = 0; a < 3; ++a)
    if (std::abs(n[(a + 1) % 3]) < 1e-12 && std::abs(n[(a + 2) % 3]) < 1e-12) return a;
  return -1;
}
}  // namespace

FluidCells kernel_support(const FluidCells& fluid, std::span<const SupportPlane> planes,
                          std::vector<std::int32_t>& storage) {
  FluidCells out = fluid;
  storage.clear();
  // Round-off of a centre or plane position (1e-9 of a cell): a centre on the plane is on its
  // open side.
  const double tol = 1e-9 * fluid.dx;
  const std::size_t nx = fluid.n[0], ny = fluid.n[1], nz = fluid.n[2];
  for (const SupportPlane& p : planes) {
    const auto n = unit_normal(p);
    // Rule 2: a plane normal to a periodic axis within the grid's extent stops the wrap.
    const int a = normal_axis(n);
    if (a >= 0 && fluid.periodic[a] && p.point[a] >= fluid.origin[a] - tol &&
        p.point[a] <= fluid.origin[a] + fluid.n[a] * fluid.dx + tol)
      out.periodic[a] = false;
    // Rule 1: the cells whose centres lie behind the plane.
    for (std::size_t k = 0; k < nz; ++k)
      for (std::size_t j = 0; j < ny; ++j)
        for (std::size_t i = 0; i < nx; ++i) {
          const std::size_t g = i + nx * (j + ny * k);
          if (fluid.cell_of_grid[g] < 0) continue;
          const double c[3] = {fluid.origin[0] + (i + 0.5) * fluid.dx, fluid.origin[1] + (j + 0.5) * fluid.dx,
                               fluid.origin[2] + (k + 0.5) * fluid.dx};
          double s = 0;
          for (int b = 0; b < 3; ++b) s += (c[b] - p.point[b]) * n[b];
          if (s >= -tol) continue;
          if (storage.empty()) storage.assign(fluid.cell_of_grid.begin(), fluid.cell_of_grid.end());
          storage[g] = -1;
        }
  }
  if (!storage.empty()) out.cell_of_grid = storage;
  return out;
}

}  // namespace proppant::coupling::exchange
