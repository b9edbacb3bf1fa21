#include "coupling/monitors/zones.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace proppant::monitors {

namespace {
double speed_of(const dem::Vec3& v) { return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z); }

// Highest bed top among the column of x and its eight neighbours.
double local_top(const Segment& s, const std::vector<double>& top, const dem::Vec3& x) {
  const int c = s.column(x), is = c % s.ns, iw = c / s.ns;
  double h = 0;
  for (int b = std::max(0, iw - 1); b <= std::min(s.nw - 1, iw + 1); ++b)
    for (int a = std::max(0, is - 1); a <= std::min(s.ns - 1, is + 1); ++a) h = std::max(h, top[a + s.ns * b]);
  return h;
}
}  // namespace

ZoneCounts classify_zones(const std::vector<Segment>& segs, std::span<const dem::Vec3> pos,
                          std::span<const dem::Vec3> vel, std::span<const double> radius,
                          std::span<const std::uint8_t> parked, const ZoneCriteria& c,
                          std::span<std::uint8_t> zone, BedTops& tops) {
  const std::size_t n = pos.size();
  tops.top.assign(segs.size(), {});
  for (std::size_t k = 0; k < segs.size(); ++k) tops.top[k].assign(std::size_t(segs[k].ns) * segs[k].nw, 0.0);
  std::vector<int> seg(n, -1);
  std::vector<std::uint32_t> slow;
  for (std::size_t i = 0; i < n; ++i) {
    zone[i] = kSuspended;
    if (parked[i]) continue;
    seg[i] = segment_of(segs, pos[i]);
    if (seg[i] >= 0 && speed_of(vel[i]) < c.v_rest) slow.push_back(std::uint32_t(i));
  }
  // Bed, from the bottom up: a slow grain joins the bed if it rests on the floor or on bed
  // grains already found beneath it.
  std::sort(slow.begin(), slow.end(), [&](std::uint32_t a, std::uint32_t b) {
    return pos[a].z - radius[a] < pos[b].z - radius[b] || (pos[a].z - radius[a] == pos[b].z - radius[b] && a < b);
  });
  for (std::uint32_t i : slow) {
    const Segment& s = segs[seg[i]];
    auto& top = tops.top[seg[i]];
    const double bottom = pos[i].z - radius[i] - s.lo[2];
    if (bottom <= local_top(s, top, pos[i]) + c.contact_gap * radius[i]) {
      zone[i] = kBed;
      double& t = top[s.column(pos[i])];
      t = std::max(t, pos[i].z + radius[i] - s.lo[2]);
    }
  }
  tops.deposit = tops.top;
  ZoneCounts z;
  for (std::size_t i = 0; i < n; ++i) {
    if (parked[i]) continue;
    if (zone[i] == kBed) { ++z.bed; continue; }
    if (seg[i] >= 0) {
      const Segment& s = segs[seg[i]];
      const double bottom = pos[i].z - radius[i] - s.lo[2];
      if (bottom <= local_top(s, tops.top[seg[i]], pos[i]) + c.rolling_band * 2 * radius[i]) {
        zone[i] = kRolling;
        ++z.rolling;
        double& t = tops.deposit[seg[i]][s.column(pos[i])];
        t = std::max(t, pos[i].z + radius[i] - s.lo[2]);
        continue;
      }
    }
    ++z.suspended;
  }
  return z;
}

}  // namespace proppant::monitors
