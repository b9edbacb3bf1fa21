// `proppant run` end to end on a small fluid-only slot: the files it writes open with VTK's
// readers and hold what the run computed; an unstable run stops with a diagnosis (exit 3) and
// leaves its earlier output valid.
#include <doctest/doctest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "coupling/vtk_io.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace {

int count_lines(const fs::path& p) {
  std::ifstream f(p);
  int n = 0;
  for (std::string l; std::getline(f, l);) ++n;
  return n;
}

}  // namespace

TEST_CASE("a fluid-only run writes geometry, a readable .vti series, its .pvd and monitors") {
  const fs::path out = fs::temp_directory_path() / "proppant_test_run";
  fs::remove_all(out);
  auto r = run_cli("run " + test_files::kGoodSmall + " --set particles.enabled=false --set run.end_time=0.06 "
                   "--set run.output_interval=0.03 --set run.monitor_interval=0.006 --threads 1 --out " + out.string());
  CAPTURE(r.out);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("done") != std::string::npos);
  auto geo = proppant::io::read_vti((out / "geometry.vti").string());
  CHECK(geo.n == std::array<int, 3>{22, 6, 12});
  auto last = proppant::io::read_vti((out / "fluid_000002.vti").string());
  REQUIRE(last.cell_fields.size() == 6);
  CHECK(last.cell_fields[0].name == "velocity");
  // Mean x-velocity over fluid cells is positive and of the inlet's order (0.1 m/s).
  const auto& labels = last.cell_fields[5].values;
  const auto& vel = last.cell_fields[0].values;
  double ux = 0;
  int n = 0;
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == 1) ux += vel[3 * i], ++n;
  ux /= n;
  CHECK(ux > 0.03);
  CHECK(ux < 0.2);
  std::ifstream pvd(out / "fluid.pvd");
  std::string text((std::istreambuf_iterator<char>(pvd)), {});
  CHECK(text.find("fluid_000000.vti") != std::string::npos);
  CHECK(text.find("fluid_000002.vti") != std::string::npos);
  CHECK(count_lines(out / "monitors.csv") >= 9);
  // After the start-up ramp the inlet delivers velocity x area (0.1 m/s x 4 mm x 10 mm), the
  // patch-edge links included.
  std::ifstream mon(out / "monitors.csv");
  std::string row, last_row;
  while (std::getline(mon, row)) last_row = row;
  const double inflow = std::stod(last_row.substr(last_row.find(',', last_row.find(',') + 1) + 1));
  CHECK(inflow == doctest::Approx(0.1 * 0.004 * 0.01).epsilon(2e-3));
  fs::remove_all(out);
}

TEST_CASE("an unstable run stops with where, when and which parameter, and keeps its output valid") {
  const fs::path out = fs::temp_directory_path() / "proppant_test_run_unstable";
  fs::remove_all(out);
  // BGK at tau - 1/2 ~ 1e-5 with a lattice inlet speed of 0.45: refused by check, forced here.
  auto r = run_cli("run " + test_files::kGoodSmall + " --set particles.enabled=false --set run.end_time=2 "
                   "--set run.output_interval=0.001 --set lattice.collision=bgk --set lattice.u_lattice_max=0.45 "
                   "--set fluid.mu_min=1e-6 --set fluid.consistency=1e-6 --set boundaries.inlet.0.ramp_time=0 "
                   "--set boundaries.inlet.0.velocity=1.0 --force --threads 1 --out " + out.string());
  CAPTURE(r.out);
  CHECK(r.code == 3);
  CHECK(r.out.find("went unstable") != std::string::npos);
  CHECK(r.out.find("at cell (") != std::string::npos);
  CHECK(r.out.find("tau") != std::string::npos);
  CHECK(r.out.find("t = ") != std::string::npos);
  // Everything listed in the .pvd opens.
  std::ifstream pvd(out / "fluid.pvd");
  std::string text((std::istreambuf_iterator<char>(pvd)), {});
  int files = 0;
  for (std::size_t p = text.find("file=\""); p != std::string::npos; p = text.find("file=\"", p + 1)) {
    const std::size_t q = text.find('"', p + 6);
    CHECK_NOTHROW(proppant::io::read_vti((out / text.substr(p + 6, q - p - 6)).string()));
    ++files;
  }
  CHECK(files >= 1);
  fs::remove_all(out);
}
