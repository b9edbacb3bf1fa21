#pragma once
// Zones per grain (docs/physics.md section 7; criteria in docs/coupled-run.md "Zones"):
//   resting bed  - slower than v_rest AND supported: its bottom is within `contact_gap` radii of
//                  the top of the bed (or the segment floor) in its own or a neighbouring column,
//                  taking grains from the bottom up, so a slow grain in mid-fluid is not bed;
//   rolling      - not bed, and its bottom within `rolling_band` of its own diameter above the
//                  local bed top (the moving layer on the dune surface);
//   suspended    - everything else (carried by the slurry).
// Grains outside every segment count as suspended. The bed tops per column are kept: the dune
// profile is read from them (dune_profile.hpp).
#include <cstdint>
#include <span>
#include <vector>

#include "coupling/monitors/segments.hpp"
#include "dem/vec3.hpp"

namespace proppant::monitors {

enum Zone : std::uint8_t { kBed = 0, kRolling = 1, kSuspended = 2 };

struct ZoneCriteria {
  double v_rest = 0.01;       // m/s; the run uses 3 % of the particle inlet velocity
  double contact_gap = 0.5;   // radii between a bed grain's bottom and the bed top beneath it
  double rolling_band = 1.0;  // diameters above the bed top that still count as rolling
};

struct ZoneCounts {
  std::uint64_t bed = 0, rolling = 0, suspended = 0;
};

struct BedTops {
  // Per segment, per column (Segment::column): height of the bed top above the segment floor, m
  // (0 where there is no bed grain).
  std::vector<std::vector<double>> top;
  // The same with the rolling layer included: the top of the deposit (bed + rolling grains).
  std::vector<std::vector<double>> deposit;
};

// Classifies the grains whose `active` flag is set (parked grains are skipped and keep
// kSuspended); writes zone[i] and returns the counts and the bed tops.
ZoneCounts classify_zones(const std::vector<Segment>& segs, std::span<const dem::Vec3> pos,
                          std::span<const dem::Vec3> vel, std::span<const double> radius,
                          std::span<const std::uint8_t> parked, const ZoneCriteria& c,
                          std::span<std::uint8_t> zone, BedTops& tops);

}  // namespace proppant::monitors
