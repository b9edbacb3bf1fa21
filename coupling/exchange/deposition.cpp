// Deposition and spreading with the kernel's stencils (docs/coupling.md section 2).
#include "coupling/exchange/deposition.hpp"

#include <algorithm>

namespace proppant::coupling::exchange {

void build_stencils(const FluidCells& fc, std::span<const std::array<double, 3>> pos,
                    std::span<const double> half_width, std::span<const unsigned char> skip,
                    std::vector<Stencil>& stencils) {
  const std::size_t n = pos.size();
  stencils.resize(n);
#pragma omp parallel for schedule(dynamic, 16) if (n > 64)
  for (std::size_t i = 0; i < n; ++i) {
    if (!skip.empty() && skip[i]) {
      stencils[i].clear();
      continue;
    }
    build_stencil(fc, pos[i], half_width[i], stencils[i]);
  }
}

void stencil_cells(std::span<const Stencil> stencils, std::span<unsigned char> mark, std::vector<std::int32_t>& cells) {
  cells.clear();
  for (const Stencil& s : stencils)
    for (auto c : s.cell)
      if (!mark[c]) {
        mark[c] = 1;
        cells.push_back(c);
      }
  for (auto c : cells) mark[c] = 0;
}

namespace {
DepositResult add_solid_fraction(std::span<const Stencil> stencils, std::span<const double> volume,
                                 double cell_volume, std::span<double> alpha_s) {
  DepositResult r;
  const double inv = 1.0 / cell_volume;
  // Serial scatter: the sums do not depend on the thread count (deterministic runs).
  for (std::size_t i = 0; i < stencils.size(); ++i) {
    const Stencil& s = stencils[i];
    r.volume_particles += volume[i];
    if (s.empty()) {
      ++r.missed;
      r.volume_missed += volume[i];
      continue;
    }
    double wsum = 0;
    for (std::size_t k = 0; k < s.cell.size(); ++k) {
      alpha_s[s.cell[k]] += volume[i] * s.weight[k] * inv;
      wsum += s.weight[k];
    }
    r.volume_deposited += volume[i] * wsum;
  }
  return r;
}
}  // namespace

DepositResult deposit_solid_fraction(std::span<const Stencil> stencils, std::span<const double> volume,
                                     double cell_volume, std::span<double> alpha_s) {
  std::fill(alpha_s.begin(), alpha_s.end(), 0.0);
  return add_solid_fraction(stencils, volume, cell_volume, alpha_s);
}

DepositResult deposit_solid_fraction(std::span<const Stencil> stencils, std::span<const double> volume,
                                     double cell_volume, std::span<double> alpha_s,
                                     std::span<const std::int32_t> nonzero) {
  for (auto c : nonzero) alpha_s[c] = 0;
  return add_solid_fraction(stencils, volume, cell_volume, alpha_s);
}

void fluid_fraction(std::span<const double> alpha_s, double eps_min, std::span<double> eps) {
  for (std::size_t c = 0; c < alpha_s.size(); ++c) eps[c] = std::max(1.0 - alpha_s[c], eps_min);
}

void fluid_fraction(std::span<const double> alpha_s, double eps_min, std::span<double> eps,
                    std::span<const std::int32_t> cells) {
  for (auto c : cells) eps[c] = std::max(1.0 - alpha_s[c], eps_min);
}

std::array<double, 3> spread_vectors(std::span<const Stencil> stencils,
                                     std::span<const std::array<double, 3>> value, double scale,
                                     std::array<std::span<double>, 3> field) {
  std::array<double, 3> total{0, 0, 0};
  for (std::size_t i = 0; i < stencils.size(); ++i) {
    const Stencil& s = stencils[i];
    for (std::size_t k = 0; k < s.cell.size(); ++k)
      for (int a = 0; a < 3; ++a) {
        const double v = value[i][a] * scale * s.weight[k];
        field[a][s.cell[k]] += v;
        total[a] += v;
      }
  }
  return total;
}

DepositSpreadResult deposit_and_spread(std::span<const Stencil> stencils, std::span<const double> volume,
                                       double cell_volume, std::span<const std::array<double, 3>> value,
                                       double scale, std::span<double> acc) {
  std::fill(acc.begin(), acc.end(), 0.0);
  DepositSpreadResult out;
  DepositResult& r = out.deposit;
  const double inv = 1.0 / cell_volume;
  for (std::size_t i = 0; i < stencils.size(); ++i) {
    const Stencil& s = stencils[i];
    r.volume_particles += volume[i];
    if (s.empty()) {
      ++r.missed;
      r.volume_missed += volume[i];
      continue;
    }
    double wsum = 0;
    for (std::size_t k = 0; k < s.cell.size(); ++k) {
      double* p = &acc[4 * static_cast<std::size_t>(s.cell[k])];
      const double w = s.weight[k];
      p[0] += volume[i] * w * inv;
      wsum += w;
      for (int a = 0; a < 3; ++a) {
        const double v = value[i][a] * scale * w;
        p[1 + a] += v;
        out.spread[a] += v;
      }
    }
    r.volume_deposited += volume[i] * wsum;
  }
  return out;
}

}  // namespace proppant::coupling::exchange
