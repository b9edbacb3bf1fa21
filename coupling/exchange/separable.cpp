// The separable exchange scheme (docs/coupling.md section 6.2).
#include "coupling/exchange/separable.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

namespace proppant::coupling::exchange {

namespace {
int wrap_index(int c, int n) {
  const int r = c % n;
  return r < 0 ? r + n : r;
}
}  // namespace

void SeparableExchange::set_grid(const FluidCells& fc) {
  fc_ = fc;
  groups_.clear();
  part_.clear();
}

std::int32_t SeparableExchange::fluid_cell(const Group& g, int i, int j, int k) const {
  const std::size_t nx = fc_.n[0], ny = fc_.n[1];
  return fc_.cell_of_grid[static_cast<std::size_t>(g.lo[0] + i) +
                          nx * (static_cast<std::size_t>(g.lo[1] + j) + ny * static_cast<std::size_t>(g.lo[2] + k))];
}

bool SeparableExchange::fluid_at(int i, int j, int k) const {
  const std::size_t nx = fc_.n[0], ny = fc_.n[1];
  return fc_.cell_of_grid[static_cast<std::size_t>(i) + nx * (static_cast<std::size_t>(j) + ny * static_cast<std::size_t>(k))] >= 0;
}

void SeparableExchange::set_particles(std::span<const std::array<double, 3>> pos, std::span<const double> half_width,
                                      std::span<const unsigned char> skip) {
  const std::size_t n = pos.size();
  part_.assign(n, Particle{});
  corners_.resize(n);
  // 1. Trilinear corners, renormalized over the fluid ones.
#pragma omp parallel for schedule(static) if (n > 4096)
  for (std::size_t p = 0; p < n; ++p)
    corners_[p] = !skip.empty() && skip[p] ? Corners{} : trilinear_corners(pos[p], half_width[p]);
  // 2. Groups of equal half-width.
  form_groups(half_width);
  // 3. Regions, local corner indices, normalization.
  bool changed = groups_.size() != region_groups_;
  region_groups_ = groups_.size();
  for (auto& g : groups_) {
    build_region(g, corners_);
    set_local_corners(g);
    if (!g.cache_valid) {
      build_normalization(g);
      changed = true;
    }
  }
  if (changed) collect_region_fluid();
}

SeparableExchange::Corners SeparableExchange::trilinear_corners(const std::array<double, 3>& x,
                                                                double half_width) const {
  const auto& F = fc_;
  Corners C{};
  double xl[3], f[3];
  bool inside = true;
  for (int a = 0; a < 3; ++a) {
    xl[a] = (x[a] - F.origin[a]) / F.dx;
    if (!std::isfinite(xl[a]) || (!F.periodic[a] && (xl[a] < 0 || xl[a] > F.n[a]))) inside = false;
  }
  if (!inside) return C;
  bool valid0[3], valid1[3];
  for (int a = 0; a < 3; ++a) {
    const double t = xl[a] - 0.5;
    const int c = static_cast<int>(std::floor(t));
    f[a] = t - c;
    int c0 = c, c1 = c + 1;
    if (F.periodic[a]) {
      c0 = wrap_index(c0, F.n[a]);
      c1 = wrap_index(c1, F.n[a]);
    }
    valid0[a] = c0 >= 0 && c0 < F.n[a];
    valid1[a] = c1 >= 0 && c1 < F.n[a];
    C.c0[a] = valid0[a] ? c0 : 0;
    C.c1[a] = valid1[a] ? c1 : 0;
  }
  double sum = 0;
  for (int q = 0; q < 8; ++q) {
    double w = 1;
    int ijk[3];
    bool ok = true;
    for (int a = 0; a < 3; ++a) {
      const bool hi = (q >> a) & 1;
      w *= hi ? f[a] : 1 - f[a];
      ok = ok && (hi ? valid1[a] : valid0[a]);
      ijk[a] = hi ? C.c1[a] : C.c0[a];
    }
    if (!ok || w <= 0 || !fluid_at(ijk[0], ijk[1], ijk[2])) w = 0;
    C.w[q] = w;
    sum += w;
  }
  if (sum > 0) {
    for (double& w : C.w) w /= sum;
    C.ok = true;
    return C;
  }
  nearest_fluid_corner(xl, half_width, C);
  return C;
}

void SeparableExchange::nearest_fluid_corner(const double (&xl)[3], double half_width, Corners& C) const {
  // No fluid corner (centre inside a wall voxel): the nearest fluid cell within the kernel's
  // reach takes the whole weight.
  const auto& F = fc_;
  const int R = std::max(1, static_cast<int>(std::ceil(std::min(half_width, 31.5))));
  double best = INFINITY;
  int bc[3] = {0, 0, 0};
  const int base[3] = {static_cast<int>(std::floor(xl[0])), static_cast<int>(std::floor(xl[1])),
                       static_cast<int>(std::floor(xl[2]))};
  for (int dk = -R; dk <= R; ++dk)
    for (int dj = -R; dj <= R; ++dj)
      for (int di = -R; di <= R; ++di) {
        int q[3] = {base[0] + di, base[1] + dj, base[2] + dk};
        bool ok = true;
        for (int a = 0; a < 3; ++a) {
          if (F.periodic[a]) q[a] = wrap_index(q[a], F.n[a]);
          else if (q[a] < 0 || q[a] >= F.n[a]) ok = false;
        }
        if (!ok || !fluid_at(q[0], q[1], q[2])) continue;
        const double d2 = (base[0] + di + 0.5 - xl[0]) * (base[0] + di + 0.5 - xl[0]) +
                          (base[1] + dj + 0.5 - xl[1]) * (base[1] + dj + 0.5 - xl[1]) +
                          (base[2] + dk + 0.5 - xl[2]) * (base[2] + dk + 0.5 - xl[2]);
        if (d2 < best) {
          best = d2;
          bc[0] = q[0];
          bc[1] = q[1];
          bc[2] = q[2];
        }
      }
  if (!(best < INFINITY)) return;
  C.w = {1, 0, 0, 0, 0, 0, 0, 0};
  for (int a = 0; a < 3; ++a) C.c0[a] = C.c1[a] = bc[a];
  C.ok = true;
}

void SeparableExchange::form_groups(std::span<const double> half_width) {
  // Sorted widths, so the order of the groups does not depend on the particles'.
  const std::size_t n = corners_.size();
  std::vector<double> hs;
  for (std::size_t p = 0; p < n; ++p)
    if (corners_[p].ok) {
      const double h = std::min(half_width[p], 31.5);
      if (std::find(hs.begin(), hs.end(), h) == hs.end()) hs.push_back(h);
    }
  std::sort(hs.begin(), hs.end());
  std::vector<Group> groups(hs.size());
  for (std::size_t gi = 0; gi < hs.size(); ++gi) {
    // Keep the group of the same width from the last call: its normalization may still hold.
    auto old = std::find_if(groups_.begin(), groups_.end(), [&](const Group& g) { return g.h == hs[gi]; });
    if (old != groups_.end()) groups[gi] = std::move(*old);
    Group& g = groups[gi];
    g.members.clear();
    if (g.h != hs[gi] || g.tap.empty()) {
      g = Group{};
      g.h = hs[gi];
      g.H = std::max(0, static_cast<int>(std::ceil(g.h)) - 1);
      g.tap.resize(2 * g.H + 1);
      for (int o = -g.H; o <= g.H; ++o) g.tap[o + g.H] = bell(o, g.h);
    }
  }
  groups_ = std::move(groups);
  for (std::size_t p = 0; p < n; ++p) {
    if (!corners_[p].ok) continue;
    const double h = std::min(half_width[p], 31.5);
    const int gi = static_cast<int>(std::lower_bound(hs.begin(), hs.end(), h) - hs.begin());
    part_[p].group = gi;
    groups_[gi].members.push_back(static_cast<std::uint32_t>(p));
  }
}

void SeparableExchange::set_local_corners(const Group& g) {
  for (std::uint32_t p : g.members) {
    const Corners& C = corners_[p];
    Particle& P = part_[p];
    for (int q = 0; q < 8; ++q) {
      P.w[q] = C.w[q];
      if (C.w[q] <= 0) {
        P.local[q] = 0;
        continue;
      }
      int l[3];
      for (int a = 0; a < 3; ++a) l[a] = (((q >> a) & 1) ? C.c1[a] : C.c0[a]) - g.lo[a];
      P.local[q] = static_cast<std::int32_t>(index(g, l[0], l[1], l[2]));
    }
  }
}

void SeparableExchange::collect_region_fluid() {
  region_fluid_.clear();
  for (const auto& g : groups_)
    for (int k = 0; k < g.len[2]; ++k)
      for (int j = g.y0[k]; j < g.y1[k]; ++j)
        for (int i = g.x0[k]; i < g.x1[k]; ++i) {
          const std::int32_t c = fluid_cell(g, i, j, k);
          if (c >= 0) region_fluid_.push_back(c);
        }
}

SeparableExchange::Extent SeparableExchange::region_box(const Group& g, std::span<const Corners> corners) const {
  // The bounding box of the group's corners, grown by H; a periodic axis it would cross is
  // covered whole.
  const int H = g.H;
  std::array<int, 3> mn{INT_MAX, INT_MAX, INT_MAX}, mx{INT_MIN, INT_MIN, INT_MIN};
  for (std::uint32_t p : g.members)
    for (int q = 0; q < 8; ++q) {
      if (corners[p].w[q] <= 0) continue;
      for (int a = 0; a < 3; ++a) {
        const int c = ((q >> a) & 1) ? corners[p].c1[a] : corners[p].c0[a];
        mn[a] = std::min(mn[a], c);
        mx[a] = std::max(mx[a], c);
      }
    }
  Extent e;
  for (int a = 0; a < 3; ++a) {
    const int n = fc_.n[a];
    if (g.members.empty()) {
      e.lo[a] = 0;
      e.len[a] = 0;
      continue;
    }
    if (fc_.periodic[a] && (mn[a] - H < 0 || mx[a] + H > n - 1)) {
      e.wrap[a] = true;
      e.lo[a] = 0;
      e.len[a] = n;
    } else {
      e.lo[a] = std::max(0, mn[a] - H);
      e.len[a] = std::min(n - 1, mx[a] + H) - e.lo[a] + 1;
    }
  }
  return e;
}

void SeparableExchange::layer_rectangles(const Group& g, std::span<const Corners> corners, Extent& e) const {
  // Per z layer: the box of the corners in it, grown by H in x and y, then the union over the
  // layers within H.
  const int H = g.H;
  const auto& lo = e.lo;
  const auto& len = e.len;
  const auto& wrap = e.wrap;
  const int nz = len[2];
  std::vector<int> cx0(nz, INT_MAX), cx1(nz, INT_MIN), cy0(nz, INT_MAX), cy1(nz, INT_MIN);
  for (std::uint32_t p : g.members)
    for (int q = 0; q < 8; ++q) {
      if (corners[p].w[q] <= 0) continue;
      int l[3];
      for (int a = 0; a < 3; ++a) l[a] = (((q >> a) & 1) ? corners[p].c1[a] : corners[p].c0[a]) - lo[a];
      cx0[l[2]] = std::min(cx0[l[2]], l[0]);
      cx1[l[2]] = std::max(cx1[l[2]], l[0]);
      cy0[l[2]] = std::min(cy0[l[2]], l[1]);
      cy1[l[2]] = std::max(cy1[l[2]], l[1]);
    }
  auto& x0 = e.x0;
  auto& x1 = e.x1;
  auto& y0 = e.y0;
  auto& y1 = e.y1;
  x0.assign(nz, INT_MAX);
  x1.assign(nz, INT_MIN);
  y0.assign(nz, INT_MAX);
  y1.assign(nz, INT_MIN);
  for (int kc = 0; kc < nz; ++kc) {
    if (cx1[kc] < cx0[kc]) continue;
    const int bx0 = wrap[0] ? 0 : std::max(0, cx0[kc] - H), bx1 = wrap[0] ? len[0] : std::min(len[0], cx1[kc] + H + 1);
    const int by0 = wrap[1] ? 0 : std::max(0, cy0[kc] - H), by1 = wrap[1] ? len[1] : std::min(len[1], cy1[kc] + H + 1);
    for (int o = -H; o <= H; ++o) {
      int k = kc + o;
      if (wrap[2]) k = wrap_index(k, nz);
      else if (k < 0 || k >= nz) continue;
      x0[k] = std::min(x0[k], bx0);
      x1[k] = std::max(x1[k], bx1);
      y0[k] = std::min(y0[k], by0);
      y1[k] = std::max(y1[k], by1);
    }
  }
  for (int k = 0; k < nz; ++k)
    if (x1[k] <= x0[k]) x0[k] = x1[k] = y0[k] = y1[k] = 0;
}

void SeparableExchange::build_region(Group& g, std::span<const Corners> corners) {
  Extent e = region_box(g, corners);
  layer_rectangles(g, corners, e);
  const bool same = g.cache_valid && e.lo == g.lo && e.len == g.len && e.wrap == g.wrap && e.x0 == g.x0 &&
                    e.x1 == g.x1 && e.y0 == g.y0 && e.y1 == g.y1;
  if (same) return;
  g.lo = e.lo;
  g.len = e.len;
  g.wrap = e.wrap;
  g.x0 = std::move(e.x0);
  g.x1 = std::move(e.x1);
  g.y0 = std::move(e.y0);
  g.y1 = std::move(e.y1);
  g.cells = static_cast<std::size_t>(e.len[0]) * e.len[1] * e.len[2];
  g.cache_valid = false;
  g.mask.resize(g.cells);
  for (auto& v : g.inv_n) v.resize(g.cells);
}

void SeparableExchange::build_normalization(Group& g) const {
  const int H = g.H;
  const std::size_t nx = fc_.n[0], ny = fc_.n[1];
  const auto fluid_global = [&](int a, std::array<int, 3> q, int o) {
    q[a] += o;
    if (fc_.periodic[a]) q[a] = wrap_index(q[a], fc_.n[a]);
    else if (q[a] < 0 || q[a] >= fc_.n[a]) return false;
    return fc_.cell_of_grid[static_cast<std::size_t>(q[0]) + nx * (static_cast<std::size_t>(q[1]) + ny * static_cast<std::size_t>(q[2]))] >= 0;
  };
  const int nz = g.len[2];
#pragma omp parallel for schedule(dynamic, 1)
  for (int k = 0; k < nz; ++k)
    for (int j = g.y0[k]; j < g.y1[k]; ++j)
      for (int i = g.x0[k]; i < g.x1[k]; ++i) {
        const std::size_t l = index(g, i, j, k);
        const std::array<int, 3> q{g.lo[0] + i, g.lo[1] + j, g.lo[2] + k};
        const bool m = fluid_cell(g, i, j, k) >= 0;
        g.mask[l] = m ? 1.0 : 0.0;
        for (int a = 0; a < 3; ++a) {
          if (!m) {
            g.inv_n[a][l] = 0;
            continue;
          }
          double N = 0;
          for (int o = -H; o <= H; ++o)
            if (fluid_global(a, q, o)) N += g.tap[o + H];
          g.inv_n[a][l] = 1.0 / N;
        }
      }
  g.cache_valid = true;
}

void SeparableExchange::pass(Group& g, int axis, const double* post, int src, int nf) const {
  // Called by every thread of the enclosing parallel region (orphaned worksharing): each
  // thread writes whole output lines, every value a gather in a fixed order.
  const int H = g.H, T = 2 * H + 1, nz = g.len[2];
  const double* tap = g.tap.data();
  auto& in = g.buf[src];
  auto& out = g.buf[1 - src];
  std::vector<double> pad;
#pragma omp for schedule(static)
  for (int k = 0; k < nz; ++k) {
    const int xa = g.x0[k], xb = g.x1[k], L = xb - xa;
    if (L <= 0) continue;
    for (int j = g.y0[k]; j < g.y1[k]; ++j) {
      const std::size_t r = index(g, 0, j, k);
      const double* ps = post + r;
      for (int f = 0; f < nf; ++f) {
        double* o = out[f].data() + r;
        std::fill(o + xa, o + xb, 0.0);
        if (axis == 0) {
          // The line with H cells either side: zero outside the rectangle, or the periodic
          // continuation when the axis is covered whole.
          const double* s = in[f].data() + r;
          pad.assign(static_cast<std::size_t>(L + 2 * H), 0.0);
          if (g.wrap[0]) {
            for (int t = 0; t < L + 2 * H; ++t) pad[t] = s[wrap_index(xa - H + t, g.len[0])];
          } else {
            std::copy(s + xa, s + xb, pad.begin() + H);
          }
          const double* pd = pad.data();
          for (int t = 0; t < T; ++t) {
            const double w = tap[t];
            const double* pt = pd + t;
            double* oo = o + xa;
            for (int i = 0; i < L; ++i) oo[i] += w * pt[i];
          }
        } else if (axis == 1) {
          for (int t = 0; t < T; ++t) {
            int j2 = j + t - H;
            if (g.wrap[1]) j2 = wrap_index(j2, g.len[1]);
            else if (j2 < g.y0[k] || j2 >= g.y1[k]) continue;
            const double w = tap[t];
            const double* s = in[f].data() + index(g, 0, j2, k);
            for (int i = xa; i < xb; ++i) o[i] += w * s[i];
          }
        } else {
          for (int t = 0; t < T; ++t) {
            int k2 = k + t - H;
            if (g.wrap[2]) k2 = wrap_index(k2, nz);
            else if (k2 < 0 || k2 >= nz) continue;
            if (j < g.y0[k2] || j >= g.y1[k2]) continue;
            const int ia = std::max(xa, g.x0[k2]), ib = std::min(xb, g.x1[k2]);
            const double w = tap[t];
            const double* s = in[f].data() + index(g, 0, j, k2);
            for (int i = ia; i < ib; ++i) o[i] += w * s[i];
          }
        }
        for (int i = xa; i < xb; ++i) o[i] *= ps[i];
      }
    }
  }
}

namespace {
// Below this many cell-field values a group's passes run on one thread: the barriers would
// cost more than the work.
constexpr std::size_t kParallelValues = 32768;
}  // namespace

std::array<double, SeparableExchange::kMaxFields> SeparableExchange::deposit(
    std::span<const std::span<const double>> value, std::span<const std::span<double>> out) {
  const int nf = static_cast<int>(value.size());
  std::array<double, kMaxFields> total{};
  for (auto& g : groups_) {
    if (g.members.empty()) continue;
    const int nz = g.len[2];
    std::vector<std::array<double, kMaxFields>> part(nz, std::array<double, kMaxFields>{});
    g.buffers(nf);
    const bool par = g.cells * nf >= kParallelValues;
    // The line normalizations are folded into the neighbouring steps: a pass's 1/N of the
    // source goes into the previous step's output (the scatter for x, the x and y passes'
    // post factors for y and z), which equals the mask there since 1/N is 0 off the fluid.
#pragma omp parallel if (par)
    {
#pragma omp single
      {
        for (int k = 0; k < nz; ++k)
          for (int j = g.y0[k]; j < g.y1[k]; ++j) {
            const std::size_t r = index(g, 0, j, k);
            for (int f = 0; f < nf; ++f) std::fill(g.buf[0][f].data() + r + g.x0[k], g.buf[0][f].data() + r + g.x1[k], 0.0);
          }
        // Serial scatter in particle order: the sums do not depend on the thread count.
        const double* inx = g.inv_n[0].data();
        for (std::uint32_t p : g.members) {
          const Particle& P = part_[p];
          for (int f = 0; f < nf; ++f) {
            double* b = g.buf[0][f].data();
            const double v = value[f][p];
            for (int q = 0; q < 8; ++q) b[P.local[q]] += P.w[q] * v * inx[P.local[q]];
          }
        }
      }
      pass(g, 0, g.inv_n[1].data(), 0, nf);
      pass(g, 1, g.inv_n[2].data(), 1, nf);
      pass(g, 2, g.mask.data(), 0, nf);
      const auto& res = g.buf[1];
#pragma omp for schedule(static)
      for (int k = 0; k < nz; ++k)
        for (int j = g.y0[k]; j < g.y1[k]; ++j)
          for (int i = g.x0[k]; i < g.x1[k]; ++i) {
            const std::int32_t c = fluid_cell(g, i, j, k);
            if (c < 0) continue;
            const std::size_t l = index(g, i, j, k);
            for (int f = 0; f < nf; ++f) {
              out[f][c] += res[f][l];
              part[k][f] += res[f][l];
            }
          }
    }
    for (int k = 0; k < nz; ++k)
      for (int f = 0; f < nf; ++f) total[f] += part[k][f];
  }
  return total;
}

void SeparableExchange::interpolate(std::span<const std::span<const double>> field,
                                    std::span<const std::span<double>> out) {
  const int nf = static_cast<int>(field.size());
  for (std::size_t p = 0; p < part_.size(); ++p)
    if (part_[p].group < 0)
      for (int f = 0; f < nf; ++f) out[f][p] = 0;
  for (auto& g : groups_) {
    if (g.members.empty()) continue;
    const int nz = g.len[2];
    const bool par = g.cells * nf >= kParallelValues;
    g.buffers(nf);
#pragma omp parallel if (par)
    {
#pragma omp for schedule(static)
      for (int k = 0; k < nz; ++k)
        for (int j = g.y0[k]; j < g.y1[k]; ++j)
          for (int i = g.x0[k]; i < g.x1[k]; ++i) {
            const std::int32_t c = fluid_cell(g, i, j, k);
            const std::size_t l = index(g, i, j, k);
            for (int f = 0; f < nf; ++f) g.buf[0][f][l] = c >= 0 ? field[f][c] : 0.0;
          }
      // The transposed passes, in reverse order: out(s) = (1/N(s)) sum_t b(t - s) f(t), with f
      // zero off the fluid.
      pass(g, 2, g.inv_n[2].data(), 0, nf);
      pass(g, 1, g.inv_n[1].data(), 1, nf);
      pass(g, 0, g.inv_n[0].data(), 0, nf);
      const auto& res = g.buf[1];
      const std::size_t nm = g.members.size();
#pragma omp for schedule(static)
      for (std::size_t m = 0; m < nm; ++m) {
        const std::uint32_t p = g.members[m];
        const Particle& P = part_[p];
        for (int f = 0; f < nf; ++f) {
          const double* b = res[f].data();
          double s = 0;
          for (int q = 0; q < 8; ++q) s += P.w[q] * b[P.local[q]];
          out[f][p] = s;
        }
      }
    }
  }
}

std::size_t SeparableExchange::mark_cells(std::span<unsigned char> needed, int margin, std::vector<std::int32_t>& list,
                                          bool neighbours) const {
  const std::size_t nx = fc_.n[0], ny = fc_.n[1];
  // Fluid cell at local (i, j, L - off) of group g, wrapped or -1 outside a closed grid.
  const auto cell_at = [&](const Group& g, int i, int j, int k) -> std::int32_t {
    int q[3] = {g.lo[0] + i, g.lo[1] + j, g.lo[2] + k};
    for (int a = 0; a < 3; ++a) {
      if (fc_.periodic[a]) q[a] = wrap_index(q[a], fc_.n[a]);
      else if (q[a] < 0 || q[a] >= fc_.n[a]) return -1;
    }
    return fc_.cell_of_grid[static_cast<std::size_t>(q[0]) + nx * (static_cast<std::size_t>(q[1]) + ny * static_cast<std::size_t>(q[2]))];
  };
  const auto mark = [&](std::int32_t c, unsigned char bit) {
    if (c < 0) return;
    if (!needed[c]) list.push_back(c);
    needed[c] |= bit;
  };
  struct Rect { int x0 = 0, x1 = 0, y0 = 0, y1 = 0; };
  // Per layer (offset by margin + 1): the rectangle of cells read, the region's rectangles of
  // the layers within `margin`, grown by `margin`.
  std::vector<std::vector<Rect>> rects(groups_.size());
  const int off = margin + 1;
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const Group& g = groups_[gi];
    auto& R = rects[gi];
    R.assign(g.members.empty() ? 0 : g.len[2] + 2 * off, Rect{});
    if (g.members.empty()) continue;
    for (int k = 0; k < g.len[2]; ++k) {
      if (g.x1[k] <= g.x0[k]) continue;
      for (int dz = -margin; dz <= margin; ++dz) {
        Rect& r = R[k + dz + off];
        const Rect a{g.x0[k] - margin, g.x1[k] + margin, g.y0[k] - margin, g.y1[k] + margin};
        if (r.x1 <= r.x0) r = a;
        else r = {std::min(r.x0, a.x0), std::max(r.x1, a.x1), std::min(r.y0, a.y0), std::max(r.y1, a.y1)};
      }
    }
    for (int L = 0; L < static_cast<int>(R.size()); ++L)
      for (int j = R[L].y0; j < R[L].y1; ++j)
        for (int i = R[L].x0; i < R[L].x1; ++i) mark(cell_at(g, i, j, L - off), 1);
  }
  const std::size_t marked = list.size();
  if (!neighbours) return marked;
  // Face neighbours of the rectangles: the same rectangle one layer up and down, and the cells
  // just outside its four sides.
  for (std::size_t gi = 0; gi < groups_.size(); ++gi) {
    const Group& g = groups_[gi];
    const auto& R = rects[gi];
    for (int L = 0; L < static_cast<int>(R.size()); ++L) {
      const Rect& r = R[L];
      if (r.x1 <= r.x0) continue;
      for (int dz = -1; dz <= 1; dz += 2)
        for (int j = r.y0; j < r.y1; ++j)
          for (int i = r.x0; i < r.x1; ++i) mark(cell_at(g, i, j, L - off + dz), 2);
      for (int j = r.y0; j < r.y1; ++j) {
        mark(cell_at(g, r.x0 - 1, j, L - off), 2);
        mark(cell_at(g, r.x1, j, L - off), 2);
      }
      for (int i = r.x0; i < r.x1; ++i) {
        mark(cell_at(g, i, r.y0 - 1, L - off), 2);
        mark(cell_at(g, i, r.y1, L - off), 2);
      }
    }
  }
  return marked;
}

std::size_t SeparableExchange::region_cells() const {
  std::size_t s = 0;
  for (const auto& g : groups_)
    for (int k = 0; k < g.len[2]; ++k) s += static_cast<std::size_t>(g.x1[k] - g.x0[k]) * (g.y1[k] - g.y0[k]);
  return s;
}

}  // namespace proppant::coupling::exchange
