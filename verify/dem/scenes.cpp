#include "verify/dem/scenes.hpp"

#include <cmath>
#include <stdexcept>

namespace proppant::dem {

void add_slot_walls(const SlotScene& s, WallSet& walls) {
  walls.add_box_container({0, 0, 0}, {s.length, s.aperture, s.height});
}

std::size_t fill_slot(const SlotScene& s, DemSystem& system, int material) {
  const double d = s.diameter, r = 0.5 * d, sp = s.spacing * d;
  Random rng(s.seed);
  double z0 = r + sp * 0.5 * (s.spacing - 1) + s.z_lo;
  if (s.rough_floor) {
    const double df = floor_height(s), rf = 0.5 * df;
    const int nx = static_cast<int>(std::floor(s.length / df)), ny = static_cast<int>(std::floor(s.aperture / df));
    const double ox = 0.5 * (s.length - nx * df) + rf, oy = 0.5 * (s.aperture - ny * df) + rf;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) system.add_particle({ox + i * df, oy + j * df, rf}, {}, rf, material, true);
    z0 += df;
  }
  if (s.particles == 0) return 0;
  const double x_hi = s.x_hi > s.x_lo ? s.x_hi : s.length;
  const int nx = static_cast<int>(std::floor((x_hi - s.x_lo - d - 2 * s.jitter * d) / sp)) + 1;
  const int ny = static_cast<int>(std::floor((s.aperture - d - 2 * s.jitter * d) / sp)) + 1;
  const double ox = s.x_lo + 0.5 * (x_hi - s.x_lo - (nx - 1) * sp);
  const double oy = 0.5 * (s.aperture - (ny - 1) * sp);
  std::size_t added = 0;
  for (int k = 0; added < s.particles; ++k) {
    const double z = z0 + k * sp;
    if (z + r > s.height) throw std::runtime_error("fill_slot: the particles do not fit in the slot");
    for (int j = 0; j < ny && added < s.particles; ++j)
      for (int i = 0; i < nx && added < s.particles; ++i) {
        const Vec3 x{ox + i * sp + s.jitter * d * (2 * rng.uniform() - 1),
                     oy + j * sp + s.jitter * d * (2 * rng.uniform() - 1),
                     z + s.jitter * d * (2 * rng.uniform() - 1)};
        const Vec3 v{s.speed * (2 * rng.uniform() - 1), s.speed * (2 * rng.uniform() - 1),
                     s.speed * (2 * rng.uniform() - 1)};
        system.add_particle(x, v, r, material);
        ++added;
      }
  }
  return added;
}

double floor_height(const SlotScene& s) {
  if (!s.rough_floor) return 0;
  return s.rough_diameter > 0 ? s.rough_diameter : s.diameter;
}

DemSystem make_slot_system(const SlotScene& s, const MaterialTable& table, const DemConfig& cfg) {
  WallSet walls;
  add_slot_walls(s, walls);
  DemSystem sys(table, std::move(walls), cfg);
  fill_slot(s, sys);
  return sys;
}

}  // namespace proppant::dem
