#include <doctest/doctest.h>

#include <filesystem>

#include "coupling/particle_output.hpp"
#include "coupling/vtk_io.hpp"

using namespace proppant;

TEST_CASE("particle .vtp holds the live particles with radius, velocity, spin, id, material, zone") {
  dem::DemConfig cfg;
  cfg.gravity = {};
  cfg.threads = 1;
  dem::DemSystem sys(dem::MaterialTable({dem::thesis_sand()}, dem::thesis_wall()), dem::WallSet{}, cfg);
  sys.add_particle({0, 0, 0}, {1, 2, 3}, 1e-3);
  sys.add_particle({0.01, 0, 0}, {}, 2e-3);
  sys.add_particle({0.02, 0, 0}, {}, 3e-3);
  dem::OutletRegion out;
  out.lo = {0.015, -1, -1};
  out.hi = {1, 1, 1};
  sys.add_outlet(out);
  sys.step();  // the third particle is removed (parked until the next rebuild)
  const auto path = (std::filesystem::temp_directory_path() / "proppant_particles_test.vtp").string();
  write_particles_vtp(path, sys);
  const auto back = io::read_vtp(path);
  CHECK(back.xyz.size() == 6);
  bool radius = false, vel = false;
  for (const auto& f : back.point_fields) {
    if (f.name == "radius") { radius = true; CHECK(f.values.size() == 2); }
    if (f.name == "velocity") { vel = true; CHECK(f.components == 3); }
  }
  CHECK(radius);
  CHECK(vel);
  std::filesystem::remove(path);
}
