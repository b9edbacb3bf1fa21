#pragma once
// DEM particles -> .vtp (the adapter between dem/'s plain output arrays and the VTK writer):
// point data radius, velocity, angular_velocity, id, material, zone (docs/physics.md section 7).
#include <string>

#include "dem/system.hpp"

namespace proppant {

void write_particles_vtp(const std::string& path, const dem::DemSystem& system);

}  // namespace proppant
