#pragma once
// VTK XML output (and input for checks) through VTK's own writers: fluid fields as image data
// (.vti, cell data), particles as poly data (.vtp, point data), and a .pvd collection so ParaView
// opens a whole time series. Every file is written under a temporary name and renamed, so a
// killed run never leaves a truncated file under the final name.
#include <array>
#include <string>
#include <utility>
#include <vector>

namespace proppant::io {

struct Field {
  std::string name;
  int components = 1;
  std::vector<double> values;  // components interleaved, x-fastest cell order for images
};

// Cell data on an n[0] x n[1] x n[2] grid of cubes of edge dx whose low corner is at origin.
void write_vti(const std::string& path, std::array<int, 3> n, double dx,
               std::array<double, 3> origin, const std::vector<Field>& cell_fields);

// Points (xyz interleaved) with point data, one vertex cell per point.
void write_vtp(const std::string& path, const std::vector<double>& xyz,
               const std::vector<Field>& point_fields);

struct ImageRead {
  std::array<int, 3> n{0, 0, 0};  // cells
  double dx = 0;
  std::array<double, 3> origin{0, 0, 0};
  std::vector<Field> cell_fields;
};
// Reads cell data (and, if the file has none, point data treated as voxels) of a .vti file.
// Throws std::runtime_error naming the file when it cannot be read.
ImageRead read_vti(const std::string& path);
// Whether read_vti first reads the file in a child process, so that a crash of VTK's reader
// becomes an error message (on by default). The fuzz target and the corpus replay turn it off:
// in-process, any input the checks before VTK let through and VTK crashes on is a finding.
void set_vti_child_probe(bool on);
bool vti_child_probe();

struct PolyRead {
  std::vector<double> xyz;
  std::vector<Field> point_fields;
};
PolyRead read_vtp(const std::string& path);

// A .pvd collection: each add() appends (time, file) and rewrites the .pvd atomically.
// Files are referenced relative to the .pvd's directory.
class PvdSeries {
 public:
  explicit PvdSeries(std::string pvd_path);
  // part: index of the dataset within one time step (a coupled run writes the fluid .vti as
  // part 0 and the particle .vtp as part 1; ParaView opens them as one multiblock series).
  void add(double time, const std::string& file, int part = 0);
  const std::string& path() const { return path_; }
  // For checkpoints: the entries so far (file relative to the .pvd) and their parts, and a
  // series restored from them (rewrites the .pvd so it lists exactly these). Without parts every
  // entry is part 0 (a fluid-only run).
  std::vector<std::pair<double, std::string>> entries() const;
  std::vector<int> parts() const;
  void restore(const std::vector<std::pair<double, std::string>>& entries, const std::vector<int>& parts = {});

 private:
  void write() const;
  std::string path_;
  struct Entry { double time; int part; std::string file; };
  std::vector<Entry> entries_;
};

// Write a text file atomically (temporary name, then rename).
void write_text_atomic(const std::string& path, const std::string& text);

}  // namespace proppant::io
