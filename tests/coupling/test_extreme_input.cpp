// Extreme but valid input (docs/robustness.md): each is refused by `proppant check` with what it
// would cost, or runs; never a crash, an internal error or an out-of-memory kill.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "run_cli.hpp"

namespace {

const std::string kSmall = std::string(PROPPANT_TEST_DATA) + "/good_small.toml";

bool clean(const CliResult& r) {
  return (r.code == 0 || r.code == 2 || r.code == 3) && r.out.find("internal error") == std::string::npos;
}

}  // namespace

TEST_CASE("a geometry of one fluid voxel is checked and runs") {
  const auto dir = std::filesystem::temp_directory_path() / ("proppant_extreme_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "one_voxel.toml").string();
  std::ofstream(path) << "[geometry]\nvoxel_size = 1e-3\n[[geometry.box]]\nname = \"v\"\nmin = [0.0, 0.0, 0.0]\n"
                         "max = [1e-3, 1e-3, 1e-3]\n[[boundaries.inlet]]\nbox = \"v\"\nface = \"x-\"\nvelocity = 0.01\n"
                         "[[boundaries.outlet]]\nbox = \"v\"\nface = \"x+\"\n[fluid]\nrheology = \"newtonian\"\n"
                         "viscosity = 0.05\n[lattice]\ndt = 1e-3\n[run]\nend_time = 0.05\n";
  auto c = run_cli("check " + path);
  CHECK_MESSAGE(clean(c), c.out);
  CHECK(c.out.find("1 fluid cells") != std::string::npos);
  auto r = run_cli("run " + path + " --out " + (dir / "out").string());
  CHECK_MESSAGE(r.code == 0, r.out);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a fracture thinner than a particle is refused: no particle fits") {
  auto r = run_cli("check " + kSmall + " --set particles.diameter=5e-3");
  CHECK(r.code == 2);
  // The loader refuses it at the key that set it (coupling/app/case_loader.cpp: grains that fit).
  CHECK(r.out.find("particles.diameter") != std::string::npos);
  CHECK(r.out.find("does not fit the 4 mm aperture") != std::string::npos);
}

TEST_CASE("a billion requested particles is refused with the memory it would take, even with --force") {
  for (const std::string force : {"", " --force"}) {
    auto r = run_cli("check " + kSmall + " --set particles.rate=1e9 --set run.end_time=1" + force);
    CHECK(r.code == 2);
    CHECK(r.out.find("the run needs about") != std::string::npos);
    CHECK(r.out.find("GiB") != std::string::npos);
    CHECK(r.out.find("--force does not override this") != std::string::npos);
  }
}

TEST_CASE("an end time of 1e9 s is refused with its step count and wall time") {
  // Fluid alone: 1.4e12 steps of 800 cells, about 190 days.
  auto r = run_cli("check " + kSmall + " --set run.end_time=1e9 --set particles.enabled=false");
  CHECK(r.code == 2);
  CHECK(r.out.find("1.42e+12 LBM steps") != std::string::npos);
  CHECK(r.out.find("days of wall time") != std::string::npos);
  CHECK(r.out.find("cost            ~4.5") != std::string::npos);
  // With the particles: their memory (rate x end_time parcels) is beyond any machine.
  r = run_cli("check " + kSmall + " --set run.end_time=1e9 --force");
  CHECK(r.code == 2);
  CHECK(r.out.find("GiB at 1 KiB per particle") != std::string::npos);
  // Beyond a 64-bit step counter.
  r = run_cli("check " + kSmall + " --set run.end_time=1e12 --set lattice.dt=1e-9 --set particles.enabled=false --force");
  CHECK(r.code == 2);
  CHECK(r.out.find("more than a 64-bit step counter holds") != std::string::npos);
}

TEST_CASE("a voxel size that would make a grid larger than the limit is refused before allocating") {
  auto r = run_cli("check " + kSmall + " --set geometry.voxel_size=1e-6");
  CHECK(r.code == 2);
  CHECK(r.out.find("voxels") != std::string::npos);
  CHECK(r.out.find("use a larger voxel size") != std::string::npos);
  auto far = run_cli("check " + kSmall + " --set geometry.voxel_size=1e-9");
  CHECK(clean(far));
  CHECK(far.code == 2);
}

TEST_CASE("the cost estimate adds the DEM and the exchange to the fluid for a scene with particles, and only the fluid without") {
  // docs/robustness.md "Cost estimate": the DEM term grows as (rate x end_time)^2 / 2 with the
  // parcels inside, so doubling the end time must more than double it.
  auto hours = [](const std::string& out, const std::string& key) {
    const auto at = out.find(key);
    REQUIRE(at != std::string::npos);
    return std::stod(out.substr(out.find('~', at) + 1));
  };
  auto a = run_cli("check " + kSmall + " --set run.end_time=0.5");
  auto b = run_cli("check " + kSmall + " --set run.end_time=1");
  REQUIRE(clean(a));
  REQUIRE(clean(b));
  const double dem_a = hours(a.out, "DEM <="), dem_b = hours(b.out, "DEM <=");
  const double fluid_a = hours(a.out, "fluid ~"), fluid_b = hours(b.out, "fluid ~");
  CHECK(dem_b > 3.5 * dem_a);
  CHECK(fluid_b == doctest::Approx(2 * fluid_a).epsilon(0.01));
  CHECK(hours(a.out, "cost ") == doctest::Approx(fluid_a + dem_a + hours(a.out, "exchange ~")).epsilon(0.02));
  auto f = run_cli("check " + kSmall + " --set run.end_time=0.5 --set particles.enabled=false");
  REQUIRE(clean(f));
  CHECK(f.out.find("DEM <=") == std::string::npos);
  CHECK(f.out.find("exchange ~") == std::string::npos);
  CHECK(hours(f.out, "cost ") == doctest::Approx(hours(f.out, "fluid ~")).epsilon(0.01));
}
