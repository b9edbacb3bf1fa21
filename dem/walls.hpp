#pragma once
// Wall primitives (static, SI) and their contact geometry with a sphere (docs/physics.md section 3:
// walls use the particle law with the wall material and R* = R_i).
//
// Primitives: infinite plane; axis-aligned rectangle (one-sided face); axis-aligned edge
// (a convex line where two faces meet) and corner (a convex vertex); solid axis-aligned box.
// Rectangles, edges and corners tile a voxelized surface without double contacts: a rectangle
// claims a sphere whose centre projects into its half-open extent [lo, hi); an edge or corner
// claims the centre only outside the faces that meet there, with the complementary half-open
// rule, so every centre position is claimed by exactly one primitive of a flat region and the
// contact distance is the same formula on both sides of a shared rectangle border.
// Primitives of one flat wall share a surface id; the tangential history is kept per surface so
// that it carries over when a sliding sphere passes from one rectangle to the next.
#include <array>
#include <vector>

#include "dem/vec3.hpp"

namespace proppant::dem {

enum class WallKind : int { plane, rect, edge, corner, box };

struct WallPrimitive {
  WallKind kind = WallKind::plane;
  int surface = 0;
  int axis = 0;          // rect: normal axis; edge: direction of the line
  Vec3 point;            // plane: a point; rect: point[axis] = plane position; edge/corner: a point on it
  Vec3 normal;           // plane: unit normal pointing into the open (particle) side
  std::array<int, 3> side{0, 0, 0};  // rect: side[axis] = +1/-1 open side; edge/corner: open side per axis
  Vec3 lo, hi;           // rect: extent in the in-plane axes; edge: [lo, hi) along axis; box: bounds
};

// Geometry of one sphere-wall contact. n points from the sphere centre to the wall.
struct WallHit {
  Vec3 n;
  double overlap = 0;
  double distance = 0;   // centre to contact point
};

// True if primitive w claims the sphere (centre c, radius r) and it overlaps.
bool wall_hit(const WallPrimitive& w, const Vec3& c, double r, WallHit& hit);
// Distance from c to the region where w can make contact (a lower bound), for candidate lists.
double wall_reach_distance(const WallPrimitive& w, const Vec3& c);

class WallSet {
 public:
  int new_surface() { return surfaces_++; }
  // Each add_* returns the primitive index; surface < 0 opens a new surface.
  int add_plane(const Vec3& point, const Vec3& normal, int surface = -1);
  // Face at coordinate `pos` along `axis`, open towards `side` (+1/-1), covering
  // [lo, hi) in the other two axes (lo/hi components along `axis` are ignored).
  int add_rect(int axis, double pos, int side, const Vec3& lo, const Vec3& hi, int surface = -1);
  // Convex edge along `axis`, covering [lo, hi) along it, through `point`, open side per axis.
  int add_edge(int axis, double lo, double hi, const Vec3& point, std::array<int, 3> open,
               int surface = -1);
  int add_corner(const Vec3& point, std::array<int, 3> open, int surface = -1);
  int add_box(const Vec3& lo, const Vec3& hi, int surface = -1);
  // The six inner faces of a closed box container (e.g. a slot), each its own surface.
  void add_box_container(const Vec3& lo, const Vec3& hi);

  const std::vector<WallPrimitive>& primitives() const { return prims_; }
  int surface_count() const { return surfaces_; }
  std::size_t size() const { return prims_.size(); }

 private:
  int surface_or_new(int s) { return s < 0 ? new_surface() : s; }
  std::vector<WallPrimitive> prims_;
  int surfaces_ = 0;
};

}  // namespace proppant::dem
