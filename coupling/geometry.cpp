#include "coupling/geometry.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "coupling/format.hpp"
#include "coupling/vtk_io.hpp"

namespace proppant::geom {

namespace {
std::size_t g_voxel_limit = 2'000'000'000;
}  // namespace

using lbm::Label;
using lbm::LabelGrid;

bool parse_face(const std::string& face, int& axis, int& side) {
  if (face.size() != 2 || face[0] < 'x' || face[0] > 'z' || (face[1] != '-' && face[1] != '+'))
    return false;
  axis = face[0] - 'x';
  side = face[1] == '-' ? -1 : 1;
  return true;
}

std::string face_name(int axis, int side) {
  return std::string(1, static_cast<char>('x' + axis)) + (side < 0 ? "-" : "+");
}

namespace {


// Box coordinate -> voxel boundary index; boxes must lie on voxel boundaries so that areas
// and volumes are exact.
int snap(double x, double origin, double dx, const std::string& what, int index) {
  const double t = (x - origin) / dx;
  const double r = std::round(t);
  if (!(std::abs(r) < 1e9))
    throw GeometryError("box", index,
                        what + " = " + num(x, 9) + " m is " + num(std::abs(t), 9) + " voxels of " + num(dx, 9) +
                            " m from the origin (at most 1e9): use a larger voxel size or coordinates nearer 0");
  if (std::abs(t - r) > 1e-6 * std::max(1.0, std::abs(t)))
    throw GeometryError("box", index,
                        what + " = " + num(x, 9) + " m is not a multiple of the voxel size " + num(dx, 9) + " m");
  return static_cast<int>(r);
}

}  // namespace

std::size_t voxel_limit() { return g_voxel_limit; }
void set_voxel_limit(std::size_t voxels) { g_voxel_limit = voxels; }

LabelGrid build_label_grid(const std::vector<Box>& boxes, const std::vector<Patch>& patches,
                           double dx) {
  if (!(dx > 0)) throw GeometryError("geometry", 0, "voxel size must be > 0");
  if (boxes.empty()) throw GeometryError("box", 0, "at least one fluid box is needed");
  std::array<double, 3> lo{}, hi{};
  lo.fill(std::numeric_limits<double>::max());
  hi.fill(std::numeric_limits<double>::lowest());
  for (std::size_t b = 0; b < boxes.size(); ++b)
    for (int a = 0; a < 3; ++a) {
      if (!(boxes[b].hi[a] > boxes[b].lo[a]))
        throw GeometryError("box", static_cast<int>(b),
                            "box '" + boxes[b].name + "' has max." + std::string(1, 'x' + a) +
                                " <= min." + std::string(1, 'x' + a) + " (a box needs a positive size)");
      lo[a] = std::min(lo[a], boxes[b].lo[a]);
      hi[a] = std::max(hi[a], boxes[b].hi[a]);
    }
  // Boxes lie on the global lattice x = i dx; the grid is their bounding box plus one halo layer.
  std::vector<std::array<int, 6>> range(boxes.size());
  for (std::size_t b = 0; b < boxes.size(); ++b)
    for (int a = 0; a < 3; ++a) {
      const std::string ax(1, 'x' + a);
      const int bi = static_cast<int>(b);
      range[b][a] = snap(boxes[b].lo[a], 0.0, dx, "box '" + boxes[b].name + "' min." + ax, bi);
      range[b][3 + a] = snap(boxes[b].hi[a], 0.0, dx, "box '" + boxes[b].name + "' max." + ax, bi);
    }
  std::array<int, 3> lo_i{}, n{};
  for (int a = 0; a < 3; ++a) {
    lo_i[a] = static_cast<int>(std::round(lo[a] / dx));
    const double na = std::round((hi[a] - lo[a]) / dx) + 2;
    if (!(na <= 2e9))
      throw GeometryError("geometry", 0, "the fluid boxes span " + num(na, 9) + " voxels along " + std::string(1, 'x' + a) +
                                             ": use a larger voxel size");
    n[a] = static_cast<int>(na);
    for (auto& r : range) {
      r[a] -= lo_i[a] - 1;
      r[3 + a] -= lo_i[a] - 1;
    }
  }
  const double cells = static_cast<double>(n[0]) * n[1] * n[2];
  if (cells > double(g_voxel_limit))
    throw GeometryError("geometry", 0, "the grid would have " + num(cells, 9) + " voxels (" + num(cells / 1e9, 9) +
                                           " GB of labels alone, about 370 bytes per fluid voxel for the LBM), the limit is " +
                                           num(double(g_voxel_limit), 9) + ": use a larger voxel size");
  LabelGrid g(n, dx, lbm::kSolid);
  g.origin = {(lo_i[0] - 1) * dx, (lo_i[1] - 1) * dx, (lo_i[2] - 1) * dx};
  for (const auto& r : range)
    for (int k = r[2]; k < r[5]; ++k)
      for (int j = r[1]; j < r[4]; ++j)
        for (int i = r[0]; i < r[3]; ++i) g.at(i, j, k) = lbm::kFluid;

  int n_in = 0, n_out = 0;
  for (std::size_t p = 0; p < patches.size(); ++p) {
    const Patch& pa = patches[p];
    const std::string kind = pa.inlet ? "inlet" : "outlet";
    const int idx = pa.inlet ? n_in++ : n_out++;
    if (idx >= lbm::kMaxPatches)
      throw GeometryError(kind, idx, "more than " + std::to_string(lbm::kMaxPatches) + " " + kind + "s");
    auto it = std::find_if(boxes.begin(), boxes.end(), [&](const Box& b) { return b.name == pa.box; });
    if (it == boxes.end())
      throw GeometryError(kind, idx, kind + " '" + pa.name + "' refers to box '" + pa.box + "', which does not exist");
    const auto& r = range[static_cast<std::size_t>(it - boxes.begin())];
    const int a = pa.axis, b1 = (a + 1) % 3, b2 = (a + 2) % 3;
    const int layer = pa.side < 0 ? r[a] - 1 : r[3 + a];
    const Label lab = pa.inlet ? lbm::inlet_label(idx) : lbm::outlet_label(idx);
    std::size_t covered = 0, taken = 0, total = 0;
    for (int u = r[b1]; u < r[3 + b1]; ++u)
      for (int v = r[b2]; v < r[3 + b2]; ++v) {
        std::array<int, 3> c{};
        c[a] = layer;
        c[b1] = u;
        c[b2] = v;
        Label& cell = g.at(c[0], c[1], c[2]);
        ++total;
        if (cell == lbm::kFluid) ++covered;
        else if (cell != lbm::kSolid) ++taken;
        else cell = lab;
      }
    const std::string where = kind + " '" + pa.name + "' on face " + face_name(a, pa.side) +
                              " of box '" + pa.box + "'";
    if (covered)
      throw GeometryError(kind, idx, where + " is not on a boundary of the fluid: " +
                                         std::to_string(covered) + " of its " + std::to_string(total) +
                                         " voxels face other fluid boxes");
    if (taken)
      throw GeometryError(kind, idx, where + " overlaps another patch on " + std::to_string(taken) + " voxels");
  }
  return g;
}

std::vector<Box> t_boxes(double L, double H, double e, double W) {
  return {{"primary", {0, 0, 0}, {L, e, H}}, {"secondary", {L, -W, 0}, {L + e, e + W, H}}};
}

LabelGrid planar_slot(double L, double H, double e, double dx) {
  return build_label_grid({{"slot", {0, 0, 0}, {L, e, H}}},
                          {{"inlet", "slot", 0, -1, true}, {"outlet", "slot", 0, +1, false}}, dx);
}

LabelGrid t_fracture(double L, double H, double e, double W, double dx) {
  return build_label_grid(t_boxes(L, H, e, W),
                          {{"inlet", "primary", 0, -1, true},
                           {"wing_south", "secondary", 1, -1, false},
                           {"wing_north", "secondary", 1, +1, false}},
                          dx);
}

LabelGrid bypass_fracture(double L, double H, double e, double W, double dx) {
  return build_label_grid(t_boxes(L, H, e, W),
                          {{"inlet", "secondary", 1, -1, true},
                           {"wing_north", "secondary", 1, +1, false},
                           {"bypass", "primary", 0, -1, false}},
                          dx);
}

namespace {

bool valid_label(double v) {
  if (v != std::floor(v) || v < 0 || v > 191) return false;
  const int l = static_cast<int>(v);
  return l == lbm::kSolid || l == lbm::kFluid || l >= 64;
}

void check_labels(const LabelGrid& g, const std::string& path) {
  if (g.count(lbm::kFluid) == 0) throw GeometryError("file", 0, path + ": the voxel file has no fluid voxel (label 1)");
}

}  // namespace

// The extent in a .vti header, read before VTK allocates arrays of that size.
static void check_vti_extent(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::string head(4096, '\0');
  f.read(head.data(), std::streamsize(head.size()));
  head.resize(std::size_t(f.gcount()));
  const auto at = head.find("WholeExtent=\"");
  if (at == std::string::npos) return;  // VTK will refuse the file
  long long e[6] = {0, 0, 0, 0, 0, 0};
  const char* p = head.c_str() + at + 13;
  for (auto& v : e) {
    char* end = nullptr;
    v = std::strtoll(p, &end, 10);
    if (end == p) return;
    p = end;
  }
  double cells = 1;
  for (int a = 0; a < 3; ++a) cells *= std::max(1.0, double(e[2 * a + 1]) - double(e[2 * a]) + 1);
  if (cells > double(g_voxel_limit))
    throw GeometryError("file", 0, path + ": WholeExtent describes " + num(cells, 9) + " points, more than the limit of " +
                                       num(double(g_voxel_limit), 9) + " voxels");
}

LabelGrid read_label_vti(const std::string& path, const std::string& array_name) {
  check_vti_extent(path);
  io::ImageRead img;
  try {
    img = io::read_vti(path);
  } catch (const std::exception& e) {
    throw GeometryError("file", 0, e.what());
  }
  auto f = std::find_if(img.cell_fields.begin(), img.cell_fields.end(),
                        [&](const io::Field& x) { return x.name == array_name; });
  if (f == img.cell_fields.end()) {
    std::string names;
    for (const auto& x : img.cell_fields) names += (names.empty() ? "" : ", ") + x.name;
    throw GeometryError("file", 0, path + ": no array named '" + array_name + "' (arrays present: " +
                                       (names.empty() ? "none" : names) + ")");
  }
  if (f->components != 1) throw GeometryError("file", 0, path + ": array '" + array_name + "' must have 1 component");
  LabelGrid g(img.n, img.dx);
  g.origin = img.origin;
  if (f->values.size() != g.size())
    throw GeometryError("file", 0, path + ": array '" + array_name + "' has " + std::to_string(f->values.size()) +
                                       " values for " + std::to_string(g.size()) + " voxels");
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (!valid_label(f->values[i]))
      throw GeometryError("file", 0, path + ": voxel " + std::to_string(i) + " has label " + std::to_string(f->values[i]) +
                                         " (expected 0 solid, 1 fluid, 64+k inlet k, 128+k outlet k)");
    g.label[i] = static_cast<Label>(f->values[i]);
  }
  check_labels(g, path);
  return g;
}

LabelGrid read_label_raw(const std::string& path, std::array<int, 3> n, double dx,
                         std::array<double, 3> origin) {
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) throw GeometryError("file", 0, path + ": cannot read (" + ec.message() + ")");
  const std::size_t expect = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  if (expect > g_voxel_limit)
    throw GeometryError("file", 0, path + ": dims give " + std::to_string(expect) + " voxels, more than the limit of " +
                                       std::to_string(g_voxel_limit));
  if (bytes != expect)
    throw GeometryError("file", 0, path + ": raw voxel file has " + std::to_string(bytes) + " bytes but dims " +
                                       std::to_string(n[0]) + " x " + std::to_string(n[1]) + " x " +
                                       std::to_string(n[2]) + " need " + std::to_string(expect));
  LabelGrid g(n, dx);
  g.origin = origin;
  std::ifstream f(path, std::ios::binary);
  f.read(reinterpret_cast<char*>(g.label.data()), static_cast<std::streamsize>(expect));
  if (!f) throw GeometryError("file", 0, path + ": short read");
  for (std::size_t i = 0; i < g.size(); ++i)
    if (!valid_label(g.label[i]))
      throw GeometryError("file", 0, path + ": voxel " + std::to_string(i) + " has label " + std::to_string(g.label[i]) +
                                         " (expected 0 solid, 1 fluid, 64+k inlet k, 128+k outlet k)");
  check_labels(g, path);
  return g;
}

void write_label_vti(const std::string& path, const LabelGrid& grid) {
  io::Field f{"labels", 1, std::vector<double>(grid.label.begin(), grid.label.end())};
  io::write_vti(path, grid.n, grid.dx, grid.origin, {f});
}

}  // namespace proppant::geom
