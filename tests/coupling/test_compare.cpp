// proppant compare: a field against itself gives zero differences; synthetic fields with known
// differences give them back through VTK's probe filter; mismatched geometry, missing arrays and
// a kinematic pressure without a density are refused with a clear message.
#include <doctest/doctest.h>

#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkHexahedron.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkUnstructuredGridWriter.h>
#include <vtkXMLUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <cmath>
#include <filesystem>
#include <functional>

#include "coupling/io/fv_compare.hpp"
#include "coupling/vtk_io.hpp"
#include "run_cli.hpp"

namespace fs = std::filesystem;
using namespace proppant;

namespace {

constexpr double kDx = 1e-3;
constexpr int kNx = 12, kNy = 4, kNz = 6;  // fluid cells of a slot along x, inlet x-, outlet x+

using Vel = std::function<std::array<double, 3>(double, double, double)>;
using Pres = std::function<double(double, double, double)>;

lbm::LabelGrid slot_grid() {
  lbm::LabelGrid g({kNx + 2, kNy + 2, kNz + 2}, kDx);
  g.origin = {-kDx, -kDx, -kDx};
  for (int k = 1; k <= kNz; ++k)
    for (int j = 1; j <= kNy; ++j) {
      for (int i = 1; i <= kNx; ++i) g.at(i, j, k) = lbm::kFluid;
      g.at(0, j, k) = lbm::inlet_label(0);
      g.at(kNx + 1, j, k) = lbm::outlet_label(0);
    }
  return g;
}

// A proppant-like fluid output: cell data at the lattice's cell centres.
std::string write_run_vti(const fs::path& dir, const Vel& u, const Pres& p) {
  const auto g = slot_grid();
  io::Field vel{"velocity", 3, {}}, pr{"pressure", 1, {}}, lab{"labels", 1, {}};
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        const double x = g.origin[0] + (i + 0.5) * kDx, y = g.origin[1] + (j + 0.5) * kDx, z = g.origin[2] + (k + 0.5) * kDx;
        const auto v = u(x, y, z);
        vel.values.insert(vel.values.end(), v.begin(), v.end());
        pr.values.push_back(p(x, y, z));
        lab.values.push_back(g.at(i, j, k));
      }
  fs::create_directories(dir);
  const std::string f = (dir / "fluid.vti").string();
  io::write_vti(f, g.n, kDx, g.origin, {vel, pr, lab});
  return f;
}

// An OpenFOAM-like result: hexahedra of size h over [0, L] x [0, W] x [0, H] (scaled by `unit`,
// 1000 for a mesh in mm), point data U and kinematic p = p(x) / rho.
std::string write_foam_vtu(const fs::path& dir, double h, const Vel& u, const Pres& p, double rho, double unit = 1,
                           bool with_p = true) {
  const int nx = int(std::lround(kNx * kDx / h)), ny = int(std::lround(kNy * kDx / h)), nz = int(std::lround(kNz * kDx / h));
  vtkNew<vtkPoints> pts;
  vtkNew<vtkDoubleArray> U, P;
  U->SetName("U");
  U->SetNumberOfComponents(3);
  P->SetName("p");
  auto id = [&](int i, int j, int k) { return vtkIdType(i + (nx + 1) * (j + (ny + 1) * k)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        const double x = i * h, y = j * h, z = k * h;
        pts->InsertNextPoint(x * unit, y * unit, z * unit);
        const auto v = u(x, y, z);
        U->InsertNextTuple(v.data());
        P->InsertNextValue(p(x, y, z) / rho);
      }
  vtkNew<vtkUnstructuredGrid> ug;
  ug->SetPoints(pts);
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        vtkIdType c[8] = {id(i, j, k), id(i + 1, j, k), id(i + 1, j + 1, k), id(i, j + 1, k),
                          id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        ug->InsertNextCell(VTK_HEXAHEDRON, 8, c);
      }
  ug->GetPointData()->AddArray(U);
  if (with_p) ug->GetPointData()->AddArray(P);
  fs::create_directories(dir);
  const std::string f = (dir / "internal.vtu").string();
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetFileName(f.c_str());
  w->SetInputData(ug);
  REQUIRE(w->Write() == 1);
  return f;
}

// Linear fields: probing (trilinear) reproduces them exactly at any point.
const Vel kU = [](double x, double y, double z) { return std::array<double, 3>{0.2 + 20 * y + 5 * z, 1 * x, 0.0}; };
const Pres kP = [](double x, double, double) { return 100 - 500 * x; };

const io::Quantity& q(const io::CompareReport& r, const std::string& prefix) {
  for (const auto& x : r.quantities)
    if (x.name.rfind(prefix, 0) == 0) return x;
  FAIL("no quantity " << prefix);
  return r.quantities.front();
}

fs::path compare_dir(const std::string& n) {
  auto d = fs::temp_directory_path() / ("proppant_test_compare_" + n);
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST_CASE("a run compared with itself gives zero differences") {
  const auto d = compare_dir("self");
  const auto f = write_run_vti(d, kU, kP);
  const auto a = io::FlowField::read(f, {});
  const auto b = io::FlowField::read(f, {});
  const auto r = io::compare_fields(slot_grid(), &a, b, {});
  CHECK(r.compared_cells == kNx * kNy * kNz);
  CHECK(r.l2_rel == 0.0);
  CHECK(r.max_diff == 0.0);
  for (const auto& x : r.quantities) {
    if (x.name.find("max |du|") != std::string::npos) CHECK(x.a == 0.0);
    else CHECK_MESSAGE(x.a == x.b, x.name);
  }
  CHECK(q(r, "pressure drop").b == doctest::Approx(500 * 0.011));  // cell centres 0.5 mm and 11.5 mm
  fs::remove_all(d);
}

TEST_CASE("known velocity and pressure differences against an unstructured FV field are given back") {
  const auto d = compare_dir("known");
  const auto run = write_run_vti(d / "run", kU, kP);
  // Reference: velocity + (0.01, 0, 0) everywhere, pressure gradient 600 instead of 500 Pa/m,
  // kinematic with rho = 1000, on a mesh of 0.5 mm cells (not the lattice's).
  const Vel ub = [](double x, double y, double z) { auto v = kU(x, y, z); v[0] += 0.01; return v; };
  const Pres pb = [](double x, double, double) { return 50 - 600 * x; };
  const auto fv = write_foam_vtu(d / "fv", 0.5e-3, ub, pb, 1000);
  io::FlowField::Options o;
  o.density = 1000;
  const auto b = io::FlowField::read(fv, o);
  const auto a = io::FlowField::read(run, {});
  io::CompareOptions co;
  co.stations = {0.003, 0.009};
  const auto r = io::compare_fields(slot_grid(), &a, b, co);
  CHECK(r.max_diff == doctest::Approx(0.01).epsilon(1e-6));
  double nb = 0;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j)
      for (int i = 0; i < kNx; ++i) {
        const auto v = ub((i + 0.5) * kDx, (j + 0.5) * kDx, (k + 0.5) * kDx);
        nb += v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
      }
  CHECK(r.l2_rel == doctest::Approx(0.01 * std::sqrt(double(kNx * kNy * kNz) / nb)).epsilon(1e-6));
  CHECK(q(r, "pressure drop").a == doctest::Approx(500 * 0.011));
  CHECK(q(r, "pressure drop").b == doctest::Approx(600 * 0.011));
  CHECK(q(r, "centreline p(0.003) - p(0.009)").a == doctest::Approx(500 * 0.006));
  CHECK(q(r, "centreline p(0.003) - p(0.009)").b == doctest::Approx(600 * 0.006));
  // Centreline at mid-aperture y = 2 mm, mid-height z = 3 mm.
  CHECK(q(r, "centreline u at s = 0.003").a == doctest::Approx(0.2 + 20 * 0.002 + 5 * 0.003));
  CHECK(q(r, "centreline u at s = 0.003").b == doctest::Approx(0.21 + 20 * 0.002 + 5 * 0.003));
  const double area = kNy * kNz * kDx * kDx;
  double ubar = 0;
  for (int k = 0; k < kNz; ++k)
    for (int j = 0; j < kNy; ++j) ubar += kU(0, (j + 0.5) * kDx, (k + 0.5) * kDx)[0] / (kNy * kNz);
  CHECK(q(r, "outflow outlet0").a == doctest::Approx(ubar * area * 1e6));
  CHECK(q(r, "outflow outlet0").b == doctest::Approx((ubar + 0.01) * area * 1e6));
  CHECK(q(r, "outflow share outlet0").b == doctest::Approx(100));
  // The aperture profile at s = 3 mm: lattice cell centres across y.
  const auto& prof = r.lines.at(1);
  CHECK(prof.name == "aperture_s0.003");
  REQUIRE(prof.s.size() == std::size_t(kNy));
  for (std::size_t i = 0; i < prof.s.size(); ++i) CHECK(prof.u_b[i] - prof.u_a[i] == doctest::Approx(0.01));
  // The same mesh as a legacy .vtk (foamToVTK -legacy) gives the same figures.
  {
    vtkNew<vtkXMLUnstructuredGridReader> rd;
    rd->SetFileName(fv.c_str());
    rd->Update();
    vtkNew<vtkUnstructuredGridWriter> lw;
    const std::string legacy = (d / "fv" / "internal.vtk").string();
    lw->SetFileName(legacy.c_str());
    lw->SetInputData(rd->GetOutput());
    lw->SetFileTypeToBinary();
    REQUIRE(lw->Write() == 1);
    const auto bl = io::FlowField::read(legacy, o);
    const auto rl = io::compare_fields(slot_grid(), &a, bl, co);
    CHECK(rl.max_diff == doctest::Approx(r.max_diff));
    CHECK(rl.l2_rel == doctest::Approx(r.l2_rel));
    CHECK(q(rl, "pressure drop").b == doctest::Approx(q(r, "pressure drop").b));
  }
  fs::remove_all(d);
}

TEST_CASE("mismatched geometry, a missing array and a kinematic pressure without density are clear errors") {
  const auto d = compare_dir("bad");
  const auto run = write_run_vti(d / "run", kU, kP);
  const auto a = io::FlowField::read(run, {});
  io::FlowField::Options o;
  o.density = 1000;
  const auto mm = io::FlowField::read(write_foam_vtu(d / "mm", 1e-3, kU, kP, 1000, 1000.0), o);
  CHECK_THROWS_WITH_AS(io::compare_fields(slot_grid(), &a, mm, {}), doctest::Contains("coordinates in mm"), io::CompareError);
  // A shorter FV domain than the lattice's fluid.
  const auto fv = write_foam_vtu(d / "ok", 1e-3, kU, kP, 1000);
  auto g = slot_grid();
  CHECK_THROWS_WITH_AS(io::FlowField::read(fv, {}), doctest::Contains("--density"), io::CompareError);
  const auto nop = write_foam_vtu(d / "nop", 1e-3, kU, kP, 1000, 1, false);
  CHECK_THROWS_WITH_AS(io::FlowField::read(nop, o), doctest::Contains("no array 'p'"), io::CompareError);
  lbm::LabelGrid longer({kNx + 4, kNy + 2, kNz + 2}, kDx);
  longer.origin = g.origin;
  for (int k = 1; k <= kNz; ++k)
    for (int j = 1; j <= kNy; ++j) {
      for (int i = 1; i <= kNx + 2; ++i) longer.at(i, j, k) = lbm::kFluid;
      longer.at(0, j, k) = lbm::inlet_label(0);
      longer.at(kNx + 3, j, k) = lbm::outlet_label(0);
    }
  const auto b = io::FlowField::read(fv, o);
  CHECK_THROWS_WITH_AS(io::compare_fields(longer, nullptr, b, {}), doctest::Contains("geometry mismatch"), io::CompareError);
  fs::remove_all(d);
}

TEST_CASE("proppant compare refuses a missing run directory with exit code 2") {
  const auto r = run_cli("compare /nonexistent_run_dir /nonexistent.vtu --density 1000");
  CHECK(r.code == 2);
  CHECK(r.out.find("/nonexistent_run_dir") != std::string::npos);
}

TEST_CASE("proppant compare of a real run with itself prints zero differences and writes the CSVs") {
  const fs::path out = compare_dir("cli_run");
  const std::string small = std::string(PROPPANT_TEST_DATA) + "/good_small.toml";
  auto r = run_cli("run " + small + " --set particles.enabled=false --set run.end_time=0.02 --threads 1 --out " + out.string());
  REQUIRE(r.code == 0);
  r = run_cli("compare " + out.string() + " " + out.string() + " --case " + small + " --no-plot --out " + (out / "cmp").string());
  INFO(r.out);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("relative L2 difference 0 %, max |du| 0 m/s") != std::string::npos);
  CHECK(r.out.find("outflow share outlet") != std::string::npos);
  CHECK(fs::is_regular_file(out / "cmp" / "summary.csv"));
  CHECK(fs::is_regular_file(out / "cmp" / "lines.csv"));
  // A kinematic reference without a density is refused, naming the options.
  r = run_cli("compare " + out.string() + " " + out.string() + " --fv-pressure-kind kinematic --no-plot --out " + (out / "cmp2").string());
  CHECK(r.code == 2);
  CHECK(r.out.find("--density") != std::string::npos);
  fs::remove_all(out);
}
