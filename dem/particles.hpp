#pragma once
// Particle storage as structure of arrays (one array per property, as in waLBerla mesa_pd):
// the kernels stream through the few arrays they need. Everything SI.
//
// Removal parks a particle (far away, fixed, zero velocity) so that indices stay valid until the
// next neighbour-list rebuild, which drops it (DemSystem); insertion appends and forces a rebuild.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace proppant::dem {

struct ParticleData {
  std::vector<Vec3> pos, vel, omega, force, torque;
  // Half-kick increments of the current step: vel + dvel predicts the velocity at the end of
  // the step for the velocity-dependent contact forces (see integrator.hpp).
  std::vector<Vec3> dvel, domega;
  std::vector<double> radius, mass, inv_mass, inv_inertia, insert_time;
  std::vector<std::uint32_t> id;
  std::vector<std::uint16_t> material;
  std::vector<std::uint8_t> zone;     // set by the coupling's monitors (sand bed, rolling, slurry)
  std::vector<std::uint8_t> parked;   // removed, waiting for compaction at the next rebuild

  std::size_t size() const { return pos.size(); }
  // Appends a particle; fixed particles (e.g. a roughness layer) have inv_mass = inv_inertia = 0.
  std::size_t add(const Vec3& x, const Vec3& v, double r, double density, int mat,
                  std::uint32_t pid, double time, bool fixed = false);
  // Reorders every array: new index k holds old particle order[k].
  void permute(const std::vector<std::uint32_t>& order);
  // The same through a reusable buffer (no allocation once the sizes are reached).
  void permute(const std::vector<std::uint32_t>& order, std::vector<unsigned char>& scratch);
  void park(std::size_t i);
  std::size_t bytes() const;  // heap bytes held (capacities)
};

}  // namespace proppant::dem
