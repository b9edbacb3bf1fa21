#pragma once
// Dune profile of a segment (docs/coupled-run.md "Dune profile"): h(s) = the mean, over the
// aperture columns at position s, of the bed top in each column (the highest top z + r of a
// resting-bed grain whose centre is in the column, measured from the segment floor; 0 in a
// column with no bed). Its maximum and the s where it occurs (the first such bin).
#include <vector>

#include "coupling/monitors/segments.hpp"
#include "coupling/monitors/zones.hpp"

namespace proppant::monitors {

struct DuneProfile {
  std::vector<double> s;  // bin centres, m from the segment's low end
  std::vector<double> h;  // m
  double h_max = 0, s_max = 0;
};

DuneProfile dune_profile(const Segment& seg, const std::vector<double>& column_tops);

}  // namespace proppant::monitors
