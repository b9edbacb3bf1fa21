#pragma once
// Cross-check of a lattice run against another flow field on the same geometry (an OpenFOAM
// result exported with foamToVTK, or another proppant run), docs/fv-crosscheck.md: both fields
// are sampled through VTK's vtkProbeFilter at the lattice's cell centres and along named lines,
// and reduced to the same quantities with the same definitions on both sides.
#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "lbm/labels.hpp"

namespace proppant::io {

// Wrong or mismatched input (missing arrays, different geometry, unknown file type).
struct CompareError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A velocity (m/s) and pressure (Pa) field that can be sampled at arbitrary points.
class FlowField {
 public:
  struct Options {
    std::string velocity = "";   // array names; "" = auto: "velocity"/"pressure" (proppant), "U"/"p" (OpenFOAM)
    std::string pressure = "";
    std::string data = "auto";   // "point", "cell" or "auto" (point data if present: linear within a cell)
    std::string pressure_kind = "auto";  // "kinematic" (p/rho, OpenFOAM's incompressible p), "dynamic" (Pa), "auto"
    std::optional<double> density;       // kg/m^3; needed for kinematic pressure
    // Reflections (axis 0/1/2, plane position in m) applied in order, the original kept: a
    // result computed on a half or quarter with symmetry planes (export-foam --symmetry).
    std::vector<std::pair<int, double>> mirror;
  };
  // .vti/.vtu/.vtm/.vtp (XML), legacy .vtk, a proppant run directory (last entry of fluid.pvd),
  // or a foamToVTK output directory (latest time). Image data is sampled as the lattice sees
  // it: values at cell centres, linear in between.
  static FlowField read(const std::string& path, const Options& opt);
  ~FlowField();
  FlowField(FlowField&&) noexcept;
  FlowField& operator=(FlowField&&) noexcept;

  struct Samples {
    std::vector<double> velocity;       // 3 per point
    std::vector<double> pressure;       // Pa
    std::vector<unsigned char> valid;   // 0: outside the field's mesh
  };
  Samples probe(const std::vector<double>& xyz) const;
  std::array<double, 6> bounds() const;  // xmin xmax ymin ymax zmin zmax of the mesh (image: its cells)
  const std::string& file() const;       // the file actually read
  bool is_image() const;                 // image data (a lattice run): its bounds include the halo layer
  std::string description() const;       // arrays used, data kind, pressure scaling

 private:
  FlowField();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The last entry of a proppant run's fluid.pvd (throws naming the directory if there is none).
std::string last_fluid_file(const std::string& run_dir);

struct CompareOptions {
  std::vector<double> stations;  // m from the inlet plane along the primary centreline; empty = 1/4, 1/2, 3/4 of the straight run
  std::vector<std::string> inlet_names, outlet_names;  // for the report; default inlet0, outlet0...
};

struct Line {
  std::string name;                   // "centreline", "aperture_s0.1"
  std::vector<std::array<double, 3>> x;
  std::vector<double> s;              // m, coordinate along the line (centreline: from the inlet plane; profile: from the wall)
  std::vector<double> u_a, u_b;       // velocity component along the primary flow, m/s
  std::vector<double> p_a, p_b;       // Pa
};

struct Quantity {
  std::string name, unit;
  double a = 0, b = 0;  // a: the lattice run (NaN if none), b: the reference
};

struct CompareReport {
  bool has_a = false;
  std::vector<Quantity> quantities;
  std::vector<Line> lines;
  long long fluid_cells = 0, compared_cells = 0;
  double l2_rel = 0, max_diff = 0;           // velocity over the fluid, relative to the reference's norm; m/s
  std::array<double, 3> max_diff_at{0, 0, 0};
  double straight_run = 0;                   // m, length of the primary before its cross-section changes
};

// Samples a (may be null: reference alone) and b at the fluid cell centres of `grid` and along
// the primary centreline (through the centre of inlet 0, along its inward normal) and aperture
// profiles at the stations. Checks that b's mesh covers the lattice's fluid and nothing much
// more (a length-unit mismatch is reported as such).
CompareReport compare_fields(const lbm::LabelGrid& grid, const FlowField* a, const FlowField& b, const CompareOptions& opt);

// Table (stdout), CSVs summary.csv and lines.csv in out_dir.
std::string format_report(const CompareReport& r, const std::string& name_a, const std::string& name_b);
void write_report_csv(const CompareReport& r, const std::string& out_dir);

}  // namespace proppant::io
