#include "coupling/monitors/counts.hpp"

#include <numeric>

namespace proppant::monitors {

std::uint64_t ParticleCounts::removed_total() const {
  return std::accumulate(removed.begin(), removed.end(), std::uint64_t(0));
}

ParticleCounts particle_counts(const dem::DemSystem& dem) {
  ParticleCounts c;
  c.injected = dem.counters().created;
  c.inside = dem.inside();
  c.removed = dem.counters().removed;
  return c;
}

}  // namespace proppant::monitors
