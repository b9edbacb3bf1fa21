#include "dem/walls.hpp"

#include <algorithm>
#include <cmath>

namespace proppant::dem {

namespace {
// Half-open claim on one axis: open side +1 claims c >= p, open side -1 claims c < p
// (the complement of a neighbouring rectangle's [lo, hi)).
bool claims(int open, double c, double p) { return open > 0 ? c >= p : c < p; }
}  // namespace

bool wall_hit(const WallPrimitive& w, const Vec3& c, double r, WallHit& hit) {
  switch (w.kind) {
    case WallKind::plane: {
      const double d = dot(c - w.point, w.normal);
      if (d >= r || d <= -r) return false;
      hit.n = -w.normal;
      hit.distance = d;
      hit.overlap = r - d;
      return true;
    }
    case WallKind::rect: {
      const int a = w.axis, u = (a + 1) % 3, v = (a + 2) % 3;
      const double d = (c[a] - w.point[a]) * w.side[a];
      if (d >= r || d <= -r) return false;
      if (c[u] < w.lo[u] || c[u] >= w.hi[u] || c[v] < w.lo[v] || c[v] >= w.hi[v]) return false;
      hit.n = Vec3{};
      hit.n[a] = -w.side[a];
      hit.distance = d;
      hit.overlap = r - d;
      return true;
    }
    case WallKind::edge: {
      const int a = w.axis, u = (a + 1) % 3, v = (a + 2) % 3;
      if (c[a] < w.lo[a] || c[a] >= w.hi[a]) return false;
      if (!claims(w.side[u], c[u], w.point[u]) || !claims(w.side[v], c[v], w.point[v])) return false;
      const double du = c[u] - w.point[u], dv = c[v] - w.point[v];
      const double d2 = du * du + dv * dv;
      if (d2 >= r * r || d2 == 0) return false;
      const double d = std::sqrt(d2);
      hit.n = Vec3{};
      hit.n[u] = -du / d;
      hit.n[v] = -dv / d;
      hit.distance = d;
      hit.overlap = r - d;
      return true;
    }
    case WallKind::corner: {
      for (int a = 0; a < 3; ++a)
        if (!claims(w.side[a], c[a], w.point[a])) return false;
      const Vec3 dvec = c - w.point;
      const double d2 = norm2(dvec);
      if (d2 >= r * r || d2 == 0) return false;
      const double d = std::sqrt(d2);
      hit.n = (-1.0 / d) * dvec;
      hit.distance = d;
      hit.overlap = r - d;
      return true;
    }
    case WallKind::box: {
      Vec3 q;
      for (int a = 0; a < 3; ++a) q[a] = std::clamp(c[a], w.lo[a], w.hi[a]);
      const Vec3 dvec = c - q;
      const double d2 = norm2(dvec);
      if (d2 >= r * r) return false;
      if (d2 > 0) {
        const double d = std::sqrt(d2);
        hit.n = (-1.0 / d) * dvec;
        hit.distance = d;
        hit.overlap = r - d;
        return true;
      }
      // Centre inside the box: push out through the nearest face.
      int best = 0;
      double depth = 1e300;
      int sgn = 1;
      for (int a = 0; a < 3; ++a) {
        if (c[a] - w.lo[a] < depth) { depth = c[a] - w.lo[a]; best = a; sgn = -1; }
        if (w.hi[a] - c[a] < depth) { depth = w.hi[a] - c[a]; best = a; sgn = 1; }
      }
      hit.n = Vec3{};
      hit.n[best] = -sgn;
      hit.distance = -depth;
      hit.overlap = r + depth;
      return true;
    }
  }
  return false;
}

double wall_reach_distance(const WallPrimitive& w, const Vec3& c) {
  switch (w.kind) {
    case WallKind::plane: return std::abs(dot(c - w.point, w.normal));
    case WallKind::rect: {
      const int a = w.axis;
      double d2 = (c[a] - w.point[a]) * (c[a] - w.point[a]);
      for (int b = 1; b <= 2; ++b) {
        const int u = (a + b) % 3;
        const double e = std::max({w.lo[u] - c[u], 0.0, c[u] - w.hi[u]});
        d2 += e * e;
      }
      return std::sqrt(d2);
    }
    case WallKind::edge: {
      const int a = w.axis, u = (a + 1) % 3, v = (a + 2) % 3;
      const double e = std::max({w.lo[a] - c[a], 0.0, c[a] - w.hi[a]});
      const double du = c[u] - w.point[u], dv = c[v] - w.point[v];
      return std::sqrt(e * e + du * du + dv * dv);
    }
    case WallKind::corner: return norm(c - w.point);
    case WallKind::box: {
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        const double e = std::max({w.lo[a] - c[a], 0.0, c[a] - w.hi[a]});
        d2 += e * e;
      }
      return std::sqrt(d2);
    }
  }
  return 0;
}

int WallSet::add_plane(const Vec3& point, const Vec3& normal, int surface) {
  WallPrimitive w;
  w.kind = WallKind::plane;
  w.surface = surface_or_new(surface);
  w.point = point;
  w.normal = (1.0 / norm(normal)) * normal;
  prims_.push_back(w);
  return static_cast<int>(prims_.size()) - 1;
}

int WallSet::add_rect(int axis, double pos, int side, const Vec3& lo, const Vec3& hi, int surface) {
  WallPrimitive w;
  w.kind = WallKind::rect;
  w.surface = surface_or_new(surface);
  w.axis = axis;
  w.point[axis] = pos;
  w.side[axis] = side;
  w.lo = lo;
  w.hi = hi;
  w.lo[axis] = w.hi[axis] = pos;
  prims_.push_back(w);
  return static_cast<int>(prims_.size()) - 1;
}

int WallSet::add_edge(int axis, double lo, double hi, const Vec3& point, std::array<int, 3> open,
                      int surface) {
  WallPrimitive w;
  w.kind = WallKind::edge;
  w.surface = surface_or_new(surface);
  w.axis = axis;
  w.point = point;
  w.side = open;
  w.lo = w.hi = point;
  w.lo[axis] = lo;
  w.hi[axis] = hi;
  prims_.push_back(w);
  return static_cast<int>(prims_.size()) - 1;
}

int WallSet::add_corner(const Vec3& point, std::array<int, 3> open, int surface) {
  WallPrimitive w;
  w.kind = WallKind::corner;
  w.surface = surface_or_new(surface);
  w.point = w.lo = w.hi = point;
  w.side = open;
  prims_.push_back(w);
  return static_cast<int>(prims_.size()) - 1;
}

int WallSet::add_box(const Vec3& lo, const Vec3& hi, int surface) {
  WallPrimitive w;
  w.kind = WallKind::box;
  w.surface = surface_or_new(surface);
  w.lo = lo;
  w.hi = hi;
  prims_.push_back(w);
  return static_cast<int>(prims_.size()) - 1;
}

void WallSet::add_box_container(const Vec3& lo, const Vec3& hi) {
  // Faces are made a little larger than the box so that the half-open extent never cuts a
  // sphere touching two faces at once in a corner.
  for (int a = 0; a < 3; ++a) {
    Vec3 l = lo, h = hi;
    for (int b = 0; b < 3; ++b) {
      const double pad = hi[b] - lo[b];
      l[b] -= pad;
      h[b] += pad;
    }
    add_rect(a, lo[a], +1, l, h);
    add_rect(a, hi[a], -1, l, h);
  }
}

}  // namespace proppant::dem
