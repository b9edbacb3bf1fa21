#pragma once
// Particle accounting (docs/physics.md section 3.8): injected = inside + removed per outlet, always.
// Counts are in DEM particles (parcels when coarse-grained) and in real grains (x cg^3).
#include <cstdint>
#include <string>
#include <vector>

#include "dem/system.hpp"

namespace proppant::monitors {

struct ParticleCounts {
  std::uint64_t injected = 0, inside = 0;
  std::vector<std::uint64_t> removed;  // per DEM outlet region
  std::uint64_t removed_total() const;
  bool exact() const { return injected == inside + removed_total(); }
};

ParticleCounts particle_counts(const dem::DemSystem& dem);

}  // namespace proppant::monitors
