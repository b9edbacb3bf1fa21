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

namespace {

// The file a path names: itself, a run directory's last fluid output, or a foamToVTK
// directory's latest time.
std::string resolve_input(const std::string& path_in) {
  if (!fs::exists(path_in)) throw CompareError(path_in + ": no such file or directory");
  std::string path = path_in;
  if (fs::is_directory(path)) path = fs::exists(fs::path(path) / "fluid.pvd") ? last_fluid_file(path) : latest_in_dir(path);
  if (!fs::is_regular_file(path)) throw CompareError(path + ": no such file");
  return path;
}

// The volume data set of a legacy .vtk or an XML VTK file (a multiblock's internal mesh).
vtkSmartPointer<vtkDataSet> read_dataset(const std::string& path) {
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
  return ds;
}

// The arrays to read (OpenFOAM's U/p or proppant's names unless given) and the pressure's kind
// and scale to Pa.
struct ArrayChoice {
  std::string velocity, pressure, kind;
  double scale = 1;
};

ArrayChoice choose_arrays(vtkDataSet* ds, const FlowField::Options& opt, const std::string& path) {
  ArrayChoice a;
  const bool foam = has_array(ds, "U") && !has_array(ds, "velocity");
  a.velocity = !opt.velocity.empty() ? opt.velocity : foam ? "U" : "velocity";
  a.pressure = !opt.pressure.empty() ? opt.pressure : foam ? "p" : "pressure";
  a.kind = opt.pressure_kind != "auto" ? opt.pressure_kind : foam ? "kinematic" : "dynamic";
  if (a.kind != "kinematic" && a.kind != "dynamic")
    throw CompareError("pressure kind must be 'kinematic', 'dynamic' or 'auto', got '" + a.kind + "'");
  for (const auto& n : {a.velocity, a.pressure})
    if (!has_array(ds, n)) {
      std::string have;
      for (int i = 0; i < ds->GetPointData()->GetNumberOfArrays(); ++i) have += std::string(" ") + ds->GetPointData()->GetArrayName(i);
      for (int i = 0; i < ds->GetCellData()->GetNumberOfArrays(); ++i) have += std::string(" ") + ds->GetCellData()->GetArrayName(i);
      throw CompareError(path + ": no array '" + n + "' (arrays:" + have + "); name it with --fv-velocity / --fv-pressure");
    }
  if (a.kind == "kinematic") {
    if (!opt.density)
      throw CompareError(path + ": pressure '" + a.pressure + "' is kinematic (p/rho, as OpenFOAM's incompressible solvers write it): "
                         "give --case CASE or --density RHO (kg/m^3), or --fv-pressure-kind dynamic if it is in Pa");
    if (!(*opt.density > 0)) throw CompareError("--density must be > 0");
    a.scale = *opt.density;
  }
  return a;
}

// Point or cell data (point data if present: linear within a cell), with a 3-vector velocity.
std::string choose_data(vtkDataSet* ds, const FlowField::Options& opt, const ArrayChoice& a, const std::string& path) {
  const bool point = ds->GetPointData()->GetArray(a.velocity.c_str()) && ds->GetPointData()->GetArray(a.pressure.c_str());
  const bool cell = ds->GetCellData()->GetArray(a.velocity.c_str()) && ds->GetCellData()->GetArray(a.pressure.c_str());
  std::string data = opt.data;
  if (data == "auto") data = point ? "point" : "cell";
  if ((data == "point" && !point) || (data == "cell" && !cell) || (data != "point" && data != "cell"))
    throw CompareError(path + ": both '" + a.velocity + "' and '" + a.pressure + "' are needed as " + data + " data");
  auto* uarr = (data == "point" ? static_cast<vtkDataSetAttributes*>(ds->GetPointData()) : ds->GetCellData())->GetArray(a.velocity.c_str());
  if (uarr->GetNumberOfComponents() != 3)
    throw CompareError(path + ": '" + a.velocity + "' has " + std::to_string(uarr->GetNumberOfComponents()) + " components, expected a 3-vector");
  return data;
}

// Keep only the two arrays, as the kind chosen; image cell data become point data at the cell
// centres (the lattice's values live there), so probing is linear between centres (`data` then
// says so).
vtkSmartPointer<vtkDataSet> keep_arrays(vtkDataSet* ds, const ArrayChoice& a, std::string& data) {
  auto* img = vtkImageData::SafeDownCast(ds);
  if (img && data == "cell") {
    vtkNew<vtkImageData> c;
    int ext6[6];
    img->GetExtent(ext6);
    double o[3], sp[3];
    img->GetOrigin(o);
    img->GetSpacing(sp);
    c->SetDimensions(ext6[1] - ext6[0], ext6[3] - ext6[2], ext6[5] - ext6[4]);
    c->SetSpacing(sp);
    c->SetOrigin(o[0] + (ext6[0] + 0.5) * sp[0], o[1] + (ext6[2] + 0.5) * sp[1], o[2] + (ext6[4] + 0.5) * sp[2]);
    c->GetPointData()->AddArray(img->GetCellData()->GetArray(a.velocity.c_str()));
    c->GetPointData()->AddArray(img->GetCellData()->GetArray(a.pressure.c_str()));
    data = "image cell-centre";
    return vtkSmartPointer<vtkDataSet>(c.GetPointer());
  }
  vtkSmartPointer<vtkDataSet> c;
  c.TakeReference(ds->NewInstance());
  c->CopyStructure(ds);
  auto* from = data == "point" ? ds->GetPointData() : static_cast<vtkDataSetAttributes*>(ds->GetCellData());
  auto* to = data == "point" ? c->GetPointData() : static_cast<vtkDataSetAttributes*>(c->GetCellData());
  to->AddArray(from->GetArray(a.velocity.c_str()));
  to->AddArray(from->GetArray(a.pressure.c_str()));
  return c;
}

// The reflections of Options::mirror applied in order, the original kept; `data` names each.
vtkSmartPointer<vtkDataSet> mirrored(vtkSmartPointer<vtkDataSet> source, const std::vector<std::pair<int, double>>& planes,
                                     const std::string& path, std::string& data) {
  for (const auto& [axis, at] : planes) {
    if (axis < 0 || axis > 2) throw CompareError("mirror axis must be x, y or z");
    vtkNew<vtkReflectionFilter> rf;
    rf->SetInputData(source);
    rf->SetPlane(axis == 0 ? vtkReflectionFilter::USE_X : axis == 1 ? vtkReflectionFilter::USE_Y : vtkReflectionFilter::USE_Z);
    rf->SetCenter(at);
    rf->CopyInputOn();
    rf->FlipAllInputArraysOn();  // the velocity's normal component changes sign
    rf->Update();
    source = vtkDataSet::SafeDownCast(rf->GetOutputDataObject(0));
    if (!source) throw CompareError(path + ": reflection failed");
    data += std::string(", mirrored at ") + char('x' + axis) + " = " + num(at) + " m";
  }
  return source;
}

}  // namespace

FlowField FlowField::read(const std::string& path_in, const Options& opt) {
  FlowField F;
  auto& I = *F.impl_;
  I.file = resolve_input(path_in);
  const vtkSmartPointer<vtkDataSet> ds = read_dataset(I.file);
  const ArrayChoice a = choose_arrays(ds, opt, I.file);
  I.velocity = a.velocity;
  I.pressure = a.pressure;
  I.kind = a.kind;
  I.scale = a.scale;
  I.data = choose_data(ds, opt, a, I.file);
  I.source = mirrored(keep_arrays(ds, a, I.data), opt.mirror, I.file, I.data);
  if (opt.mirror.empty()) ds->GetBounds(I.bounds.data());
  else I.source->GetBounds(I.bounds.data());
  // A reflected image is no longer an image.
  I.image = vtkImageData::SafeDownCast(ds) && opt.mirror.empty();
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


// The lattice's fluid cells (grid order) and the box they span, m.
struct LatticeFluid {
  std::vector<std::size_t> cells;
  std::array<double, 6> bounds{1e300, -1e300, 1e300, -1e300, 1e300, -1e300};
};

LatticeFluid lattice_fluid(const lbm::LabelGrid& g) {
  LatticeFluid f;
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i) {
        if (g.at(i, j, k) != lbm::kFluid) continue;
        f.cells.push_back(g.index(i, j, k));
        const int v[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          f.bounds[2 * a] = std::min(f.bounds[2 * a], g.origin[a] + v[a] * g.dx);
          f.bounds[2 * a + 1] = std::max(f.bounds[2 * a + 1], g.origin[a] + (v[a] + 1) * g.dx);
        }
      }
  if (f.cells.empty()) throw CompareError("the lattice has no fluid cells");
  return f;
}

// Geometry: the reference's mesh must span the lattice's fluid to within half a voxel (a length
// unit off by 1000 is named as such).
void require_same_extent(const FlowField& B, const std::array<double, 6>& fb, double dx) {
  const auto bb = B.bounds();
  // A lattice image read back (another run) also spans its halo layer, one voxel wider.
  const double tol = (B.is_image() ? 1.5 : 0.5) * dx + 1e-12;
  bool mismatch = false;
  for (int q = 0; q < 6; ++q) mismatch |= std::abs(bb[q] - fb[q]) > tol;
  if (!mismatch) return;
  double ratio = 0;
  for (int a = 0; a < 3; ++a) ratio = std::max(ratio, (bb[2 * a + 1] - bb[2 * a]) / (fb[2 * a + 1] - fb[2 * a]));
  std::string hint;
  if (ratio > 500 && ratio < 2000) hint = " The reference is about 1000 times larger: are its coordinates in mm? (expected m)";
  else if (ratio > 0.0005 && ratio < 0.002) hint = " The reference is about 1000 times smaller: are the lattice's coordinates in mm?";
  throw CompareError("geometry mismatch: " + B.file() + " spans " + bounds_text(bb) + " but the lattice's fluid spans " +
                     bounds_text(fb) + " (more than " + num(tol) + " m apart)." + hint);
}

// Every patch with the given labels (inlet_label or outlet_label), in order, up to the first
// label that has no fluid neighbour.
std::vector<PatchCells> patches_of(const lbm::LabelGrid& g, lbm::Label (*label)(int)) {
  std::vector<PatchCells> v;
  for (int k = 0; k < lbm::kMaxPatches; ++k) {
    auto pc = patch_cells_of(g, label(k));
    if (pc.cells.empty()) break;
    v.push_back(std::move(pc));
  }
  return v;
}

// The primary centreline (docs/fv-crosscheck.md): from the centre of inlet 0 along its inward
// normal, through fluid cells; the straight run is where the aperture first differs from the
// inlet's.
struct Centreline {
  int axis = 0, inward = 1, thin = 1, wide = 2;
  double plane = 0;                   // m, the inlet plane along axis
  std::array<double, 3> c0{};         // the line's point on the inlet plane
  std::vector<double> s;              // m from the inlet plane: the fluid cell centres on the line
  double straight_run = -1;           // m
  std::array<double, 3> at(double sv) const {
    auto x = c0;
    x[axis] = plane + inward * sv;
    return x;
  }
};

int cell_index(const lbm::LabelGrid& g, double x, int a) { return int(std::floor((x - g.origin[a]) / g.dx)); }

bool fluid_at(const lbm::LabelGrid& g, const int q[3]) { return g.inside(q[0], q[1], q[2]) && g.at(q[0], q[1], q[2]) == lbm::kFluid; }

Centreline primary_centreline(const lbm::LabelGrid& g, const PatchCells& in0) {
  const double dx = g.dx;
  Centreline c;
  c.axis = in0.outward[0] ? 0 : in0.outward[1] ? 1 : 2;
  c.inward = -in0.outward[c.axis];
  const int t1 = (c.axis + 1) % 3, t2 = (c.axis + 2) % 3;
  c.thin = (in0.hi[t1] - in0.lo[t1]) <= (in0.hi[t2] - in0.lo[t2]) ? t1 : t2;
  c.wide = c.thin == t1 ? t2 : t1;
  const int width = in0.hi[c.thin] - in0.lo[c.thin] + 1;
  const int layer = in0.lo[c.axis];  // the patch voxel layer
  c.plane = g.origin[c.axis] + (layer + (c.inward > 0 ? 1 : 0)) * dx;
  c.c0[c.thin] = g.origin[c.thin] + 0.5 * (in0.lo[c.thin] + in0.hi[c.thin] + 1) * dx;
  c.c0[c.wide] = g.origin[c.wide] + 0.5 * (in0.lo[c.wide] + in0.hi[c.wide] + 1) * dx;
  c.c0[c.axis] = c.plane;
  for (int m = 0;; ++m) {
    int ijk[3];
    ijk[c.axis] = layer + c.inward * (m + 1);
    ijk[c.thin] = cell_index(g, c.c0[c.thin], c.thin);
    ijk[c.wide] = cell_index(g, c.c0[c.wide], c.wide);
    if (!fluid_at(g, ijk)) break;
    if (c.straight_run < 0) {
      int ext = 1;
      for (int dir : {-1, 1}) {
        int q[3] = {ijk[0], ijk[1], ijk[2]};
        for (q[c.thin] += dir; fluid_at(g, q); q[c.thin] += dir) ++ext;
      }
      if (ext != width) c.straight_run = m * dx;
    }
    c.s.push_back((m + 0.5) * dx);
  }
  if (c.straight_run < 0) c.straight_run = double(c.s.size()) * dx;
  return c;
}

// The stations asked for, or the quarter points of the straight run; each must lie on the line.
std::vector<double> stations_on(const Centreline& c, double dx, const std::vector<double>& asked) {
  const double line_len = double(c.s.size()) * dx;
  std::vector<double> stations = asked;
  if (stations.empty()) stations = {0.25 * c.straight_run, 0.5 * c.straight_run, 0.75 * c.straight_run};
  for (double st : stations)
    if (!(st > 0 && st < line_len))
      throw CompareError("station " + num(st) + " m is not on the primary centreline (0, " + num(line_len) + ") m from the inlet plane");
  return stations;
}

// The sampled lines: the centreline, the station points, and at each station the aperture
// profile across the thin axis at the lattice's cell centres, s from the wall.
std::vector<Line> sample_lines(const lbm::LabelGrid& g, const Centreline& c, const std::vector<double>& stations) {
  const double dx = g.dx;
  std::vector<Line> lines;
  Line cl;
  cl.name = "centreline";
  for (double s : c.s) cl.s.push_back(s), cl.x.push_back(c.at(s));
  lines.push_back(cl);
  Line stl;
  stl.name = "stations";
  for (double s : stations) stl.s.push_back(s), stl.x.push_back(c.at(s));
  lines.push_back(stl);
  for (double s : stations) {
    Line pl;
    pl.name = "aperture_s" + num(s, 4);
    auto x = c.at(s);
    int ijk[3];
    ijk[c.axis] = cell_index(g, x[c.axis], c.axis);
    ijk[c.wide] = cell_index(g, x[c.wide], c.wide);
    ijk[c.thin] = cell_index(g, x[c.thin], c.thin);
    int lo = ijk[c.thin], hi = ijk[c.thin];
    auto fl = [&](int t) { int q[3] = {ijk[0], ijk[1], ijk[2]}; q[c.thin] = t; return fluid_at(g, q); };
    while (fl(lo - 1)) --lo;
    while (fl(hi + 1)) ++hi;
    const double wall = g.origin[c.thin] + lo * dx;
    for (int t = lo; t <= hi; ++t) {
      x[c.thin] = g.origin[c.thin] + (t + 0.5) * dx;
      pl.x.push_back(x);
      pl.s.push_back(x[c.thin] - wall);
    }
    lines.push_back(pl);
  }
  return lines;
}

// All probe points: the fluid cell centres (in the order of `fluid`), then every line's points.
std::vector<double> probe_points(const lbm::LabelGrid& g, const std::vector<std::size_t>& fluid, const std::vector<Line>& lines) {
  std::vector<double> xyz;
  xyz.reserve(3 * (fluid.size() + 1000));
  auto push = [&](const std::array<double, 3>& x) { xyz.insert(xyz.end(), x.begin(), x.end()); };
  for (std::size_t gi : fluid) {
    const int i = int(gi % std::size_t(g.n[0])), j = int((gi / std::size_t(g.n[0])) % std::size_t(g.n[1])),
              k = int(gi / (std::size_t(g.n[0]) * std::size_t(g.n[1])));
    push({g.origin[0] + (i + 0.5) * g.dx, g.origin[1] + (j + 0.5) * g.dx, g.origin[2] + (k + 0.5) * g.dx});
  }
  for (const auto& l : lines)
    for (const auto& x : l.x) push(x);
  return xyz;
}

// Fluid-wide velocity difference of a against b over the first nf points: relative L2 and the
// largest |du| with its point.
void velocity_difference(const FlowField::Samples& sa, const FlowField::Samples& sb, const std::vector<double>& xyz,
                         std::size_t nf, CompareReport& r) {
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

// Patch quantities: the pressure drop (mean pressure on the fluid cells next to the inlets minus
// that next to the outlets) and each outlet's flow and share.
void patch_quantities(const std::vector<PatchCells>& inl, const std::vector<PatchCells>& outl, const std::vector<long long>& pos,
                      double dx, const FlowField::Samples* sa, const FlowField::Samples& sb, const CompareOptions& opt,
                      CompareReport& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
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
  r.quantities.push_back({"pressure drop inlets - outlets", "Pa", sa ? drop(*sa) : nan, drop(sb)});
  double qa = 0, qb = 0;
  for (const auto& pc : outl) qa += sa ? patch_q(pc, *sa) : 0, qb += patch_q(pc, sb);
  for (std::size_t k = 0; k < outl.size(); ++k) {
    const std::string nm = k < opt.outlet_names.size() ? opt.outlet_names[k] : "outlet" + std::to_string(k);
    r.quantities.push_back({"outflow " + nm, "mL/s", sa ? patch_q(outl[k], *sa) * 1e6 : nan, patch_q(outl[k], sb) * 1e6});
    r.quantities.push_back({"outflow share " + nm, "%", sa ? 100 * patch_q(outl[k], *sa) / qa : nan, 100 * patch_q(outl[k], sb) / qb});
  }
}

// Line values (the velocity component along the primary flow, the pressure) from the samples
// after the first `off` points, and the quantities read off them: the centreline pressure
// difference and velocities at the stations, each profile's peak, largest difference and wall cell.
void line_quantities(std::vector<Line>& lines, const Centreline& c, const std::vector<double>& stations, std::size_t off,
                     const FlowField::Samples* sa, const FlowField::Samples& sb, CompareReport& r) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (auto& l : lines) {
    for (std::size_t q = 0; q < l.x.size(); ++q, ++off) {
      l.u_b.push_back(sb.velocity[3 * off + c.axis] * c.inward);
      l.p_b.push_back(sb.pressure[off]);
      l.u_a.push_back(sa ? sa->velocity[3 * off + c.axis] * c.inward : nan);
      l.p_a.push_back(sa ? sa->pressure[off] : nan);
    }
  }
  const auto& S = lines[1];
  r.quantities.push_back({"centreline p(" + num(stations.front(), 4) + ") - p(" + num(stations.back(), 4) + ")", "Pa",
                          sa ? S.p_a.front() - S.p_a.back() : nan, S.p_b.front() - S.p_b.back()});
  for (std::size_t q = 0; q < stations.size(); ++q)
    r.quantities.push_back({"centreline u at s = " + num(stations[q], 4) + " m", "m/s", S.u_a[q], S.u_b[q]});
  for (std::size_t q = 2; q < lines.size(); ++q) {
    const auto& l = lines[q];
    double peak_b = 0, peak_a = 0, dmax = 0;
    for (std::size_t i = 0; i < l.u_b.size(); ++i) {
      peak_b = std::max(peak_b, l.u_b[i]);
      if (sa) peak_a = std::max(peak_a, l.u_a[i]), dmax = std::max(dmax, std::abs(l.u_a[i] - l.u_b[i]));
    }
    r.quantities.push_back({l.name + " peak", "m/s", sa ? peak_a : nan, peak_b});
    if (sa) r.quantities.push_back({l.name + " max |du| / peak", "%", 100 * dmax / peak_b, 0});
    r.quantities.push_back({l.name + " u at first cell (" + num(l.s.front() * 1e3, 3) + " mm)", "m/s", l.u_a.front(), l.u_b.front()});
  }
}

}  // namespace

CompareReport compare_fields(const lbm::LabelGrid& g, const FlowField* A, const FlowField& B, const CompareOptions& opt) {
  CompareReport r;
  r.has_a = A != nullptr;
  const LatticeFluid fluid = lattice_fluid(g);
  r.fluid_cells = (long long)fluid.cells.size();
  require_same_extent(B, fluid.bounds, g.dx);

  const std::vector<PatchCells> inl = patches_of(g, lbm::inlet_label), outl = patches_of(g, lbm::outlet_label);
  if (inl.empty()) throw CompareError("the lattice has no inlet (the primary centreline starts at inlet 0)");
  const Centreline cl = primary_centreline(g, inl[0]);
  r.straight_run = cl.straight_run;
  const std::vector<double> stations = stations_on(cl, g.dx, opt.stations);
  std::vector<Line> lines = sample_lines(g, cl, stations);

  const std::vector<double> xyz = probe_points(g, fluid.cells, lines);
  const auto sb = B.probe(xyz);
  FlowField::Samples sa;
  if (A) sa = A->probe(xyz);
  std::size_t invalid = 0;
  for (std::size_t q = 0; q < sb.valid.size(); ++q) invalid += !sb.valid[q] || (A && !sa.valid[q]);
  if (invalid > 0)
    throw CompareError("geometry mismatch: " + std::to_string(invalid) + " of " + std::to_string(sb.valid.size()) +
                       " lattice sample points (fluid cell centres and lines) lie outside " + B.file() +
                       (A ? " or the run" : "") + "; reference spans " + bounds_text(B.bounds()) + ", the lattice's fluid " +
                       bounds_text(fluid.bounds));

  const std::size_t nf = fluid.cells.size();
  std::vector<long long> pos(g.size(), -1);
  for (std::size_t q = 0; q < nf; ++q) pos[fluid.cells[q]] = (long long)q;
  if (A) velocity_difference(sa, sb, xyz, nf, r);
  r.compared_cells = (long long)nf;
  patch_quantities(inl, outl, pos, g.dx, A ? &sa : nullptr, sb, opt, r);
  line_quantities(lines, cl, stations, nf, A ? &sa : nullptr, sb, r);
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
  for (const auto& q : r.quantities) s << "\"" << q.name << "\"," << q.unit << "," << num(q.a, 9) << "," << num(q.b, 9) << "\n";
  if (r.has_a) {
    s << "\"velocity relative L2 difference\",1," << num(r.l2_rel, 9) << ",0\n";
    s << "\"velocity max |du|\",m/s," << num(r.max_diff, 9) << ",0\n";
  }
  write_text_atomic((fs::path(out_dir) / "summary.csv").string(), s.str());
  std::ostringstream l;
  l << "line,s_m,x_m,y_m,z_m,u_run,u_ref,p_run_Pa,p_ref_Pa\n";
  for (const auto& line : r.lines)
    for (std::size_t i = 0; i < line.s.size(); ++i)
      l << line.name << "," << num(line.s[i], 9) << "," << num(line.x[i][0], 9) << "," << num(line.x[i][1], 9) << ","
        << num(line.x[i][2], 9) << "," << num(line.u_a[i], 9) << "," << num(line.u_b[i], 9) << ","
        << num(line.p_a[i], 9) << "," << num(line.p_b[i], 9) << "\n";
  write_text_atomic((fs::path(out_dir) / "lines.csv").string(), l.str());
}

}  // namespace proppant::io
