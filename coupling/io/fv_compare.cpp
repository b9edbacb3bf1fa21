#include "coupling/io/fv_compare.hpp"

#include <vtkCellData.h>
#include <vtkCharArray.h>
#include <vtkCompositeDataSet.h>
#include <vtkDataArray.h>
#include <vtkDataObjectTree.h>
#include <vtkDataObjectTreeIterator.h>
#include <vtkDataSet.h>
#include <vtkDataSetAttributes.h>
#include <vtkDataSetReader.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProbeFilter.h>
#include <vtkReflectionFilter.h>
#include <vtkSmartPointer.h>
#include <vtkStaticCellLocator.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLGenericDataObjectReader.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

#include "coupling/driver/patches.hpp"
#include "coupling/format.hpp"
#include "coupling/vtk_io.hpp"

namespace proppant::io {

namespace fs = std::filesystem;

namespace {

std::string num(double v, const char* fmt = "%.6g") { return format_value(fmt, v); }

// Trailing number of a file or directory stem ("case_1234.vtm" -> 1234), -1 if none.
double trailing_number(const fs::path& p) {
  std::smatch m;
  const std::string s = p.stem().string();
  static const std::regex re("([0-9]+(\\.[0-9]+)?)$");
  return std::regex_search(s, m, re) ? std::stod(m[1]) : -1;
}

// foamToVTK's directory layout: VTK/<case>_<time>.vtm (or legacy .vtk); the latest time wins.
std::string latest_in_dir(const fs::path& dir) {
  fs::path best;
  double best_t = -2;
  int best_rank = 9;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    const std::string ext = e.path().extension().string();
    const int rank = ext == ".vtm" ? 0 : ext == ".vtu" ? 1 : ext == ".vtk" ? 2 : 9;
    if (rank == 9) continue;
    if (e.path().parent_path().filename() == "boundary") continue;
    const double t = trailing_number(rank == 1 ? e.path().parent_path() : e.path());
    if (rank < best_rank || (rank == best_rank && t > best_t)) best = e.path(), best_t = t, best_rank = rank;
  }
  if (best.empty()) throw CompareError(dir.string() + ": no fluid.pvd, .vtm, .vtu or .vtk file found in this directory");
  return best.string();
}

vtkSmartPointer<vtkDataSet> pick_internal(vtkDataObject* obj, const std::string& path) {
  if (auto* ds = vtkDataSet::SafeDownCast(obj)) return ds;
  auto* tree = vtkDataObjectTree::SafeDownCast(obj);
  if (!tree) throw CompareError(path + ": not a VTK data set or multiblock file");
  vtkSmartPointer<vtkDataSet> first;
  vtkSmartPointer<vtkDataObjectTreeIterator> it;
  it.TakeReference(tree->NewTreeIterator());
  it->VisitOnlyLeavesOn();
  for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem()) {
    auto* ds = vtkDataSet::SafeDownCast(it->GetCurrentDataObject());
    if (!ds || ds->GetNumberOfCells() == 0) continue;
    vtkInformation* md = it->HasCurrentMetaData() ? it->GetCurrentMetaData() : nullptr;
    const std::string name = md && md->Has(vtkCompositeDataSet::NAME()) ? md->Get(vtkCompositeDataSet::NAME()) : "";
    if (name == "internal") return ds;
    if (!first && vtkUnstructuredGrid::SafeDownCast(ds)) first = ds;
  }
  if (!first) throw CompareError(path + ": the multiblock file has no volume mesh (expected foamToVTK's 'internal' block)");
  return first;
}

bool has_array(vtkDataSet* ds, const std::string& n) {
  return ds->GetPointData()->GetArray(n.c_str()) || ds->GetCellData()->GetArray(n.c_str());
}

}  // namespace

struct FlowField::Impl {
  std::string file, velocity, pressure, data, kind;
  double scale = 1;  // pressure multiplier to Pa
  vtkSmartPointer<vtkDataSet> source;
  std::array<double, 6> bounds{};
  bool image = false;
};

FlowField::FlowField() : impl_(std::make_unique<Impl>()) {}
FlowField::~FlowField() = default;
FlowField::FlowField(FlowField&&) noexcept = default;
FlowField& FlowField::operator=(FlowField&&) noexcept = default;
const std::string& FlowField::file() const { return impl_->file; }
bool FlowField::is_image() const { return impl_->image; }
std::array<double, 6> FlowField::bounds() const { return impl_->bounds; }

std::string FlowField::description() const {
  const auto& I = *impl_;
  return I.file + ": velocity '" + I.velocity + "', pressure '" + I.pressure + "' (" +
         (I.kind == "kinematic" ? "kinematic p/rho x " + num(I.scale) + " kg/m^3" : std::string("Pa")) + "), " + I.data +
         " data";
}

std::string last_fluid_file(const std::string& run_dir) {
  const fs::path pvd = fs::path(run_dir) / "fluid.pvd";
  std::ifstream f(pvd);
  if (!f) throw CompareError(run_dir + ": no fluid.pvd (expected a directory written by 'proppant run')");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = ss.str();
  static const std::regex re("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  double best_t = -std::numeric_limits<double>::infinity();
  std::string best;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it) {
    const double t = std::stod((*it)[1]);
    if (t >= best_t) best_t = t, best = (*it)[2];
  }
  if (best.empty()) throw CompareError(pvd.string() + ": no time step listed");
  return (fs::path(run_dir) / best).string();
}

FlowField FlowField::read(const std::string& path_in, const Options& opt) {
  FlowField F;
  auto& I = *F.impl_;
  if (!fs::exists(path_in)) throw CompareError(path_in + ": no such file or directory");
  std::string path = path_in;
  if (fs::is_directory(path)) path = fs::exists(fs::path(path) / "fluid.pvd") ? last_fluid_file(path) : latest_in_dir(path);
  if (!fs::is_regular_file(path)) throw CompareError(path + ": no such file");
  I.file = path;
  const std::string ext = fs::path(path).extension().string();
  vtkSmartPointer<vtkDataSet> ds;
  if (ext == ".vtk") {
    vtkNew<vtkDataSetReader> r;
    r->SetFileName(path.c_str());
    r->ReadAllScalarsOn();
    r->ReadAllVectorsOn();
    r->ReadAllFieldsOn();
    r->Update();
    ds = r->GetOutput();
  } else if (ext == ".vti" || ext == ".vtu" || ext == ".vtm" || ext == ".vtp" || ext == ".vts" || ext == ".vtr") {
    vtkNew<vtkXMLGenericDataObjectReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    if (!r->GetOutputDataObject(0)) throw CompareError(path + ": VTK could not read this file");
    ds = pick_internal(r->GetOutputDataObject(0), path);
  } else {
    throw CompareError(path + ": unknown file type '" + ext + "' (expected .vtu, .vtm, .vti or legacy .vtk)");
  }
  if (!ds || ds->GetNumberOfCells() == 0) throw CompareError(path + ": VTK read no cells from this file");

  const bool foam = has_array(ds, "U") && !has_array(ds, "velocity");
  I.velocity = !opt.velocity.empty() ? opt.velocity : foam ? "U" : "velocity";
  I.pressure = !opt.pressure.empty() ? opt.pressure : foam ? "p" : "pressure";
  I.kind = opt.pressure_kind != "auto" ? opt.pressure_kind : foam ? "kinematic" : "dynamic";
  if (I.kind != "kinematic" && I.kind != "dynamic")
    throw CompareError("pressure kind must be 'kinematic', 'dynamic' or 'auto', got '" + I.kind + "'");
  for (const auto& n : {I.velocity, I.pressure})
    if (!has_array(ds, n)) {
      std::string have;
      for (int i = 0; i < ds->GetPointData()->GetNumberOfArrays(); ++i) have += std::string(" ") + ds->GetPointData()->GetArrayName(i);
      for (int i = 0; i < ds->GetCellData()->GetNumberOfArrays(); ++i) have += std::string(" ") + ds->GetCellData()->GetArrayName(i);
      throw CompareError(path + ": no array '" + n + "' (arrays:" + have + "); name it with --fv-velocity / --fv-pressure");
    }
  if (I.kind == "kinematic") {
    if (!opt.density)
      throw CompareError(path + ": pressure '" + I.pressure + "' is kinematic (p/rho, as OpenFOAM's incompressible solvers write it): "
                         "give --case CASE or --density RHO (kg/m^3), or --fv-pressure-kind dynamic if it is in Pa");
    if (!(*opt.density > 0)) throw CompareError("--density must be > 0");
    I.scale = *opt.density;
  }

  const bool point = ds->GetPointData()->GetArray(I.velocity.c_str()) && ds->GetPointData()->GetArray(I.pressure.c_str());
  const bool cell = ds->GetCellData()->GetArray(I.velocity.c_str()) && ds->GetCellData()->GetArray(I.pressure.c_str());
  I.data = opt.data;
  if (I.data == "auto") I.data = point ? "point" : "cell";
  if ((I.data == "point" && !point) || (I.data == "cell" && !cell) || (I.data != "point" && I.data != "cell"))
    throw CompareError(path + ": both '" + I.velocity + "' and '" + I.pressure + "' are needed as " + I.data + " data");
  auto* uarr = (I.data == "point" ? static_cast<vtkDataSetAttributes*>(ds->GetPointData()) : ds->GetCellData())->GetArray(I.velocity.c_str());
  if (uarr->GetNumberOfComponents() != 3)
    throw CompareError(path + ": '" + I.velocity + "' has " + std::to_string(uarr->GetNumberOfComponents()) + " components, expected a 3-vector");

  // Keep only the two arrays, as the kind chosen; image cell data become point data at the
  // cell centres (the lattice's values live there), so probing is linear between centres.
  auto* img = vtkImageData::SafeDownCast(ds);
  if (img && I.data == "cell") {
    vtkNew<vtkImageData> c;
    int ext6[6];
    img->GetExtent(ext6);
    double o[3], sp[3];
    img->GetOrigin(o);
    img->GetSpacing(sp);
    c->SetDimensions(ext6[1] - ext6[0], ext6[3] - ext6[2], ext6[5] - ext6[4]);
    c->SetSpacing(sp);
    c->SetOrigin(o[0] + (ext6[0] + 0.5) * sp[0], o[1] + (ext6[2] + 0.5) * sp[1], o[2] + (ext6[4] + 0.5) * sp[2]);
    c->GetPointData()->AddArray(img->GetCellData()->GetArray(I.velocity.c_str()));
    c->GetPointData()->AddArray(img->GetCellData()->GetArray(I.pressure.c_str()));
    I.source = c;
    I.data = "image cell-centre";
  } else {
    vtkSmartPointer<vtkDataSet> c;
    c.TakeReference(ds->NewInstance());
    c->CopyStructure(ds);
    auto* from = I.data == "point" ? ds->GetPointData() : static_cast<vtkDataSetAttributes*>(ds->GetCellData());
    auto* to = I.data == "point" ? c->GetPointData() : static_cast<vtkDataSetAttributes*>(c->GetCellData());
    to->AddArray(from->GetArray(I.velocity.c_str()));
    to->AddArray(from->GetArray(I.pressure.c_str()));
    I.source = c;
  }
  for (const auto& [axis, at] : opt.mirror) {
    if (axis < 0 || axis > 2) throw CompareError("mirror axis must be x, y or z");
    vtkNew<vtkReflectionFilter> rf;
    rf->SetInputData(I.source);
    rf->SetPlane(axis == 0 ? vtkReflectionFilter::USE_X : axis == 1 ? vtkReflectionFilter::USE_Y : vtkReflectionFilter::USE_Z);
    rf->SetCenter(at);
    rf->CopyInputOn();
    rf->FlipAllInputArraysOn();  // the velocity's normal component changes sign
    rf->Update();
    I.source = vtkDataSet::SafeDownCast(rf->GetOutputDataObject(0));
    if (!I.source) throw CompareError(path + ": reflection failed");
    I.data += std::string(", mirrored at ") + char('x' + axis) + " = " + num(at) + " m";
    img = nullptr;
  }
  if (opt.mirror.empty()) ds->GetBounds(I.bounds.data());
  else I.source->GetBounds(I.bounds.data());
  I.image = img != nullptr;
  return F;
}

FlowField::Samples FlowField::probe(const std::vector<double>& xyz) const {
  const auto& I = *impl_;
  const vtkIdType n = vtkIdType(xyz.size() / 3);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i) pts->SetPoint(i, &xyz[3 * std::size_t(i)]);
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(pts);
  vtkNew<vtkProbeFilter> pf;
  pf->SetInputData(pd);
  pf->SetSourceData(I.source);
  vtkNew<vtkStaticCellLocator> loc;
  pf->SetCellLocatorPrototype(loc);
  pf->Update();
  auto* out = pf->GetOutput();
  auto* u = out->GetPointData()->GetArray(I.velocity.c_str());
  auto* p = out->GetPointData()->GetArray(I.pressure.c_str());
  auto* mask = out->GetPointData()->GetArray(pf->GetValidPointMaskArrayName());
  if (!u || !p || !mask) throw CompareError(I.file + ": probing returned no '" + I.velocity + "'/'" + I.pressure + "'");
  Samples s;
  s.velocity.resize(3 * std::size_t(n));
  s.pressure.resize(std::size_t(n));
  s.valid.resize(std::size_t(n));
  for (vtkIdType i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) s.velocity[3 * std::size_t(i) + c] = u->GetComponent(i, c);
    s.pressure[std::size_t(i)] = p->GetComponent(i, 0) * I.scale;
    s.valid[std::size_t(i)] = mask->GetComponent(i, 0) != 0;
  }
  return s;
}

namespace {

// Fluid cells next to a patch label and the unit direction fluid -> patch, from the one patch
// scan (coupling/driver/patches.hpp).
struct PatchCells {
  std::vector<std::size_t> cells;
  std::vector<std::array<int, 3>> ijk;
  std::array<int, 3> outward{0, 0, 0};
  std::array<int, 3> lo{0, 0, 0}, hi{-1, -1, -1};  // patch voxel bounds
};

PatchCells patch_cells_of(const lbm::LabelGrid& g, lbm::Label label) {
  const driver::Patch p = driver::find_patch(g, label);
  PatchCells pc;
  pc.cells = p.fluid_neighbours;
  for (const auto& v : p.voxels) pc.ijk.push_back({v[0] + p.normal[0], v[1] + p.normal[1], v[2] + p.normal[2]});
  pc.outward = {-p.normal[0], -p.normal[1], -p.normal[2]};
  pc.lo = p.lo;
  pc.hi = p.hi;
  return pc;
}

std::string bounds_text(const std::array<double, 6>& b) {
  std::string s;
  for (int a = 0; a < 3; ++a)
    s += std::string(a ? ", " : "") + char('x' + a) + " [" + num(b[2 * a]) + ", " + num(b[2 * a + 1]) + "]";
  return s + " m";
}

}  // namespace

CompareReport compare_fields(const lbm::LabelGrid& g, const FlowField* A, const FlowField& B, const CompareOptions& opt) {
  CompareReport r;
  r.has_a = A != nullptr;
  const double dx = g.dx;
  auto centre = [&](int i, int j, int k) {
    return std::array<double, 3>{g.origin[0] + (i + 0.5) * dx, g.origin[1] + (j + 0.5) * dx, g.origin[2] + (k + 0.5) * dx};
  };
  // Geometry: the reference's mesh must span the lattice's fluid to within half a voxel.
  std::array<double, 6> fb{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
  std::vector<std::size_t> fluid;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        if (g.at(i, j, k) != lbm::kFluid) continue;
        fluid.push_back(g.index(i, j, k));
        const int v[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          fb[2 * a] = std::min(fb[2 * a], g.origin[a] + v[a] * dx);
          fb[2 * a + 1] = std::max(fb[2 * a + 1], g.origin[a] + (v[a] + 1) * dx);
        }
      }
  if (fluid.empty()) throw CompareError("the lattice has no fluid cells");
  r.fluid_cells = (long long)fluid.size();
  const auto bb = B.bounds();
  // A lattice image read back (another run) also spans its halo layer, one voxel wider.
  const double tol = (B.is_image() ? 1.5 : 0.5) * dx + 1e-12;
  bool mismatch = false;
  for (int q = 0; q < 6; ++q) mismatch |= std::abs(bb[q] - fb[q]) > tol;
  if (mismatch) {
    double ratio = 0;
    for (int a = 0; a < 3; ++a) ratio = std::max(ratio, (bb[2 * a + 1] - bb[2 * a]) / (fb[2 * a + 1] - fb[2 * a]));
    std::string hint;
    if (ratio > 500 && ratio < 2000) hint = " The reference is about 1000 times larger: are its coordinates in mm? (expected m)";
    else if (ratio > 0.0005 && ratio < 0.002) hint = " The reference is about 1000 times smaller: are the lattice's coordinates in mm?";
    throw CompareError("geometry mismatch: " + B.file() + " spans " + bounds_text(bb) + " but the lattice's fluid spans " +
                       bounds_text(fb) + " (more than " + num(tol) + " m apart)." + hint);
  }

  // Patches.
  std::vector<PatchCells> inl, outl;
  for (int k = 0; k < lbm::kMaxPatches; ++k) {
    auto pc = patch_cells_of(g, lbm::inlet_label(k));
    if (pc.cells.empty()) break;
    inl.push_back(std::move(pc));
  }
  for (int k = 0; k < lbm::kMaxPatches; ++k) {
    auto pc = patch_cells_of(g, lbm::outlet_label(k));
    if (pc.cells.empty()) break;
    outl.push_back(std::move(pc));
  }
  if (inl.empty()) throw CompareError("the lattice has no inlet (the primary centreline starts at inlet 0)");
  auto name = [&](const std::vector<std::string>& v, std::size_t k, const char* d) { return k < v.size() ? v[k] : d + std::to_string(k); };

  // Primary centreline: from the centre of inlet 0 along its inward normal.
  const auto& in0 = inl[0];
  int axis = in0.outward[0] ? 0 : in0.outward[1] ? 1 : 2;
  const int inward = -in0.outward[axis];
  const int t1 = (axis + 1) % 3, t2 = (axis + 2) % 3;
  const int thin = (in0.hi[t1] - in0.lo[t1]) <= (in0.hi[t2] - in0.lo[t2]) ? t1 : t2, wide = thin == t1 ? t2 : t1;
  const int width = in0.hi[thin] - in0.lo[thin] + 1;
  const int layer = in0.lo[axis];  // the patch voxel layer
  const double plane = g.origin[axis] + (layer + (inward > 0 ? 1 : 0)) * dx;
  std::array<double, 3> c0{};
  c0[thin] = g.origin[thin] + 0.5 * (in0.lo[thin] + in0.hi[thin] + 1) * dx;
  c0[wide] = g.origin[wide] + 0.5 * (in0.lo[wide] + in0.hi[wide] + 1) * dx;
  c0[axis] = plane;
  auto cell_index = [&](double x, int a) { return int(std::floor((x - g.origin[a]) / dx)); };
  std::vector<double> line_s;
  r.straight_run = -1;
  for (int m = 0;; ++m) {
    int ijk[3];
    ijk[axis] = layer + inward * (m + 1);
    ijk[thin] = cell_index(c0[thin], thin);
    ijk[wide] = cell_index(c0[wide], wide);
    if (!g.inside(ijk[0], ijk[1], ijk[2]) || g.at(ijk[0], ijk[1], ijk[2]) != lbm::kFluid) break;
    if (r.straight_run < 0) {
      int ext = 1;
      for (int dir : {-1, 1}) {
        int q[3] = {ijk[0], ijk[1], ijk[2]};
        for (q[thin] += dir; g.inside(q[0], q[1], q[2]) && g.at(q[0], q[1], q[2]) == lbm::kFluid; q[thin] += dir) ++ext;
      }
      if (ext != width) r.straight_run = m * dx;
    }
    line_s.push_back((m + 0.5) * dx);
  }
  const double line_len = line_s.size() * dx;
  if (r.straight_run < 0) r.straight_run = line_len;
  std::vector<double> stations = opt.stations;
  if (stations.empty()) stations = {0.25 * r.straight_run, 0.5 * r.straight_run, 0.75 * r.straight_run};
  for (double st : stations)
    if (!(st > 0 && st < line_len))
      throw CompareError("station " + num(st) + " m is not on the primary centreline (0, " + num(line_len) + ") m from the inlet plane");
  auto at_s = [&](double s) {
    auto x = c0;
    x[axis] = plane + inward * s;
    return x;
  };

  // All probe points: fluid centres, the centreline, station points, aperture profiles.
  std::vector<double> xyz;
  xyz.reserve(3 * (fluid.size() + 1000));
  auto push = [&](const std::array<double, 3>& x) { xyz.insert(xyz.end(), x.begin(), x.end()); };
  for (std::size_t gi : fluid) {
    const int i = int(gi % std::size_t(g.n[0])), j = int((gi / std::size_t(g.n[0])) % std::size_t(g.n[1])),
              k = int(gi / (std::size_t(g.n[0]) * std::size_t(g.n[1])));
    push(centre(i, j, k));
  }
  std::vector<Line> lines;
  Line cl;
  cl.name = "centreline";
  for (double s : line_s) cl.s.push_back(s), cl.x.push_back(at_s(s));
  lines.push_back(cl);
  Line stl;
  stl.name = "stations";
  for (double s : stations) stl.s.push_back(s), stl.x.push_back(at_s(s));
  lines.push_back(stl);
  for (double s : stations) {
    Line pl;
    pl.name = "aperture_s" + num(s, "%.4g");
    auto x = at_s(s);
    int ijk[3];
    ijk[axis] = cell_index(x[axis], axis);
    ijk[wide] = cell_index(x[wide], wide);
    ijk[thin] = cell_index(x[thin], thin);
    int lo = ijk[thin], hi = ijk[thin];
    auto fl = [&](int t) { int q[3] = {ijk[0], ijk[1], ijk[2]}; q[thin] = t; return g.inside(q[0], q[1], q[2]) && g.at(q[0], q[1], q[2]) == lbm::kFluid; };
    while (fl(lo - 1)) --lo;
    while (fl(hi + 1)) ++hi;
    const double wall = g.origin[thin] + lo * dx;
    for (int t = lo; t <= hi; ++t) {
      x[thin] = g.origin[thin] + (t + 0.5) * dx;
      pl.x.push_back(x);
      pl.s.push_back(x[thin] - wall);
    }
    lines.push_back(pl);
  }
  for (const auto& l : lines)
    for (const auto& x : l.x) push(x);

  const auto sb = B.probe(xyz);
  FlowField::Samples sa;
  if (A) sa = A->probe(xyz);
  std::size_t invalid = 0;
  for (std::size_t q = 0; q < sb.valid.size(); ++q) invalid += !sb.valid[q] || (A && !sa.valid[q]);
  if (invalid > 0)
    throw CompareError("geometry mismatch: " + std::to_string(invalid) + " of " + std::to_string(sb.valid.size()) +
                       " lattice sample points (fluid cell centres and lines) lie outside " + B.file() +
                       (A ? " or the run" : "") + "; reference spans " + bounds_text(bb) + ", the lattice's fluid " + bounds_text(fb));

  // Fluid-wide velocity difference.
  const std::size_t nf = fluid.size();
  std::vector<long long> pos(g.size(), -1);
  for (std::size_t q = 0; q < nf; ++q) pos[fluid[q]] = (long long)q;
  if (A) {
    double num2 = 0, den2 = 0;
    for (std::size_t q = 0; q < nf; ++q) {
      double d2 = 0, b2 = 0;
      for (int c = 0; c < 3; ++c) {
        const double d = sa.velocity[3 * q + c] - sb.velocity[3 * q + c];
        d2 += d * d;
        b2 += sb.velocity[3 * q + c] * sb.velocity[3 * q + c];
      }
      num2 += d2;
      den2 += b2;
      if (std::sqrt(d2) > r.max_diff) {
        r.max_diff = std::sqrt(d2);
        r.max_diff_at = {xyz[3 * q], xyz[3 * q + 1], xyz[3 * q + 2]};
      }
    }
    r.l2_rel = den2 > 0 ? std::sqrt(num2 / den2) : 0;
  }
  r.compared_cells = (long long)nf;
  const double nan = std::numeric_limits<double>::quiet_NaN();

  // Patch quantities: mean pressure on the cells next to each patch, flux through them.
  auto patch_p = [&](const PatchCells& pc, const FlowField::Samples& s) {
    double p = 0;
    for (std::size_t gi : pc.cells) p += s.pressure[std::size_t(pos[gi])];
    return p / double(pc.cells.size());
  };
  auto patch_q = [&](const PatchCells& pc, const FlowField::Samples& s) {
    double q = 0;
    for (std::size_t gi : pc.cells) {
      const std::size_t k = std::size_t(pos[gi]);
      for (int c = 0; c < 3; ++c) q += s.velocity[3 * k + c] * pc.outward[c];
    }
    return q * dx * dx;
  };
  auto drop = [&](const FlowField::Samples& s) {
    double pi = 0, po = 0;
    for (const auto& pc : inl) pi += patch_p(pc, s) / double(inl.size());
    for (const auto& pc : outl) po += patch_p(pc, s) / double(outl.size());
    return pi - po;
  };
  r.quantities.push_back({"pressure drop inlets - outlets", "Pa", A ? drop(sa) : nan, drop(sb)});
  double qa = 0, qb = 0;
  for (const auto& pc : outl) qa += A ? patch_q(pc, sa) : 0, qb += patch_q(pc, sb);
  for (std::size_t k = 0; k < outl.size(); ++k) {
    const std::string nm = name(opt.outlet_names, k, "outlet");
    r.quantities.push_back({"outflow " + nm, "mL/s", A ? patch_q(outl[k], sa) * 1e6 : nan, patch_q(outl[k], sb) * 1e6});
    r.quantities.push_back({"outflow share " + nm, "%", A ? 100 * patch_q(outl[k], sa) / qa : nan, 100 * patch_q(outl[k], sb) / qb});
  }

  // Lines.
  std::size_t off = nf;
  for (auto& l : lines) {
    for (std::size_t q = 0; q < l.x.size(); ++q, ++off) {
      l.u_b.push_back(sb.velocity[3 * off + axis] * inward);
      l.p_b.push_back(sb.pressure[off]);
      l.u_a.push_back(A ? sa.velocity[3 * off + axis] * inward : nan);
      l.p_a.push_back(A ? sa.pressure[off] : nan);
    }
  }
  const auto& S = lines[1];
  r.quantities.push_back({"centreline p(" + num(stations.front(), "%.4g") + ") - p(" + num(stations.back(), "%.4g") + ")", "Pa",
                          A ? S.p_a.front() - S.p_a.back() : nan, S.p_b.front() - S.p_b.back()});
  for (std::size_t q = 0; q < stations.size(); ++q)
    r.quantities.push_back({"centreline u at s = " + num(stations[q], "%.4g") + " m", "m/s", S.u_a[q], S.u_b[q]});
  for (std::size_t q = 2; q < lines.size(); ++q) {
    const auto& l = lines[q];
    double peak_b = 0, peak_a = 0, dmax = 0;
    for (std::size_t i = 0; i < l.u_b.size(); ++i) {
      peak_b = std::max(peak_b, l.u_b[i]);
      if (A) peak_a = std::max(peak_a, l.u_a[i]), dmax = std::max(dmax, std::abs(l.u_a[i] - l.u_b[i]));
    }
    r.quantities.push_back({l.name + " peak", "m/s", A ? peak_a : nan, peak_b});
    if (A) r.quantities.push_back({l.name + " max |du| / peak", "%", 100 * dmax / peak_b, 0});
    r.quantities.push_back({l.name + " u at first cell (" + num(l.s.front() * 1e3, "%.3g") + " mm)", "m/s", l.u_a.front(), l.u_b.front()});
  }
  lines.erase(lines.begin() + 1);
  r.lines = std::move(lines);
  return r;
}

std::string format_report(const CompareReport& r, const std::string& na, const std::string& nb) {
  std::ostringstream o;
  char b[256];
  if (r.has_a) {
    std::snprintf(b, sizeof b, "%-44s %-5s %12s %12s %12s %9s\n", "quantity", "unit", "run", "reference", "run - ref", "rel");
    o << "run:       " << na << "\nreference: " << nb << "\n" << b;
  } else {
    std::snprintf(b, sizeof b, "%-44s %-5s %12s\n", "quantity", "unit", "reference");
    o << "reference: " << nb << " (sampled at the lattice of " << na << ")\n" << b;
  }
  for (const auto& q : r.quantities) {
    if (!r.has_a) {
      if (q.name.find("max |du|") != std::string::npos) continue;
      std::snprintf(b, sizeof b, "%-44s %-5s %12.5g\n", q.name.c_str(), q.unit.c_str(), q.b);
    } else if (q.name.find("max |du|") != std::string::npos) {
      std::snprintf(b, sizeof b, "%-44s %-5s %12.4g\n", q.name.c_str(), q.unit.c_str(), q.a);
    } else {
      const double rel = q.b != 0 ? 100 * (q.a - q.b) / std::abs(q.b) : std::numeric_limits<double>::quiet_NaN();
      std::snprintf(b, sizeof b, "%-44s %-5s %12.5g %12.5g %12.4g %8.2f%%\n", q.name.c_str(), q.unit.c_str(), q.a, q.b, q.a - q.b, rel);
    }
    o << b;
  }
  if (r.has_a) {
    std::snprintf(b, sizeof b, "velocity over the fluid (%lld cells): relative L2 difference %.4g %%, max |du| %.4g m/s at (%.4g, %.4g, %.4g) m\n",
                  r.compared_cells, 100 * r.l2_rel, r.max_diff, r.max_diff_at[0], r.max_diff_at[1], r.max_diff_at[2]);
    o << b;
  }
  std::snprintf(b, sizeof b, "primary straight run %.4g m (stations default to its quarter points)\n", r.straight_run);
  o << b;
  return o.str();
}

void write_report_csv(const CompareReport& r, const std::string& out_dir) {
  fs::create_directories(out_dir);
  std::ostringstream s;
  s << "quantity,unit,run,reference\n";
  for (const auto& q : r.quantities) s << "\"" << q.name << "\"," << q.unit << "," << num(q.a, "%.9g") << "," << num(q.b, "%.9g") << "\n";
  if (r.has_a) {
    s << "\"velocity relative L2 difference\",1," << num(r.l2_rel, "%.9g") << ",0\n";
    s << "\"velocity max |du|\",m/s," << num(r.max_diff, "%.9g") << ",0\n";
  }
  write_text_atomic((fs::path(out_dir) / "summary.csv").string(), s.str());
  std::ostringstream l;
  l << "line,s_m,x_m,y_m,z_m,u_run,u_ref,p_run_Pa,p_ref_Pa\n";
  for (const auto& line : r.lines)
    for (std::size_t i = 0; i < line.s.size(); ++i)
      l << line.name << "," << num(line.s[i], "%.9g") << "," << num(line.x[i][0], "%.9g") << "," << num(line.x[i][1], "%.9g") << ","
        << num(line.x[i][2], "%.9g") << "," << num(line.u_a[i], "%.9g") << "," << num(line.u_b[i], "%.9g") << ","
        << num(line.p_a[i], "%.9g") << "," << num(line.p_b[i], "%.9g") << "\n";
  write_text_atomic((fs::path(out_dir) / "lines.csv").string(), l.str());
}

}  // namespace proppant::io
