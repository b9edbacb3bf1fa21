// The defaults docs/case-format.md states are the Scene's (coupling/scene.hpp), which the case
// loader reads its defaults from.
#include <doctest/doctest.h>

#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "coupling/app/case_loader.hpp"

using namespace proppant;

namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// "## [fluid]" -> "fluid", "## [[boundaries.inlet]] and ..." -> "boundaries", "### [[geometry.box]]" -> "geometry.box".
std::string section_of(const std::string& heading) {
  const auto a = heading.find_first_not_of('[', heading.find('['));
  const auto b = heading.find(']', a);
  std::string name = heading.substr(a, b - a);
  if (name.rfind("boundaries.", 0) == 0) name = "boundaries";
  return name;
}

// (section.key, default as written) of every row of the key tables.
std::vector<std::pair<std::string, std::string>> documented_defaults(const std::string& path) {
  std::ifstream f(path);
  REQUIRE(f.good());
  std::vector<std::pair<std::string, std::string>> out;
  std::string line, section;
  while (std::getline(f, line)) {
    if (line.rfind("#", 0) == 0 && line.find('[') != std::string::npos) section = section_of(line);
    if (line.rfind("|", 0) != 0 || section.empty()) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, '|');) cells.push_back(trim(c));
    if (cells.size() < 4 || cells[1] == "key" || cells[1].rfind("---", 0) == 0) continue;
    out.emplace_back(section + "." + cells[1], cells[3]);
  }
  return out;
}

}  // namespace

TEST_CASE("docs/case-format.md states the Scene's defaults") {
  const Scene d;
  const InletSpec in;
  const OutletSpec out;
  const auto& F = d.fluid;
  const auto& L = d.lattice;
  const auto& M = d.particles.material;
  const auto& C = d.coupling;
  const std::map<std::string, double> numbers = {
      {"boundaries.ramp_time", in.ramp_time}, {"boundaries.pressure", out.pressure},
      {"fluid.density", F.density}, {"fluid.viscosity", F.viscosity}, {"fluid.consistency", F.consistency},
      {"fluid.flow_index", F.flow_index}, {"lattice.smagorinsky", L.smagorinsky}, {"lattice.qr", L.qr},
      {"lattice.bulk_relaxation", L.bulk_relaxation}, {"lattice.u_lattice_max", L.u_lattice_max},
      {"particles.density", M.density}, {"particles.youngs_modulus", M.youngs_modulus},
      {"particles.poisson_ratio", M.poisson_ratio}, {"particles.restitution", M.restitution},
      {"particles.friction", M.friction}, {"particles.rolling_friction", M.rolling_friction},
      {"particles.cohesion_energy_density", M.cohesion_energy_density},
      {"particles.coarse_graining", d.particles.coarse_graining}, {"walls.shear_modulus", d.walls.shear_modulus},
      {"walls.poisson_ratio", d.walls.poisson_ratio}, {"dem.timestep_fraction", d.dem.timestep_fraction},
      {"dem.skin", d.dem.skin}, {"coupling.kernel_width", C.kernel_width},
      {"coupling.dem_substeps", C.dem_substeps}, {"coupling.relinearize_every", C.relinearize_every},
      {"run.checkpoint_interval", d.run.checkpoint_interval}, {"run.seed", double(d.run.seed)},
  };
  const std::map<std::string, std::string> strings = {
      {"boundaries.profile", in.profile}, {"fluid.rheology", F.power_law ? "power_law" : "newtonian"},
      {"lattice.collision", L.collision}, {"lattice.outlet", L.outlet}, {"lattice.precision", L.precision},
      {"coupling.drag", C.drag}, {"coupling.exchange", C.exchange}, {"coupling.reaction", C.reaction},
      {"coupling.mode", C.mode}, {"coupling.slurry_viscosity", C.slurry_viscosity},
      {"coupling.self_velocity", C.self_velocity},
  };
  const std::map<std::string, bool> flags = {
      {"output.fluid", d.output.fluid}, {"output.particles", d.output.particles}, {"output.geometry", d.output.geometry}};
  // Defaults of the loader itself, not of a Scene member.
  const std::set<std::string> loader_only = {"case.description", "geometry.label_array", "geometry.box.name",
                                             "boundaries.name", "output.dir"};

  int compared = 0;
  for (const auto& [key, text] : documented_defaults(std::string(PROPPANT_CASES_DIR) + "/../docs/case-format.md")) {
    CAPTURE(key);
    CAPTURE(text);
    if (loader_only.count(key)) continue;
    if (text.size() >= 2 && text.front() == '"' && text.back() == '"') {
      REQUIRE_MESSAGE(strings.count(key), "a documented default this test does not compare");
      CHECK(text.substr(1, text.size() - 2) == strings.at(key));
    } else if (text == "true" || text == "false") {
      REQUIRE_MESSAGE(flags.count(key), "a documented default this test does not compare");
      CHECK((text == "true") == flags.at(key));
    } else {
      char* end = nullptr;
      const double v = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0') continue;  // prose ("required", "from u_lattice_max", ...)
      REQUIRE_MESSAGE(numbers.count(key), "a documented default this test does not compare");
      CHECK(v == numbers.at(key));
    }
    ++compared;
  }
  CHECK(compared == int(numbers.size() + strings.size() + flags.size()));
}
