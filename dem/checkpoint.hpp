#pragma once
// Save and restore the complete dynamic state of a DemSystem (docs/robustness.md): particles,
// contact histories, neighbour lists and the positions they were built at, the work split into
// chunks, external and drag fields, pending insertions, every inserter's random generator and
// schedule, counters and time. A system restored into and run on gives the same trajectories,
// bit for bit, as the one saved would have (same thread count).
//
// The configuration is not saved: restore into a system built from the same case (materials,
// walls, DemConfig, inlets and outlets in the same order), as the coupled driver does on
// `proppant run --restart`; sizes that do not match are refused. The bytes are one section of the
// coupling's checkpoint file (coupling/checkpoint/), which checks their integrity.
#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

#include "dem/system.hpp"

namespace proppant::dem {

std::vector<std::uint8_t> save_state(const DemSystem& system);
// Throws std::runtime_error (naming what does not match) for bytes of another configuration.
void restore_state(DemSystem& system, std::span<const std::uint8_t> bytes);

}  // namespace proppant::dem
