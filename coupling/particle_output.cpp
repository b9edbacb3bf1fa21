#include "coupling/particle_output.hpp"

#include "coupling/vtk_io.hpp"
#include "dem/output.hpp"

namespace proppant {

void write_particles_vtp(const std::string& path, const dem::DemSystem& system) {
  dem::ParticleArrays a;
  dem::fill_particle_arrays(system, a);
  io::write_vtp(path, a.xyz,
                {{"radius", 1, std::move(a.radius)},
                 {"velocity", 3, std::move(a.velocity)},
                 {"angular_velocity", 3, std::move(a.omega)},
                 {"id", 1, std::move(a.id)},
                 {"material", 1, std::move(a.material)},
                 {"zone", 1, std::move(a.zone)}});
}

}  // namespace proppant
