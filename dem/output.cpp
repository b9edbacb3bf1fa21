#include "dem/output.hpp"

#include "dem/system.hpp"

namespace proppant::dem {

void fill_particle_arrays(const DemSystem& system, ParticleArrays& out) {
  const ParticleData& pd = system.particles();
  out = ParticleArrays{};
  for (std::size_t i = 0; i < pd.size(); ++i) {
    if (pd.parked[i]) continue;
    for (int a = 0; a < 3; ++a) {
      out.xyz.push_back(pd.pos[i][a]);
      out.velocity.push_back(pd.vel[i][a]);
      out.omega.push_back(pd.omega[i][a]);
    }
    out.radius.push_back(pd.radius[i]);
    out.id.push_back(pd.id[i]);
    out.material.push_back(pd.material[i]);
    out.zone.push_back(pd.zone[i]);
  }
}

}  // namespace proppant::dem
