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

}  // namespace proppant
