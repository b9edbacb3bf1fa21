#pragma once
// Fracture segments for the monitors (docs/coupled-run.md "Segments"): each fluid box of the
// case is one segment (the T's primary and secondary fracture); a scene read from a voxel file
// is one segment spanning the fluid's bounding box. A segment's coordinate s runs along its
// longer horizontal axis from its low end, its aperture axis is the shorter horizontal one, z
// is up. Columns are s x aperture bins of one voxel; the dune profile and the zone criteria are
// evaluated on them.
#include <array>
#include <string>
#include <vector>

#include "coupling/geometry.hpp"
#include "dem/vec3.hpp"
#include "lbm/labels.hpp"

namespace proppant::monitors {

struct Segment {
  std::string name;
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};  // m
  int s_axis = 0, w_axis = 1;  // along the segment, across its aperture (both horizontal)
  double bin = 0;              // column width, m
  int ns = 0, nw = 0;          // columns along s and across the aperture

  bool contains(const dem::Vec3& x) const {
    return x.x >= lo[0] && x.x < hi[0] && x.y >= lo[1] && x.y < hi[1] && x.z >= lo[2] && x.z < hi[2];
  }
  double length() const { return hi[s_axis] - lo[s_axis]; }
  // Column of a point inside the segment (clamped), index = is + ns * iw.
  int column(const dem::Vec3& x) const;
  double s_of_bin(int is) const { return (is + 0.5) * bin; }
};

Segment make_segment(const std::string& name, const std::array<double, 3>& lo,
                     const std::array<double, 3>& hi, double bin);
std::vector<Segment> segments_from_boxes(const std::vector<geom::Box>& boxes, double bin);
// One segment over the bounding box of the fluid voxels.
Segment segment_from_grid(const lbm::LabelGrid& grid, const std::string& name);
// Index of the first segment containing x, or -1.
int segment_of(const std::vector<Segment>& segs, const dem::Vec3& x);

}  // namespace proppant::monitors
