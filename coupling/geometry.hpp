#pragma once
// Voxel fracture networks (docs/physics.md section 5): the label grid built from a union of fluid
// boxes carved out of solid, with named inlet/outlet patches on box faces; or read from a voxel
// file (.vti with an integer label array, or raw bytes). The grid gets one layer of non-fluid
// voxels around the fluid's bounding box, so every fluid cell has all its neighbours and the
// patches are the voxels just outside a box face.
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "lbm/labels.hpp"

namespace proppant::geom {

struct Box {
  std::string name;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  // m
};

struct Patch {
  std::string name;
  std::string box;  // name of the box whose face carries the patch
  int axis = 0;     // 0 x, 1 y, 2 z
  int side = -1;    // -1 low face, +1 high face
  bool inlet = true;
};

// What a geometry routine rejects; `what` names the item ("box 2", "outlet 'east'"), `item`
// says which list ("box", "inlet", "outlet", "file") and `index` its position there, so the
// case loader can point at the line of the offending entry.
struct GeometryError : std::runtime_error {
  std::string item;
  int index;
  GeometryError(std::string it, int idx, const std::string& msg)
      : std::runtime_error(msg), item(std::move(it)), index(idx) {}
};

// "x-", "y+", ... -> axis, side; false if malformed.
bool parse_face(const std::string& face, int& axis, int& side);
std::string face_name(int axis, int side);

// Largest grid build_label_grid and the voxel readers accept (default 2e9 voxels, the 32-bit
// cell addresses of lbm/fluid_graph.hpp); a test or fuzz harness may lower it to bound memory.
std::size_t voxel_limit();
void set_voxel_limit(std::size_t voxels);

// Inlet k / outlet k are numbered in the order their patches appear in `patches`.
lbm::LabelGrid build_label_grid(const std::vector<Box>& boxes, const std::vector<Patch>& patches,
                                double dx);

// Thesis geometries (docs/physics.md section 5). Primary slot: x in [0, L] (flow), y in [0, e]
// (aperture), z in [0, H] (up). T: secondary slot x in [L, L + e], y in [-W, e + W], same H; the
// primary's x = 0 face is the inlet, the two wing ends (y faces of the secondary) are outlets
// 0 (y-) and 1 (y+). Bypass: inlet at the y- wing end, outlets at the y+ wing end (0) and the
// primary's x = 0 face (1).
std::vector<Box> t_boxes(double L, double H, double e, double W);
lbm::LabelGrid planar_slot(double L, double H, double e, double dx);
lbm::LabelGrid t_fracture(double L, double H, double e, double W, double dx);
lbm::LabelGrid bypass_fracture(double L, double H, double e, double W, double dx);

// Voxel files. Label values must be valid labels (lbm/labels.hpp); dimensions must match.
lbm::LabelGrid read_label_vti(const std::string& path, const std::string& array_name);
lbm::LabelGrid read_label_raw(const std::string& path, std::array<int, 3> n, double dx,
                              std::array<double, 3> origin);
void write_label_vti(const std::string& path, const lbm::LabelGrid& grid);

}  // namespace proppant::geom
