// proppant export-foam: the blockMesh blocks, patches and cell counts of a box scene, the fluid
// and boundary dictionaries, and refusal of what cannot be exported.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "coupling/io/foam_case.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
using namespace proppant;

namespace {
std::vector<geom::Box> small_t() {
  return {{"primary", {0, 0, 0}, {0.02, 0.002, 0.01}}, {"secondary", {0.02, -0.02, 0}, {0.022, 0.022, 0.01}}};
}
std::vector<geom::Patch> small_t_patches() {
  return {{"inlet", "primary", 0, -1, true}, {"south", "secondary", 1, -1, false}, {"north", "secondary", 1, 1, false}};
}
const io::FoamPatchFaces& patch(const io::FoamBlockMesh& m, const std::string& n) {
  for (const auto& p : m.patches)
    if (p.name == n) return p;
  FAIL("no patch " << n);
  return m.patches.front();
}
std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("a T of two boxes becomes four conforming blocks with the expected cells and patch faces") {
  io::FoamMeshOptions o;
  o.cells_across = 2;  // aperture 2 mm -> 1 mm cells everywhere
  const auto m = io::foam_block_mesh(small_t(), small_t_patches(), o);
  CHECK(m.aperture == doctest::Approx(0.002));
  REQUIRE(m.blocks.size() == 4);
  // primary 20 x 2 x 10, junction 2 x 2 x 10, two wings 2 x 20 x 10
  CHECK(m.cells() == 20 * 2 * 10 + 2 * 2 * 10 + 2 * 2 * 20 * 10);
  CHECK(patch(m, "inlet").cells_faces == 2 * 10);
  CHECK(patch(m, "inlet").area == doctest::Approx(0.002 * 0.01));
  CHECK(patch(m, "south").cells_faces == 2 * 10);
  CHECK(patch(m, "north").cells_faces == 2 * 10);
  // Every boundary face of the union: total area of the T's surface minus nothing.
  double area = 0;
  for (const auto& p : m.patches) area += p.area;
  const double primary = 2 * (0.02 * 0.002 + 0.02 * 0.01) + 0.002 * 0.01;  // without the face on the secondary
  const double secondary = 2 * (0.002 * 0.042 + 0.042 * 0.01 + 0.002 * 0.01) - 0.002 * 0.01;
  CHECK(area == doctest::Approx(primary + secondary));
  // Shared vertices: 8 per block minus the 4 shared with each neighbour (3 interfaces).
  CHECK(m.vertices.size() == 4 * 8 - 3 * 4);
}

TEST_CASE("in-plane cells are sized separately from the aperture cells") {
  io::FoamMeshOptions o;
  o.cells_across = 4;
  o.in_plane_cell = 0.002;
  const auto m = io::foam_block_mesh(small_t(), small_t_patches(), o);
  // aperture intervals 4 cells; 20 mm intervals 10 cells; 10 mm height 5 cells
  CHECK(m.cells() == 10 * 4 * 5 + 4 * 4 * 5 + 2 * 4 * 10 * 5);
  const auto dict = io::block_mesh_dict(m);
  CHECK(dict.find("(10 4 5) simpleGrading (1 1 1)") != std::string::npos);
  CHECK(dict.find("(4 10 5) simpleGrading (1 1 1)") != std::string::npos);
}

TEST_CASE("a patch on a face hidden inside another box, and bad mesh options, are refused") {
  auto p = small_t_patches();
  p[0].side = 1;  // the primary's x+ face lies inside the secondary
  CHECK_THROWS_WITH_AS(io::foam_block_mesh(small_t(), p, {}), doctest::Contains("has no boundary face"), io::FoamCaseError);
  io::FoamMeshOptions o;
  o.cells_across = 0;
  CHECK_THROWS_WITH_AS(io::foam_block_mesh(small_t(), small_t_patches(), o), doctest::Contains("--cells-across"), io::FoamCaseError);
  o = {};
  o.empty_axis = 1;  // the wings' outlets are y faces
  CHECK_THROWS_AS(io::foam_block_mesh(small_t(), small_t_patches(), o), io::FoamCaseError);
  CHECK_THROWS_WITH_AS(io::foam_block_mesh({}, {}, {}), doctest::Contains("voxel-file"), io::FoamCaseError);
}

TEST_CASE("export-foam writes the simpleFoam case: kinematic power law with the clamp, inlet profile, outlet pressure") {
  const fs::path d = fs::temp_directory_path() / "proppant_test_export_foam";
  fs::remove_all(d);
  const auto r = run_cli("export-foam " + std::string(PROPPANT_TEST_DATA) + "/fv/small_t.toml " + d.string() + " --cells-across 2");
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("1240 cells") != std::string::npos);
  for (auto f : {"system/blockMeshDict", "system/controlDict", "system/fvSchemes", "system/fvSolution",
                 "constant/transportProperties", "constant/turbulenceProperties", "0/U", "0/p"})
    CHECK_MESSAGE(fs::is_regular_file(d / f), f);
  const auto tp = slurp(d / "constant/transportProperties");
  CHECK(tp.find("transportModel  powerLaw;") != std::string::npos);
  // density 1200: k = 0.0122 / 1200, nuMin = 0.001 / 1200, nuMax = 0.6 / 1200
  CHECK(tp.find("k               [0 2 -1 0 0 0 0] 1.016666667e-05;") != std::string::npos);
  CHECK(tp.find("nuMin           [0 2 -1 0 0 0 0] 8.333333333e-07;") != std::string::npos);
  CHECK(tp.find("nuMax           [0 2 -1 0 0 0 0] 0.0005;") != std::string::npos);
  const auto bm = slurp(d / "system/blockMeshDict");
  for (auto n : {"inlet", "south", "north", "walls"}) CHECK(bm.find(std::string("    ") + n + "\n    {") != std::string::npos);
  // The developed profile across y (2 faces): table rows at the face centres, face mean 0.2 m/s.
  const auto U = slurp(d / "0/U");
  CHECK(U.find("type            fixedProfile;") != std::string::npos);
  std::regex row("\\(([-0-9.e]+) \\(([-0-9.e]+) 0 0\\)\\)");
  double sum = 0;
  int rows = 0;
  for (auto it = std::sregex_iterator(U.begin(), U.end(), row); it != std::sregex_iterator(); ++it) {
    const double s = std::stod((*it)[1]);
    if (s > 0 && s < 0.002) sum += std::stod((*it)[2]), ++rows;
  }
  CHECK(rows == 2);
  CHECK(sum / rows == doctest::Approx(0.2));
  const auto p = slurp(d / "0/p");
  CHECK(p.find("kinematic") != std::string::npos);
  CHECK(std::regex_search(p, std::regex("south\\s*\\{\\s*type\\s+fixedValue;")));
  fs::remove_all(d);
}

TEST_CASE("export-foam refuses a voxel-file case and a bad axis with a clear message and exit code 2") {
  const fs::path d = fs::temp_directory_path() / "proppant_test_export_foam_bad";
  auto r = run_cli("export-foam " + std::string(PROPPANT_TEST_DATA) + "/fv/small_t.toml " + d.string() + " --empty-axis w");
  CHECK(r.code == 2);
  CHECK(r.out.find("--empty-axis") != std::string::npos);
  r = run_cli("export-foam " + std::string(PROPPANT_TEST_DATA) + "/fv/small_t.toml " + d.string() + " --cells-across 0");
  CHECK(r.code == 2);
  CHECK(r.out.find("small_t.toml: export-foam: --cells-across") != std::string::npos);
  r = run_cli("export-foam " + std::string(PROPPANT_TEST_DATA) + "/good_voxel_file.toml " + d.string());
  CHECK(r.code == 2);
  CHECK(r.out.find("voxel file") != std::string::npos);
  fs::remove_all(d);
}
