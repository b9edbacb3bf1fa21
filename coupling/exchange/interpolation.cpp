// Fluid fields at the particles (docs/coupling.md section 4).
#include "coupling/exchange/interpolation.hpp"

namespace proppant::coupling::exchange {

void CellFields::resize(std::size_t n) {
  rho.assign(n, 1.0);
  eps.assign(n, 1.0);
  nu.assign(n, 0.0);
  for (int a = 0; a < 3; ++a) {
    u[a].assign(n, 0.0);
    grad_p[a].assign(n, 0.0);
  }
}

void pressure_gradient(const FluidCells& fc, CellFields& f) {
  const std::size_t nx = fc.n[0], ny = fc.n[1], nz = fc.n[2];
  const std::size_t ng = nx * ny * nz;
  constexpr double kCs2 = 1.0 / 3.0;
  // Fluid cell of the voxel one step along axis a from (i, j, k), or -1.
  const auto neighbour = [&](std::size_t i, std::size_t j, std::size_t k, int a, int s) -> std::int32_t {
    long long c[3] = {static_cast<long long>(i), static_cast<long long>(j), static_cast<long long>(k)};
    c[a] += s;
    const long long n = fc.n[a];
    if (c[a] < 0 || c[a] >= n) {
      if (!fc.periodic[a]) return -1;
      c[a] = (c[a] + n) % n;
    }
    return fc.cell_of_grid[static_cast<std::size_t>(c[0]) + nx * (static_cast<std::size_t>(c[1]) + ny * static_cast<std::size_t>(c[2]))];
  };
#pragma omp parallel for schedule(static) if (ng > 65536)
  for (std::size_t g = 0; g < ng; ++g) {
    const std::int32_t x = fc.cell_of_grid[g];
    if (x < 0) continue;
    const std::size_t i = g % nx, j = (g / nx) % ny, k = g / (nx * ny);
    for (int a = 0; a < 3; ++a) {
      const std::int32_t m = neighbour(i, j, k, a, -1), p = neighbour(i, j, k, a, +1);
      double d = 0;
      if (m >= 0 && p >= 0) d = 0.5 * (f.rho[p] - f.rho[m]);
      else if (p >= 0) d = f.rho[p] - f.rho[x];
      else if (m >= 0) d = f.rho[x] - f.rho[m];
      f.grad_p[a][x] = kCs2 * d;
    }
  }
}

FluidAtParticle interpolate(const Stencil& s, const CellFields& f) {
  FluidAtParticle r;
  if (s.empty()) return r;
  double U[3] = {0, 0, 0}, gp[3] = {0, 0, 0}, eps = 0, nu = 0, rho = 0;
  for (std::size_t k = 0; k < s.cell.size(); ++k) {
    const std::size_t c = s.cell[k];
    const double w = s.weight[k];
    for (int a = 0; a < 3; ++a) {
      U[a] += w * f.u[a][c];
      gp[a] += w * f.grad_p[a][c];
    }
    eps += w * f.eps[c];
    nu += w * f.nu[c];
    rho += w * f.rho[c];
  }
  for (int a = 0; a < 3; ++a) {
    r.u_f[a] = U[a] / eps;
    r.grad_p[a] = gp[a];
  }
  r.eps = eps;
  r.nu = nu;
  r.rho = rho;
  return r;
}

}  // namespace proppant::coupling::exchange
