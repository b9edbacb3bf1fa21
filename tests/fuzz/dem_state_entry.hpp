#pragma once
// Entry of the libFuzzer target fuzz_dem_state and of its corpus replay (tests/dem/test_checkpoint.cpp):
// dem::restore_state (dem/checkpoint.hpp) on a damaged DEM record. The
// checkpoint file's checksums stop accidental damage before this reader; this target checks that
// a record which is well-formed but not of a consistent system is refused (std::runtime_error)
// rather than crashing the step after it. The input edits a valid record: each 3 bytes are a
// little-endian 16-bit position (modulo the record's length) and a byte XOR-ed in there; an input
// whose length is not a multiple of 3 also drops the record's last (first input byte mod 64)
// bytes. A record that is accepted is run for 20 steps (which may stop with a runtime_error).
#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "dem/checkpoint.hpp"
#include "dem/insertion.hpp"
#include "dem/size_distribution.hpp"
#include "dem/system.hpp"

namespace proppant::fuzz::dem_detail {

using namespace proppant::dem;

inline DemSystem channel() {
  DemConfig cfg;
  cfg.dt = 2e-6;
  cfg.threads = 1;
  WallSet walls;
  walls.add_box_container({0, 0, 0}, {0.02, 0.004, 0.01});
  DemSystem sys(MaterialTable({thesis_sand()}, thesis_wall()), walls, cfg);
  InsertionPatch in;
  in.axis = 0;
  in.position = 0;
  in.side = +1;
  in.lo = {0, 0, 0.002};
  in.hi = {0, 0.004, 0.01};
  in.velocity = {1.0, 0, 0};
  in.rate = 2e5;
  in.sizes = parse_size_distribution("30/70").value.value();
  in.seed = 7;
  sys.add_inlet(in);
  OutletRegion out;
  out.lo = {0.008, -1, -1};
  out.hi = {1, 1, 1};
  sys.add_outlet(out);
  return sys;
}

inline const std::vector<std::uint8_t>& valid_record() {
  static const std::vector<std::uint8_t> bytes = [] {
    DemSystem s = channel();
    s.run(400);  // particles in contact with each other and the walls, insertions pending
    return save_state(s);
  }();
  return bytes;
}

}  // namespace proppant::fuzz::dem_detail

namespace proppant::fuzz {

// Returns normally when the edited record is refused (std::runtime_error) or accepted and run.
inline void dem_state(const std::uint8_t* data, std::size_t size) {
  using namespace dem_detail;
  std::vector<std::uint8_t> b = valid_record();
  for (std::size_t k = 0; k + 3 <= size; k += 3) {
    const std::size_t at = (data[k] | (data[k + 1] << 8)) % b.size();
    b[at] ^= data[k + 2];
  }
  if (size % 3) b.resize(b.size() - std::min<std::size_t>(b.size(), data[0] % 64));
  DemSystem s = channel();
  try {
    restore_state(s, b);
  } catch (const std::runtime_error&) {
    return;
  }
  // Finite but absurd values (a velocity of 1e300) are the physics' business: the DEM may stop
  // them with a runtime_error (blown-up particles at a rebuild), never hang or crash.
  try {
    s.run(20);
  } catch (const std::runtime_error&) {
  }
}

}  // namespace proppant::fuzz
