#pragma once
// A run's own counters besides the solver's arrays (docs/robustness.md "What a checkpoint
// holds"): the step, the inlet ramp state, the outputs written and the .pvd series' entries, the
// monitor table's length. Saved by the fluid-only and the coupled run alike.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "coupling/checkpoint/checkpoint_file.hpp"

namespace proppant::checkpoint {

struct RunCounters {
  std::int64_t step = 0;
  double boundary_time = -1;  // simulated time of the last apply_boundaries (the inlet ramp state)
  int outputs = 0;            // fluid_NNNNNN.vti files written
  std::vector<std::pair<double, std::string>> pvd;  // the .pvd series' entries
  std::vector<int> pvd_parts;       // their parts (empty: all part 0, a fluid-only run)
  std::uint64_t monitor_bytes = 0;  // length of monitors.csv after the last row
};
void save_counters(Writer& w, const RunCounters& c);
// Throws CheckpointError on a missing or malformed section (a step or output count below zero,
// a .pvd entry without its tab, parts that do not match the entries).
RunCounters restore_counters(const Reader& r);

}  // namespace proppant::checkpoint
