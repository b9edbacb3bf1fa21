#include "coupling/vtk_io.hpp"

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkCellArray.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <cerrno>

namespace fs = std::filesystem;

namespace proppant::io {

namespace {

std::string temp_name(const std::string& path) {
  return path + ".tmp" + std::to_string(::getpid());
}

void finish_atomic(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp);
    throw std::runtime_error("cannot rename " + tmp + " to " + path + ": " + ec.message());
  }
}

vtkSmartPointer<vtkDoubleArray> to_vtk(const Field& f, std::size_t tuples) {
  if (f.components < 1 || f.values.size() != tuples * static_cast<std::size_t>(f.components))
    throw std::runtime_error("field '" + f.name + "' has " + std::to_string(f.values.size()) +
                             " values, expected " + std::to_string(tuples) + " x " +
                             std::to_string(f.components));
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(f.name.c_str());
  a->SetNumberOfComponents(f.components);
  // The field's own buffer, not a copy (save = 1: VTK neither frees nor, in a writer, modifies
  // it; the field outlives the write). A fluid output of the thesis T is 8.8 M voxels x 8
  // numbers: a copy was a further 560 MB to allocate, fault in and fill per output.
  a->SetArray(const_cast<double*>(f.values.data()), static_cast<vtkIdType>(f.values.size()), 1);
  return a;
}

std::vector<Field> from_vtk(vtkDataSetAttributes* attrs) {
  std::vector<Field> out;
  for (int i = 0; i < attrs->GetNumberOfArrays(); ++i) {
    vtkDataArray* a = attrs->GetArray(i);
    if (!a) continue;
    Field f;
    f.name = a->GetName() ? a->GetName() : "";
    f.components = a->GetNumberOfComponents();
    f.values.resize(static_cast<std::size_t>(a->GetNumberOfTuples()) * f.components);
    for (vtkIdType t = 0; t < a->GetNumberOfTuples(); ++t)
      for (int c = 0; c < f.components; ++c)
        f.values[static_cast<std::size_t>(t) * f.components + c] = a->GetComponent(t, c);
    out.push_back(std::move(f));
  }
  return out;
}

template <class Writer>
void write_with(Writer* w, const std::string& path) {
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  const std::string tmp = temp_name(path);
  w->SetFileName(tmp.c_str());
  if (w->Write() != 1) {
    fs::remove(tmp);
    throw std::runtime_error("VTK could not write " + path);
  }
  finish_atomic(tmp, path);
}

// VTK 9.1's XML image reader trusts the attributes of its DataArrays: it dereferences a null
// pointer when an inline ASCII array holds fewer values than its piece's extent needs (a label
// file cut short), and streams a null or unknown `format` or `type` string into its error
// message, or reads through a null array, when one is missing or misspelt (tests/fuzz/fuzz_vti;
// the inputs are in tests/data/fuzz/vti/). Every DataArray is therefore checked here first, with
// VTK's own XML parser: a known numeric type, a known format (an appended one with an offset),
// a name unique in its group, a sane component count, and for ASCII arrays as many numeric
// values as the extent needs.
namespace {

bool one_of(const char* v, std::initializer_list<const char*> names) {
  if (!v) return false;
  for (const char* n : names)
    if (std::strcmp(v, n) == 0) return true;
  return false;
}

// Whether VTK's ASCII parser reads `tok` as one value of `type`: it streams each value with
// operator>> and fails at a token it cannot take whole (".0" or "1e3" for an integer type, an
// overflowing float; 80064 in a UInt8 array, found by the fuzzer), after which it crashes
// formatting its message. Integers must also lie in the type's range: a label of 300 is an
// error, not 44.
template <class T>
bool streams_as(const std::string& tok) {
  std::istringstream in(tok);
  T v{};
  in >> v;
  return !in.fail() && in.eof();
}
bool integer_in(const std::string& tok, long long lo, unsigned long long hi) {
  if (tok.empty() || tok[0] == '-') return streams_as<long long>(tok) && std::stoll(tok) >= lo;
  return streams_as<unsigned long long>(tok) && std::stoull(tok) <= hi;
}
bool reads_as(const char* type, const std::string& tok) {
  const std::string t = type;
  if (t == "Int8") return integer_in(tok, INT8_MIN, INT8_MAX);
  if (t == "UInt8") return integer_in(tok, 0, UINT8_MAX);
  if (t == "Int16") return integer_in(tok, INT16_MIN, INT16_MAX);
  if (t == "UInt16") return integer_in(tok, 0, UINT16_MAX);
  if (t == "Int32") return integer_in(tok, INT32_MIN, INT32_MAX);
  if (t == "UInt32") return integer_in(tok, 0, UINT32_MAX);
  if (t == "Int64") return integer_in(tok, INT64_MIN, INT64_MAX);
  if (t == "UInt64") return integer_in(tok, 0, UINT64_MAX);
  if (t == "Float32") return streams_as<float>(tok);
  return streams_as<double>(tok);
}

void check_data_array(const std::string& path, const char* group, vtkXMLDataElement* arr) {
  const char* name = arr->GetAttribute("Name");
  const std::string what = path + ": " + group + " DataArray '" + (name ? name : "") + "'";
  if (!name || !*name) throw std::runtime_error(path + ": a " + group + " DataArray has no Name attribute");
  const char* type = arr->GetAttribute("type");
  if (!one_of(type, {"Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64", "Float32", "Float64"}))
    throw std::runtime_error(what + ": type '" + (type ? type : "(none)") +
                             "' is not one of Int8 UInt8 Int16 UInt16 Int32 UInt32 Int64 UInt64 Float32 Float64");
  const char* format = arr->GetAttribute("format");
  if (!one_of(format, {"ascii", "binary", "appended"}))
    throw std::runtime_error(what + ": format '" + (format ? format : "(none)") + "' is not ascii, binary or appended");
  if (std::strcmp(format, "appended") == 0) {
    const char* off = arr->GetAttribute("offset");
    char* end = nullptr;
    const long long o = off ? std::strtoll(off, &end, 10) : -1;
    if (!off || end == off || *end || o < 0)
      throw std::runtime_error(what + ": an appended array needs a non-negative integer offset attribute");
  }
  if (const char* nc = arr->GetAttribute("NumberOfComponents")) {
    char* end = nullptr;
    const long c = std::strtol(nc, &end, 10);
    if (end == nc || *end || c < 1 || c > 64)
      throw std::runtime_error(what + ": NumberOfComponents '" + nc + "' is not an integer in [1, 64]");
  }
}

// An attribute that must hold exactly `count` numbers of type T (VTK reads the first `count` and
// goes on with whatever follows: a WholeExtent of "0 6 0 3 0 3.001 0.001" crashed its reader).
template <class T>
void check_numbers(const std::string& path, vtkXMLDataElement* e, const char* attr, std::size_t count, bool required) {
  const char* v = e->GetAttribute(attr);
  if (!v) {
    if (required) throw std::runtime_error(path + ": " + e->GetName() + " has no " + attr + " attribute");
    return;
  }
  std::istringstream in(v);
  std::size_t n = 0;
  for (std::string tok; in >> tok; ++n)
    if (!streams_as<T>(tok))
      throw std::runtime_error(path + ": " + e->GetName() + " " + attr + " '" + std::string(v).substr(0, 60) + "': '" +
                               tok.substr(0, 20) + "' is not " + (std::is_integral_v<T> ? "an integer" : "a number"));
  if (n != count)
    throw std::runtime_error(path + ": " + e->GetName() + " " + attr + " '" + std::string(v).substr(0, 60) + "' has " +
                             std::to_string(n) + " values, not " + std::to_string(count));
}

}  // namespace

void check_arrays(const std::string& path) {
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(path.c_str());
  if (!parser->Parse()) throw std::runtime_error(path + ": not well-formed XML");
  vtkXMLDataElement* root = parser->GetRootElement();
  vtkXMLDataElement* img = root ? root->FindNestedElementWithName("ImageData") : nullptr;
  if (!img) return;  // VTK refuses it with its own message
  auto check_choice = [&](const char* attr, std::initializer_list<const char*> names) {
    const char* v = root->GetAttribute(attr);
    if (v && !one_of(v, names)) throw std::runtime_error(path + ": VTKFile " + attr + " '" + std::string(v).substr(0, 40) + "' is not known");
  };
  check_choice("type", {"ImageData"});
  check_choice("byte_order", {"LittleEndian", "BigEndian"});
  check_choice("header_type", {"UInt32", "UInt64"});
  check_choice("compressor", {"vtkZLibDataCompressor", "vtkLZ4DataCompressor", "vtkLZMADataCompressor"});
  if (const char* v = root->GetAttribute("version")) {
    const std::string ver = v;
    const auto dot = ver.find('.');
    const bool digits = dot != std::string::npos && dot > 0 && dot + 1 < ver.size() &&
                        std::all_of(ver.begin(), ver.end(), [](char c) { return c == '.' || (c >= '0' && c <= '9'); }) &&
                        ver.find('.', dot + 1) == std::string::npos;
    if (!digits) throw std::runtime_error(path + ": VTKFile version '" + ver.substr(0, 40) + "' is not major.minor");
  }
  check_numbers<int>(path, img, "WholeExtent", 6, true);
  check_numbers<double>(path, img, "Origin", 3, false);
  check_numbers<double>(path, img, "Spacing", 3, false);
  check_numbers<double>(path, img, "Direction", 9, false);
  // The parser keeps no inline array text, only where each element starts.
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // One Piece, and nothing but FieldData beside it (VTK's reader crashed on a CellData placed
  // directly in ImageData with no Piece, found by the fuzzer).
  int pieces = 0;
  for (int pc = 0; pc < img->GetNumberOfNestedElements(); ++pc) {
    const char* n = img->GetNestedElement(pc)->GetName();
    if (n && std::strcmp(n, "Piece") == 0) ++pieces;
    else if (!n || std::strcmp(n, "FieldData") != 0)
      throw std::runtime_error(path + ": ImageData holds a <" + (n ? std::string(n).substr(0, 40) : std::string("?")) +
                               "> element; only Piece and FieldData belong there");
    else
      for (int m = 0; m < img->GetNestedElement(pc)->GetNumberOfNestedElements(); ++m)
        check_data_array(path, "FieldData", img->GetNestedElement(pc)->GetNestedElement(m));
  }
  if (pieces != 1) throw std::runtime_error(path + ": ImageData has " + std::to_string(pieces) + " Piece elements; one is read");
  for (int pc = 0; pc < img->GetNumberOfNestedElements(); ++pc) {
    vtkXMLDataElement* piece = img->GetNestedElement(pc);
    if (!piece->GetName() || std::strcmp(piece->GetName(), "Piece") != 0) continue;
    check_numbers<int>(path, piece, "Extent", 6, true);
    int e[6], w[6];
    if (piece->GetVectorAttribute("Extent", 6, e) != 6) continue;
    if (img->GetVectorAttribute("WholeExtent", 6, w) == 6 && !std::equal(e, e + 6, w))
      throw std::runtime_error(path + ": the piece's Extent differs from the WholeExtent (only single-piece files are read)");
    double points = 1, cells = 1;
    for (int a = 0; a < 3; ++a) {
      const double d = double(e[2 * a + 1]) - double(e[2 * a]) + 1;
      points *= d;
      cells *= std::max(d - 1, 1.0);
    }
    for (int k = 0; k < piece->GetNumberOfNestedElements(); ++k) {
      vtkXMLDataElement* group = piece->GetNestedElement(k);
      const char* gname = group->GetName();
      if (!gname || (std::strcmp(gname, "CellData") != 0 && std::strcmp(gname, "PointData") != 0)) continue;
      const double tuples = std::strcmp(gname, "CellData") == 0 ? cells : points;
      std::vector<std::string> names;
      for (int m = 0; m < group->GetNumberOfNestedElements(); ++m) {
        vtkXMLDataElement* arr = group->GetNestedElement(m);
        if (!arr->GetName() || std::strcmp(arr->GetName(), "DataArray") != 0) continue;
        check_data_array(path, gname, arr);
        const char* name = arr->GetAttribute("Name");
        if (std::find(names.begin(), names.end(), name) != names.end())
          throw std::runtime_error(path + ": " + gname + " has two DataArrays named '" + name + "'");
        names.emplace_back(name);
        const char* format = arr->GetAttribute("format");
        if (std::strcmp(format, "ascii") != 0) continue;
        int comps = 1;
        arr->GetScalarAttribute("NumberOfComponents", comps);
        std::size_t values = 0;
        const auto at = static_cast<std::size_t>(std::max<vtkTypeInt64>(arr->GetXMLByteIndex(), 0));
        const std::size_t open = std::min(text.find('>', std::min(at, text.size())), text.size());
        const std::size_t close = std::min(text.find('<', open), text.size());
        std::istringstream data(text.substr(std::min(open + 1, close), close - std::min(open + 1, close)));
        const char* type = arr->GetAttribute("type");
        for (std::string tok; data >> tok;) {
          if (!reads_as(type, tok))
            throw std::runtime_error(path + ": " + gname + " array '" + name + "': value " + std::to_string(values + 1) +
                                     " is '" + tok.substr(0, 20) + "', not a " + type + " value");
          ++values;
        }
        if (double(values) < tuples * std::max(comps, 1))
          throw std::runtime_error(path + ": " + gname + " array '" + name + "' has " + std::to_string(values) +
                                   " values, the piece's extent needs " + std::to_string(static_cast<long long>(tuples * std::max(comps, 1))));
      }
    }
  }
}

// The same reader also crashes formatting its error message when an array cannot be read for other
// reasons (a DataArray without a format attribute: a null attribute string is streamed; found by
// the fuzzer after the check above). The file is therefore read once in a child process first: if
// VTK crashes or fails there, the parent reports a malformed file instead of crashing. Runs at
// load time, before any solver thread exists.
void probe_in_child(const std::string& path) {
  const pid_t pid = ::fork();
  if (pid < 0) return;  // cannot fork: read directly
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    if (null >= 0) ::dup2(null, 2);
    // VTK's messages stay on: formatting some of them is where it crashes.
    vtkNew<vtkXMLImageDataReader> r;
    r->SetFileName(path.c_str());
    r->Update();
    ::_exit(r->GetErrorCode() == 0 && r->GetOutput() ? 0 : 3);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  // Exit 3: VTK reported an error (reading it again here can crash, as above); a signal: it crashed.
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error(path + ": malformed .vti: VTK's reader " +
                             std::string(WIFEXITED(status) && WEXITSTATUS(status) == 3 ? "could not read it" : "crashed on it") +
                             "; check that every DataArray has type, Name and format attributes and as many values as the extent needs");
}

bool g_child_probe = true;

void require_readable(const std::string& path) {
  if (!fs::is_regular_file(path)) throw std::runtime_error(path + ": no such file");
}

}  // namespace

void write_vti(const std::string& path, std::array<int, 3> n, double dx,
               std::array<double, 3> origin, const std::vector<Field>& cell_fields) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(n[0] + 1, n[1] + 1, n[2] + 1);
  img->SetSpacing(dx, dx, dx);
  img->SetOrigin(origin[0], origin[1], origin[2]);
  const std::size_t cells = static_cast<std::size_t>(n[0]) * n[1] * n[2];
  for (const auto& f : cell_fields) img->GetCellData()->AddArray(to_vtk(f, cells));
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetInputData(img);
  write_with(w.Get(), path);
}

void write_vtp(const std::string& path, const std::vector<double>& xyz,
               const std::vector<Field>& point_fields) {
  if (xyz.size() % 3) throw std::runtime_error("write_vtp: xyz size not a multiple of 3");
  const std::size_t np = xyz.size() / 3;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  pts->SetNumberOfPoints(static_cast<vtkIdType>(np));
  for (std::size_t i = 0; i < np; ++i)
    pts->SetPoint(static_cast<vtkIdType>(i), xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
  vtkNew<vtkCellArray> verts;
  for (std::size_t i = 0; i < np; ++i) {
    vtkIdType id = static_cast<vtkIdType>(i);
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  for (const auto& f : point_fields) poly->GetPointData()->AddArray(to_vtk(f, np));
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(poly);
  write_with(w.Get(), path);
}

void set_vti_child_probe(bool on) { g_child_probe = on; }
bool vti_child_probe() { return g_child_probe; }

ImageRead read_vti(const std::string& path) {
  require_readable(path);
  vtkNew<vtkXMLImageDataReader> r;
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error(path + ": not a VTK XML image data (.vti) file");
  check_arrays(path);
  if (g_child_probe) probe_in_child(path);
  r->SetFileName(path.c_str());
  r->Update();
  vtkImageData* img = r->GetOutput();
  if (!img) throw std::runtime_error(path + ": VTK could not read the image");
  int dims[3];
  double sp[3], org[3];
  img->GetDimensions(dims);
  img->GetSpacing(sp);
  img->GetOrigin(org);
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(sp[a]) || !(sp[a] > 0) || !std::isfinite(org[a]))
      throw std::runtime_error(path + ": spacing and origin must be finite and the spacing positive");
  if (std::abs(sp[1] - sp[0]) > 1e-9 * sp[0] || std::abs(sp[2] - sp[0]) > 1e-9 * sp[0])
    throw std::runtime_error(path + ": voxels must be cubes (spacing " + std::to_string(sp[0]) + " " +
                             std::to_string(sp[1]) + " " + std::to_string(sp[2]) + ")");
  ImageRead out;
  out.dx = sp[0];
  out.origin = {org[0], org[1], org[2]};
  out.cell_fields = from_vtk(img->GetCellData());
  if (out.cell_fields.empty()) {
    // Point data: each point is a voxel centre.
    out.n = {dims[0], dims[1], dims[2]};
    out.origin = {org[0] - 0.5 * sp[0], org[1] - 0.5 * sp[1], org[2] - 0.5 * sp[2]};
    out.cell_fields = from_vtk(img->GetPointData());
  } else {
    out.n = {std::max(dims[0] - 1, 1), std::max(dims[1] - 1, 1), std::max(dims[2] - 1, 1)};
  }
  return out;
}

PolyRead read_vtp(const std::string& path) {
  require_readable(path);
  vtkNew<vtkXMLPolyDataReader> r;
  if (!r->CanReadFile(path.c_str())) throw std::runtime_error(path + ": not a VTK XML poly data (.vtp) file");
  r->SetFileName(path.c_str());
  r->Update();
  vtkPolyData* poly = r->GetOutput();
  PolyRead out;
  const vtkIdType np = poly->GetNumberOfPoints();
  out.xyz.resize(static_cast<std::size_t>(np) * 3);
  for (vtkIdType i = 0; i < np; ++i) poly->GetPoint(i, &out.xyz[3 * static_cast<std::size_t>(i)]);
  out.point_fields = from_vtk(poly->GetPointData());
  return out;
}

void write_text_atomic(const std::string& path, const std::string& text) {
  const std::string tmp = temp_name(path);
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error("cannot write " + tmp + ": " + std::strerror(errno));
    f << text;
    if (!f.flush()) {
      const std::string why = std::strerror(errno);
      f.close();
      fs::remove(tmp);
      throw std::runtime_error("cannot write " + tmp + ": " + why);
    }
  }
  finish_atomic(tmp, path);
}

// The .pvd format is a short XML list of (timestep, file); VTK 9.1 offers no writer for a growing
// time series, so it is written here.
PvdSeries::PvdSeries(std::string pvd_path) : path_(std::move(pvd_path)) {}

void PvdSeries::add(double time, const std::string& file, int part) {
  const fs::path base = fs::absolute(path_).parent_path();
  std::string rel = fs::absolute(file).lexically_relative(base).string();
  if (rel.empty()) rel = file;
  entries_.push_back({time, part, rel});
  write();
}

std::vector<std::pair<double, std::string>> PvdSeries::entries() const {
  std::vector<std::pair<double, std::string>> out;
  for (const auto& e : entries_) out.emplace_back(e.time, e.file);
  return out;
}

std::vector<int> PvdSeries::parts() const {
  std::vector<int> out;
  for (const auto& e : entries_) out.push_back(e.part);
  return out;
}

void PvdSeries::restore(const std::vector<std::pair<double, std::string>>& entries, const std::vector<int>& parts) {
  if (!parts.empty() && parts.size() != entries.size())
    throw std::runtime_error(path_ + ": " + std::to_string(parts.size()) + " parts for " + std::to_string(entries.size()) +
                             " series entries");
  entries_.clear();
  for (std::size_t k = 0; k < entries.size(); ++k)
    entries_.push_back({entries[k].first, parts.empty() ? 0 : parts[k], entries[k].second});
  write();
}

void PvdSeries::write() const {
  std::ostringstream s;
  s.precision(12);
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n  <Collection>\n";
  for (const auto& e : entries_)
    s << "    <DataSet timestep=\"" << e.time << "\" part=\"" << e.part << "\" file=\"" << e.file << "\"/>\n";
  s << "  </Collection>\n</VTKFile>\n";
  write_text_atomic(path_, s.str());
}

}  // namespace proppant::io
