#include "coupling/monitors/segments.hpp"

#include <algorithm>
#include <cmath>

namespace proppant::monitors {

int Segment::column(const dem::Vec3& x) const {
  const int is = std::clamp(int(std::floor((x[s_axis] - lo[s_axis]) / bin)), 0, ns - 1);
  const int iw = std::clamp(int(std::floor((x[w_axis] - lo[w_axis]) / bin)), 0, nw - 1);
  return is + ns * iw;
}

Segment make_segment(const std::string& name, const std::array<double, 3>& lo,
                     const std::array<double, 3>& hi, double bin) {
  Segment s;
  s.name = name;
  s.lo = lo;
  s.hi = hi;
  s.bin = bin;
  s.s_axis = (hi[0] - lo[0]) >= (hi[1] - lo[1]) ? 0 : 1;
  s.w_axis = 1 - s.s_axis;
  s.ns = std::max(1, int(std::lround((hi[s.s_axis] - lo[s.s_axis]) / bin)));
  s.nw = std::max(1, int(std::lround((hi[s.w_axis] - lo[s.w_axis]) / bin)));
  return s;
}

std::vector<Segment> segments_from_boxes(const std::vector<geom::Box>& boxes, double bin) {
  std::vector<Segment> out;
  for (const auto& b : boxes) out.push_back(make_segment(b.name, b.lo, b.hi, bin));
  return out;
}

Segment segment_from_grid(const lbm::LabelGrid& g, const std::string& name) {
  std::array<int, 3> lo{g.n[0], g.n[1], g.n[2]}, hi{-1, -1, -1};
  for (int k = 0; k < g.n[2]; ++k)
    for (int j = 0; j < g.n[1]; ++j)
      for (int i = 0; i < g.n[0]; ++i)
        if (g.at(i, j, k) == lbm::kFluid) {
          const int v[3] = {i, j, k};
          for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
        }
  std::array<double, 3> l{}, h{};
  for (int a = 0; a < 3; ++a) {
    l[a] = g.origin[a] + lo[a] * g.dx;
    h[a] = g.origin[a] + (hi[a] + 1) * g.dx;
  }
  return make_segment(name, l, h, g.dx);
}

int segment_of(const std::vector<Segment>& segs, const dem::Vec3& x) {
  for (std::size_t k = 0; k < segs.size(); ++k)
    if (segs[k].contains(x)) return int(k);
  return -1;
}

}  // namespace proppant::monitors
