#include "coupling/dem_materials.hpp"

namespace proppant {

dem::MaterialTable material_table(const Scene& s) {
  const auto& m = s.particles.material;
  dem::Material sand;
  sand.density = m.density;
  sand.youngs = m.youngs_modulus;
  sand.poisson = m.poisson_ratio;
  sand.restitution = m.restitution;
  sand.friction = m.friction;
  sand.rolling_friction = m.rolling_friction;
  sand.cohesion = m.cohesion_energy_density;
  dem::Material wall = sand;
  wall.name = "wall";
  wall.youngs = 2 * s.walls.shear_modulus * (1 + s.walls.poisson_ratio);
  wall.poisson = s.walls.poisson_ratio;
  wall.restitution = s.walls.restitution;
  wall.friction = s.walls.friction;
  wall.rolling_friction = s.walls.rolling_friction;
  return dem::MaterialTable({sand}, wall);
}

dem::SizeDistribution size_distribution(const ParticleSpec& p) {
  if (p.sizes.size() == 1) {
    const auto& c = p.sizes.front();
    return c.d_min == c.d_max ? dem::SizeDistribution::monodisperse(c.d_min)
                              : dem::SizeDistribution::uniform_range(c.d_min, c.d_max);
  }
  std::vector<double> d, f;
  for (const auto& c : p.sizes) {
    d.push_back(0.5 * (c.d_min + c.d_max));
    f.push_back(c.mass_fraction);
  }
  return dem::SizeDistribution::mass_fractions(d, f);
}

}  // namespace proppant
