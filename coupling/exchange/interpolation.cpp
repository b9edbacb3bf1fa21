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

namespace {
// grad p of fluid cell x at voxel g = i + n0 (j + n1 k): central difference of c_s^2 rho,
// one-sided next to a non-fluid voxel, zero with no fluid neighbour on the axis.
inline void gradient_at(const FluidCells& fc, CellFields& f, std::int32_t x, long long g, const long long q[3]) {
  const long long n[3] = {fc.n[0], fc.n[1], fc.n[2]};
  const long long stride[3] = {1, n[0], n[0] * n[1]};
  constexpr double kCs2 = 1.0 / 3.0;
  // Fluid cell of the voxel one step along axis a (sign s), or -1.
  const auto neighbour = [&](long long qa, int a, int s) -> std::int32_t {
    const long long e = qa + s;
    if (e < 0 || e >= n[a]) {
      if (!fc.periodic[a]) return -1;
      return fc.cell_of_grid[static_cast<std::size_t>(g - s * (n[a] - 1) * stride[a])];
    }
    return fc.cell_of_grid[static_cast<std::size_t>(g + s * stride[a])];
  };
  for (int a = 0; a < 3; ++a) {
    const std::int32_t m = neighbour(q[a], a, -1), p = neighbour(q[a], a, +1);
    double d = 0;
    if (m >= 0 && p >= 0) d = 0.5 * (f.rho[p] - f.rho[m]);
    else if (p >= 0) d = f.rho[p] - f.rho[x];
    else if (m >= 0) d = f.rho[x] - f.rho[m];
    f.grad_p[a][x] = kCs2 * d;
  }
}
}  // namespace

void pressure_gradient(const FluidCells& fc, CellFields& f, std::span<const unsigned char> only) {
  const long long n[3] = {fc.n[0], fc.n[1], fc.n[2]};
#pragma omp parallel for schedule(static) if (n[0] * n[1] * n[2] > 65536)
  for (long long k = 0; k < n[2]; ++k)
  for (long long j = 0; j < n[1]; ++j)
  for (long long i = 0; i < n[0]; ++i) {
    const long long g = i + n[0] * (j + n[1] * k);
    const std::int32_t x = fc.cell_of_grid[static_cast<std::size_t>(g)];
    if (x < 0 || (!only.empty() && !(only[x] & 1))) continue;
    const long long q[3] = {i, j, k};
    gradient_at(fc, f, x, g, q);
  }
}

void pressure_gradient(const FluidCells& fc, CellFields& f, std::span<const std::int32_t> cells,
                       std::span<const std::uint32_t> grid_of_cell) {
  const long long nx = fc.n[0], ny = fc.n[1];
  const std::size_t m = cells.size();
#pragma omp parallel for schedule(static) if (m > 4096)
  for (std::size_t t = 0; t < m; ++t) {
    const std::int32_t x = cells[t];
    const long long g = grid_of_cell[static_cast<std::size_t>(x)];
    const long long q[3] = {g % nx, (g / nx) % ny, g / (nx * ny)};
    gradient_at(fc, f, x, g, q);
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

namespace {
inline void pack_cell(const CellFields& f, std::size_t c, double* p) {
  for (int a = 0; a < 3; ++a) {
    p[a] = f.u[a][c];
    p[3 + a] = f.grad_p[a][c];
  }
  p[6] = f.eps[c];
  p[7] = f.nu[c];
  p[8] = f.rho[c];
}
}  // namespace

void PackedCellFields::pack(const CellFields& f, std::span<const unsigned char> needed) {
  const std::size_t n = f.rho.size();
  v.resize(kPacked * n);
#pragma omp parallel for schedule(static) if (n > 65536)
  for (std::size_t c = 0; c < n; ++c) {
    if (!needed.empty() && !needed[c]) continue;
    pack_cell(f, c, &v[kPacked * c]);
  }
}

void PackedCellFields::pack(const CellFields& f, std::span<const std::int32_t> cells) {
  v.resize(kPacked * f.rho.size());
  const std::size_t m = cells.size();
#pragma omp parallel for schedule(static) if (m > 16384)
  for (std::size_t t = 0; t < m; ++t) {
    const std::size_t c = static_cast<std::size_t>(cells[t]);
    pack_cell(f, c, &v[kPacked * c]);
  }
}

FluidAtParticle interpolate(const Stencil& s, const PackedCellFields& f) {
  FluidAtParticle r;
  if (s.empty()) return r;
  double U[3] = {0, 0, 0}, gp[3] = {0, 0, 0}, eps = 0, nu = 0, rho = 0;
  const double* base = f.v.data();
  for (std::size_t k = 0; k < s.cell.size(); ++k) {
    const double* p = base + PackedCellFields::kPacked * static_cast<std::size_t>(s.cell[k]);
    const double w = s.weight[k];
    for (int a = 0; a < 3; ++a) {
      U[a] += w * p[a];
      gp[a] += w * p[3 + a];
    }
    eps += w * p[6];
    nu += w * p[7];
    rho += w * p[8];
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
