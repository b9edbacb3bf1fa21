// `proppant run` with particles end to end on the small slot: one .pvd series with the fluid
// .vti (part 0, with the solid fraction) and the particle .vtp (part 1) of each output, monitor
// tables whose particle accounting is exact at every row; a blow-up stops with the grain's
// diagnosis (exit 3) and leaves every file readable.
#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "coupling/vtk_io.hpp"
#include "run_cli.hpp"
#include "test_files.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::map<std::string, double>> read_csv(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  std::vector<std::string> keys;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) keys.push_back(line);
  std::vector<std::map<std::string, double>> rows;
  while (std::getline(f, line)) {
    std::map<std::string, double> r;
    std::stringstream ss(line);
    std::string v;
    for (const auto& k : keys) {
      std::getline(ss, v, ',');
      char* end = nullptr;
      const double x = std::strtod(v.c_str(), &end);
      r[k] = end != v.c_str() ? x : -1;  // a name column (the segment) reads as -1
    }
    rows.push_back(r);
  }
  return rows;
}

// (part, file) of every DataSet in a .pvd.
std::vector<std::pair<int, std::string>> pvd_entries(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::pair<int, std::string>> out;
  for (std::string l; std::getline(f, l);) {
    const auto a = l.find("part=\""), b = l.find("file=\"");
    if (a == std::string::npos || b == std::string::npos) continue;
    const int part = std::stoi(l.substr(a + 6));
    const auto e = l.find('"', b + 6);
    out.emplace_back(part, l.substr(b + 6, e - b - 6));
  }
  return out;
}

}  // namespace

TEST_CASE("coupled run: one .pvd with fluid and particle parts per output, readable, exact accounting in every row") {
  const fs::path out = fs::temp_directory_path() / "proppant_test_coupled_run";
  fs::remove_all(out);
  auto r = run_cli("run " + test_files::kGoodSmall + " --threads 1 --set run.end_time=0.08 --set run.output_interval=0.04 "
                   "--set particles.rate=3000 --out " + out.string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("accounting exact") != std::string::npos);
  check_momentum_balance(r.out);
  const auto entries = pvd_entries(out / "run.pvd");
  int fluid = 0, grains = 0;
  for (const auto& [part, file] : entries) {
    if (part == 0) {
      ++fluid;
      const auto img = proppant::io::read_vti((out / file).string());
      bool solid = false;
      for (const auto& fld : img.cell_fields) solid |= fld.name == "solid_fraction";
      CHECK(solid);
    } else {
      ++grains;
      const auto poly = proppant::io::read_vtp((out / file).string());
      std::map<std::string, bool> have;
      for (const auto& fld : poly.point_fields) have[fld.name] = true;
      CHECK(have["radius"]);
      CHECK(have["velocity"]);
      CHECK(have["zone"]);
      CHECK(have["id"]);
    }
  }
  CHECK(fluid == 3);  // t = 0, 0.04, 0.08
  CHECK(grains == 3);
  const auto rows = read_csv(out / "monitors.csv");
  REQUIRE(rows.size() >= 3);
  for (const auto& row : rows) {
    CHECK(row.at("injected") == row.at("inside") + row.at("removed_outlet") + row.at("removed_inlet_backflow"));
    CHECK(row.at("bed") + row.at("rolling") + row.at("suspended") == row.at("inside"));
  }
  CHECK(rows.back().at("injected") > 100);
  CHECK(rows.back().at("mass_kg_slot") > 0);
  const auto dunes = read_csv(out / "dune_profiles.csv");
  CHECK(dunes.size() == rows.size() * 20);  // 20 bins of 1 mm along the 20 mm slot per sample
  fs::remove_all(out);
}

TEST_CASE("coupled run: a DEM blow-up stops with the grain's diagnosis, exit 3, every output readable") {
  const fs::path out = fs::temp_directory_path() / "proppant_test_coupled_blowup";
  fs::remove_all(out);
  // A stiff grain (E = 1e12 Pa) on a DEM step 100x its stable one: the first wall contact explodes.
  auto r = run_cli("run " + test_files::kGoodSmall + " --threads 1 --force --set run.end_time=0.2 --set particles.rate=3000 "
                   "--set particles.youngs_modulus=1e12 --set dem.timestep=1e-4 --out " + out.string());
  INFO(r.out);
  CHECK(r.code == 3);
  CHECK(r.out.find("grain id") != std::string::npos);
  CHECK(r.out.find("at t = ") != std::string::npos);
  for (const auto& [part, file] : pvd_entries(out / "run.pvd")) {
    if (part == 0) CHECK_NOTHROW(proppant::io::read_vti((out / file).string()));
    else CHECK_NOTHROW(proppant::io::read_vtp((out / file).string()));
  }
  CHECK(read_csv(out / "monitors.csv").size() >= 2);
  fs::remove_all(out);
}
