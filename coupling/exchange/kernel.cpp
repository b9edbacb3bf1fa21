// The smoothing kernel (docs/coupling.md section 2).
#include "coupling/exchange/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace proppant::coupling::exchange {

FluidCells FluidCells::of(const lbm::LabelGrid& grid, std::span<const std::int32_t> cell_of_grid,
                          std::size_t n_fluid) {
  FluidCells fc;
  fc.n = grid.n;
  fc.dx = grid.dx;
  fc.origin = grid.origin;
  fc.periodic = grid.periodic;
  fc.cell_of_grid = cell_of_grid;
  fc.n_fluid = n_fluid;
  return fc;
}

double bell(double r, double h) {
  const double a = std::abs(r);
  return a < h ? 0.5 * (1.0 + std::cos(std::numbers::pi * a / h)) : 0.0;
}

double half_width_cells(double d, double dx, double kernel_width, double min_cells) {
  return std::max(kernel_width * d / dx, min_cells);
}

namespace {
// Cells along one axis whose centre lies within h of x (lattice coordinate, cell c's centre
// at c + 1/2), with their weights; wrapped on periodic axes, dropped outside otherwise.
struct Axis {
  int idx[64];
  double w[64];
  int n = 0;
};

void axis_weights(double x, double h, int n, bool periodic, Axis& a) {
  a.n = 0;
  const int lo = static_cast<int>(std::ceil(x - h - 0.5));
  const int hi = static_cast<int>(std::floor(x + h - 0.5));
  for (int c = lo; c <= hi && a.n < 64; ++c) {
    const double w = bell(x - (c + 0.5), h);
    if (w <= 0) continue;
    int cc = c;
    if (periodic) cc = ((c % n) + n) % n;
    else if (c < 0 || c >= n) continue;
    a.idx[a.n] = cc;
    a.w[a.n] = w;
    ++a.n;
  }
}
}  // namespace

bool build_stencil(const FluidCells& fc, const std::array<double, 3>& x, double h, Stencil& out) {
  out.clear();
  double xl[3];
  for (int a = 0; a < 3; ++a) {
    xl[a] = (x[a] - fc.origin[a]) / fc.dx;
    if (!std::isfinite(xl[a])) return false;
    if (!fc.periodic[a] && (xl[a] < 0 || xl[a] > fc.n[a])) return false;
  }
  // The support is at most 64 cells per axis: a wider kernel is clipped to 31.5 cells.
  double hh = std::min(h, 31.5);
  for (int attempt = 0; attempt < 4; ++attempt, hh = std::min(2 * hh, 31.5)) {
    Axis ax[3];
    for (int a = 0; a < 3; ++a) axis_weights(xl[a], hh, fc.n[a], fc.periodic[a], ax[a]);
    double sum = 0;
    const std::size_t nx = fc.n[0], ny = fc.n[1];
    const std::size_t most = static_cast<std::size_t>(ax[0].n) * ax[1].n * ax[2].n;
    out.cell.reserve(most);
    out.weight.reserve(most);
    for (int k = 0; k < ax[2].n; ++k)
      for (int j = 0; j < ax[1].n; ++j) {
        const double wjk = ax[1].w[j] * ax[2].w[k];
        const std::size_t row = nx * (ax[1].idx[j] + ny * static_cast<std::size_t>(ax[2].idx[k]));
        for (int i = 0; i < ax[0].n; ++i) {
          const std::int32_t c = fc.cell_of_grid[row + ax[0].idx[i]];
          if (c < 0) continue;
          const double w = ax[0].w[i] * wjk;
          out.cell.push_back(c);
          out.weight.push_back(w);
          sum += w;
        }
      }
    if (sum > 0) {
      const double inv = 1.0 / sum;
      for (double& w : out.weight) w *= inv;
      return true;
    }
    out.clear();
  }
  return false;
}

}  // namespace proppant::coupling::exchange
