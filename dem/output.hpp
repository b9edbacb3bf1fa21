#pragma once
// Particle output as plain arrays (dem/ writes no files): the coupling passes them to its VTK
// writer (.vtp + .pvd). Removed particles waiting for compaction are skipped.
#include <cstdint>
#include <vector>

namespace proppant::dem {

class DemSystem;

struct ParticleArrays {
  std::vector<double> xyz;       // 3 per particle, interleaved
  std::vector<double> radius;
  std::vector<double> velocity;  // 3 per particle
  std::vector<double> omega;     // 3 per particle
  std::vector<double> id, material, zone;  // as doubles: ready for VTK point data
  std::size_t size() const { return radius.size(); }
};

void fill_particle_arrays(const DemSystem& system, ParticleArrays& out);

}  // namespace proppant::dem
