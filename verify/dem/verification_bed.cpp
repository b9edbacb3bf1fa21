#include "verify/dem/verification_bed.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "dem/timestep.hpp"
#include "verify/dem/verification_pour.hpp"

namespace proppant::dem {

namespace {
// Volume of the part of a sphere (centre height zc, radius r) between heights a < b.
double slice_volume(double zc, double r, double a, double b) {
  const double lo = std::max(a, zc - r) - zc, hi = std::min(b, zc + r) - zc;
  if (hi <= lo) return 0;
  auto prim = [r](double t) { return std::numbers::pi * (r * r * t - t * t * t / 3); };
  return prim(hi) - prim(lo);
}
}  // namespace

BedMeasure measure_bed(const std::vector<Vec3>& x, const std::vector<double>& r,
                       const SlotScene& s) {
  const double x0 = 0.1 * s.length, x1 = 0.9 * s.length, dz = 0.25 * s.diameter;
  double top = 0;
  for (std::size_t i = 0; i < x.size(); ++i) top = std::max(top, x[i].z + r[i]);
  const int nz = static_cast<int>(top / dz) + 2;
  std::vector<double> phi(nz, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (x[i].x < x0 || x[i].x > x1) continue;
    const int k0 = std::max(0, static_cast<int>((x[i].z - r[i]) / dz));
    const int k1 = std::min(nz - 1, static_cast<int>((x[i].z + r[i]) / dz));
    for (int k = k0; k <= k1; ++k) phi[k] += slice_volume(x[i].z, r[i], k * dz, (k + 1) * dz);
  }
  for (auto& p : phi) p /= (x1 - x0) * s.aperture * dz;
  BedMeasure m;
  // First estimate of the height from the half-maximum crossing, then the interior mean.
  const double pmax = *std::max_element(phi.begin(), phi.end());
  auto crossing = [&](double level) {
    for (int k = nz - 1; k > 0; --k)
      if (phi[k - 1] >= level) {
        const double f = (phi[k - 1] - level) / std::max(phi[k - 1] - phi[k], 1e-300);
        return (k - 0.5 + f) * dz;
      }
    return 0.0;
  };
  double h = crossing(0.5 * pmax);
  double sum = 0;
  int cnt = 0;
  for (int k = 0; k < nz; ++k) {
    const double zc = (k + 0.5) * dz;
    if (zc > 3 * s.diameter && zc < h - 3 * s.diameter) { sum += phi[k]; ++cnt; }
  }
  m.solid_fraction = cnt ? sum / cnt : pmax;
  m.height = crossing(0.5 * m.solid_fraction);
  return m;
}

std::vector<double> heap_profile(const std::vector<Vec3>& x, const std::vector<double>& r,
                                 const SlotScene& s) {
  const int nb = static_cast<int>(s.length / kHeapBin);
  std::vector<double> h(nb, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int b = std::clamp(static_cast<int>(x[i].x / kHeapBin), 0, nb - 1);
    h[b] = std::max(h[b], x[i].z + r[i]);
  }
  const double floor_z = floor_height(s);
  for (auto& v : h) v = std::max(0.0, v - floor_z);
  return h;
}

HeapMeasure measure_heap(const std::vector<Vec3>& x, const std::vector<double>& r,
                         const SlotScene& s) {
  const double bin = kHeapBin;
  const std::vector<double> h = heap_profile(x, r, s);
  const int nb = static_cast<int>(h.size());
  HeapMeasure m;
  const int peak = static_cast<int>(std::max_element(h.begin(), h.end()) - h.begin());
  m.peak = h[peak];
  auto flank = [&](int dir) {
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    int n = 0, b_first = -1, b_last = -1;
    for (int b = peak; b >= 0 && b < nb; b += dir) {
      if (h[b] < 0.2 * m.peak || h[b] > 0.8 * m.peak) continue;
      const double xc = (b + 0.5) * bin;
      sx += xc; sy += h[b]; sxx += xc * xc; sxy += xc * h[b];
      ++n;
      if (b_first < 0) b_first = b;
      b_last = b;
    }
    if (n < 2) return 0.0;
    m.fit_length += 0.5 * (std::abs(b_last - b_first) + 1) * bin;
    const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    return std::atan(std::abs(slope)) * 180 / std::numbers::pi;
  };
  m.angle_left = flank(-1);
  m.angle_right = flank(+1);
  m.angle = 0.5 * (m.angle_left + m.angle_right);
  return m;
}

namespace {
constexpr SlotVariant kAll[] = {
    SlotVariant::bed, SlotVariant::heap, SlotVariant::heap_no_rolling, SlotVariant::heap_rough,
    SlotVariant::pour, SlotVariant::pour_no_rolling, SlotVariant::pour_high_friction,
    SlotVariant::pour_rough, SlotVariant::pour_rough_no_rolling, SlotVariant::pour_rough_high_friction,
    SlotVariant::cg_bed};
}  // namespace

const char* variant_name(SlotVariant v) {
  switch (v) {
    case SlotVariant::bed: return "bed";
    case SlotVariant::heap: return "heap";
    case SlotVariant::heap_no_rolling: return "heap-mur0";
    case SlotVariant::heap_rough: return "heap-rough";
    case SlotVariant::pour: return "pour";
    case SlotVariant::pour_no_rolling: return "pour-mur0";
    case SlotVariant::pour_high_friction: return "pour-mu05";
    case SlotVariant::pour_rough: return "pour-rough";
    case SlotVariant::pour_rough_no_rolling: return "pour-rough-mur0";
    case SlotVariant::pour_rough_high_friction: return "pour-rough-mu05";
    case SlotVariant::cg_bed: return "cg-bed";
  }
  return "?";
}

bool parse_variant(const std::string& name, SlotVariant& v) {
  for (auto c : kAll)
    if (name == variant_name(c)) { v = c; return true; }
  return false;
}

bool is_pour(SlotVariant v) { return std::string(variant_name(v)).rfind("pour", 0) == 0; }
bool is_bed(SlotVariant v) { return v == SlotVariant::bed || v == SlotVariant::cg_bed; }

SlotScene variant_scene(SlotVariant v, std::size_t particles, double coarse_grain) {
  SlotScene s;
  const double cube = coarse_grain * coarse_grain * coarse_grain;
  const auto parcels = static_cast<std::size_t>(std::lround(static_cast<double>(particles) / cube));
  s.particles = parcels;
  s.seed = 11;
  s.rough_diameter = s.diameter;  // the floor's roughness is geometry: not coarse-grained
  s.diameter *= coarse_grain;
  s.coarse_grain = coarse_grain;
  if (v == SlotVariant::cg_bed) s.length = 0.05;
  if (is_pour(v)) {
    s.particles = 0;
    s.pour.count = parcels;
    s.pour.rate = parcel_rate(s.pour.rate, coarse_grain);
    s.rough_floor = v == SlotVariant::pour_rough || v == SlotVariant::pour_rough_no_rolling ||
                    v == SlotVariant::pour_rough_high_friction;
  } else if (!is_bed(v)) {
    s.x_lo = 0.5 * s.length - 5e-3;
    s.x_hi = 0.5 * s.length + 5e-3;
    s.z_lo = 2e-3;
    s.speed = 0.01;
    s.rough_floor = v == SlotVariant::heap_rough;
  }
  return s;
}

MaterialTable variant_materials(SlotVariant v) {
  Material sand = thesis_sand(), wall = thesis_wall();
  if (v == SlotVariant::heap_no_rolling || v == SlotVariant::pour_no_rolling ||
      v == SlotVariant::pour_rough_no_rolling)
    sand.rolling_friction = wall.rolling_friction = 0;
  if (v == SlotVariant::pour_high_friction || v == SlotVariant::pour_rough_high_friction) {
    sand.name = "rough sand (not the thesis material)";
    sand.friction = wall.friction = 0.5;
    sand.rolling_friction = wall.rolling_friction = 0.1;
  }
  return MaterialTable({sand}, wall);
}

double variant_end_time(SlotVariant v) {
  if (is_pour(v)) {
    const SlotScene s = variant_scene(v, 6000);
    return s.pour.count / s.pour.rate + s.pour.settle;
  }
  return is_bed(v) ? (v == SlotVariant::cg_bed ? 0.1 : 0.08) : 0.2;
}

SlotRun run_slot_variant(SlotVariant v, std::size_t particles, int threads, double coarse_grain) {
  const SlotScene s = variant_scene(v, particles, coarse_grain);
  const MaterialTable t = variant_materials(v);
  DemConfig cfg;
  cfg.dt = auto_timestep(t, 0.5 * s.diameter, 0.0).dt_rayleigh;
  cfg.threads = threads;
  auto sys = make_slot_system(s, t, cfg);
  if (is_pour(v)) run_pour(sys, s);
  else sys.run(static_cast<std::uint64_t>(variant_end_time(v) / cfg.dt));
  std::vector<Vec3> x;
  std::vector<double> r;
  const auto& pd = sys.particles();
  for (std::size_t i = 0; i < pd.size(); ++i)
    if (pd.inv_mass[i] > 0) { x.push_back(pd.pos[i]); r.push_back(pd.radius[i]); }
  SlotRun run;
  run.particles = x.size();
  run.kinetic_energy = sys.kinetic_energy();
  run.steps = sys.counters().steps;
  run.dt = cfg.dt;
  if (is_bed(v)) {
    run.bed = measure_bed(x, r, s);
  } else {
    run.heap = measure_heap(x, r, s);
    run.profile = heap_profile(x, r, s);
  }
  return run;
}

}  // namespace proppant::dem
