// Assembly of a run with particles (coupling/driver/assembly.hpp): the DEM built from the scene
// has the voxel walls, the particle inlet on the inlet patch's fluid-side face, one removal
// region per outlet plus one behind each inlet, a parcel rate of rate / cg^3 and a step that
// divides the LBM step exactly; the LBM configuration has the fluid fraction and force fields.
#include <doctest/doctest.h>
#include "test_files.hpp"

#include <cmath>

#include "coupling/app/case_loader.hpp"
#include "coupling/driver/assembly.hpp"
#include "coupling/fluid_run.hpp"

using namespace proppant;

TEST_CASE("assembly: modes follow the scene, a fluid-only scene is FluidOnly") {
  CHECK(driver::mode_of(app::load_scene(test_files::kGoodSmall)) == driver::Mode::TwoWay);
  CHECK(driver::mode_of(app::load_scene(test_files::kGoodSmall, {"coupling.mode=one_way"})) == driver::Mode::OneWay);
  CHECK(driver::mode_of(app::load_scene(test_files::kGoodSmall, {"particles.enabled=false"})) == driver::Mode::FluidOnly);
}

TEST_CASE("assembly: DEM sub-steps divide the LBM step and stay below the stable DEM step") {
  CHECK(driver::dem_substeps(1e-4, 1e-5) == 10);
  CHECK(driver::dem_substeps(1e-4, 1.1e-5) == 10);
  CHECK(driver::dem_substeps(1e-4, 0.99e-5) == 11);
  CHECK(driver::dem_substeps(1e-5, 1e-4) == 1);
}

TEST_CASE("assembly: the DEM of the small slot: inlet patch, removal regions, parcel rate, step") {
  const Scene s = app::load_scene(test_files::kGoodSmall, {"particles.coarse_graining=2"});
  const Units u(s.voxel_size, 4e-4, s.fluid.density);
  driver::DemInputs in;
  in.particle_rate = 800;
  in.dem_dt_max = 3e-5;
  in.threads = 1;
  const auto a = driver::build_dem(s, u, in);
  REQUIRE(a.dem);
  CHECK(a.substeps == 14);
  CHECK(a.dem->dt() * a.substeps == doctest::Approx(4e-4).epsilon(1e-12));
  CHECK(a.dem->dt() <= 3e-5);
  CHECK(a.parcel_rate == doctest::Approx(100.0));
  REQUIRE(a.dem->inlets().size() == 1);
  const auto& p = a.dem->inlets()[0].patch();
  CHECK(p.axis == 0);
  CHECK(p.side == 1);
  CHECK(p.position == doctest::Approx(0.0).epsilon(1e-12));  // the slot's x- face
  CHECK(p.lo.y == doctest::Approx(0.0));
  CHECK(p.hi.y == doctest::Approx(0.004));
  CHECK(p.hi.z == doctest::Approx(0.01));
  CHECK(p.velocity.x == doctest::Approx(0.1));
  CHECK(p.coarse_grain == 2.0);
  REQUIRE(a.outlet_names.size() == 2);
  CHECK(a.outlet_names[0] == "outlet");
  CHECK(a.outlet_names[1] == "inlet_backflow");
  // The outlet region starts at the slot's x+ face; the backflow region ends at its x- face.
  CHECK(a.dem->outlets()[0].lo.x == doctest::Approx(0.02));
  CHECK(a.dem->outlets()[0].contains({0.0201, 0.002, 0.005}));
  CHECK_FALSE(a.dem->outlets()[0].contains({0.0199, 0.002, 0.005}));
  CHECK(a.dem->outlets()[1].contains({-0.0001, 0.002, 0.005}));
  CHECK_FALSE(a.dem->outlets()[1].contains({0.0001, 0.002, 0.005}));
  CHECK(a.dem->walls().size() > 0);
}

TEST_CASE("assembly: the coupled LBM configuration turns on the fluid fraction and force fields only") {
  const Scene s = app::load_scene(test_files::kGoodSmall);
  const Units u(s.voxel_size, 4e-4, s.fluid.density);
  const auto c = driver::coupled_fluid_config(s, u);
  const auto f = fluid_config(s, u);
  CHECK(c.epsilon_field);
  CHECK(c.force_field);
  CHECK_FALSE(f.epsilon_field);
  CHECK_FALSE(f.force_field);
  CHECK(c.collision == f.collision);
}
