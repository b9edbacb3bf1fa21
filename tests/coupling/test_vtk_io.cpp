// VTK output is read back with VTK's own readers and compared value by value; writes are atomic.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "coupling/vtk_io.hpp"

namespace fs = std::filesystem;
using namespace proppant::io;

namespace {
fs::path vtk_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / ("proppant_test_vtk_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST_CASE("image data cell fields round-trip through the .vti writer and reader") {
  auto d = vtk_dir("vti");
  std::array<int, 3> n{4, 3, 2};
  Field scalar{"pressure", 1, {}}, vec{"velocity", 3, {}};
  for (int i = 0; i < 24; ++i) {
    scalar.values.push_back(0.5 * i - 3);
    for (int c = 0; c < 3; ++c) vec.values.push_back(i * 10.0 + c);
  }
  const std::string path = (d / "f.vti").string();
  write_vti(path, n, 0.25, {1, 2, 3}, {scalar, vec});
  auto r = read_vti(path);
  CHECK(r.n == n);
  CHECK(r.dx == doctest::Approx(0.25));
  CHECK(r.origin[2] == doctest::Approx(3));
  REQUIRE(r.cell_fields.size() == 2);
  CHECK(r.cell_fields[0].name == "pressure");
  CHECK(r.cell_fields[0].values == scalar.values);
  CHECK(r.cell_fields[1].components == 3);
  CHECK(r.cell_fields[1].values == vec.values);
  // No temporary file is left behind.
  int files = 0;
  for (auto& e : fs::directory_iterator(d)) files += e.is_regular_file();
  CHECK(files == 1);
  fs::remove_all(d);
}

TEST_CASE("particle point fields round-trip through the .vtp writer and reader") {
  auto d = vtk_dir("vtp");
  std::vector<double> xyz{0, 0, 0, 1, 2, 3, -1, 0.5, 7};
  Field radius{"radius", 1, {1e-4, 2e-4, 3e-4}}, id{"id", 1, {5, 6, 7}};
  const std::string path = (d / "p.vtp").string();
  write_vtp(path, xyz, {radius, id});
  auto r = read_vtp(path);
  CHECK(r.xyz == xyz);
  REQUIRE(r.point_fields.size() == 2);
  CHECK(r.point_fields[0].values == radius.values);
  CHECK(r.point_fields[1].values == id.values);
  // Mismatched sizes are an error, not a silent truncation.
  CHECK_THROWS(write_vtp(path, xyz, {Field{"bad", 1, {1.0}}}));
  fs::remove_all(d);
}

TEST_CASE("the .pvd series lists every step with its time, relative to the .pvd") {
  auto d = vtk_dir("pvd");
  PvdSeries s((d / "fluid.pvd").string());
  write_vti((d / "fluid_0.vti").string(), {1, 1, 1}, 1, {0, 0, 0}, {Field{"a", 1, {1}}});
  s.add(0.0, (d / "fluid_0.vti").string());
  s.add(0.5, (d / "fluid_1.vti").string());
  std::ifstream f(d / "fluid.pvd");
  std::string text((std::istreambuf_iterator<char>(f)), {});
  CHECK(text.find("timestep=\"0.5\" part=\"0\" file=\"fluid_1.vti\"") != std::string::npos);
  CHECK(text.find("file=\"fluid_0.vti\"") != std::string::npos);
  fs::remove_all(d);
}
