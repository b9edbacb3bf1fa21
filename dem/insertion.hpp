#pragma once
// Insertion at inlet patches and removal at outlet regions (docs/physics.md section 3).
//
// A patch is an axis-aligned rectangle (SI) with the side the particles enter. Particles are
// inserted in batches every `period` seconds (each batch forces a neighbour-list rebuild, so
// the period trades list rebuilds against streamwise clumping): a batch holds the particles due
// since the last one, at random non-overlapping positions in the slab the inflow would have
// filled in that time (thickness max(v_n period, d_max) behind the patch plane), all fully
// inside the rectangle, moving with the given velocity. Positions that cannot be placed after
// `max_tries` attempts are deferred to the next batch, never dropped. The random stream is a
// seeded 64-bit Mersenne twister turned into doubles bit by bit, so runs are reproducible.
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "dem/size_distribution.hpp"
#include "dem/vec3.hpp"

namespace proppant::dem {

inline constexpr double kLbPerGal = 119.83;  // kg/m^3 per lb/gal (docs/physics.md section 3)

struct InsertionPatch {
  std::string name = "inlet";
  int axis = 0;            // normal axis of the rectangle
  double position = 0;     // coordinate of the plane along `axis`, m
  int side = +1;           // particles enter towards +axis (+1) or -axis (-1)
  Vec3 lo, hi;             // extent in the two other axes (the `axis` components are ignored)
  Vec3 velocity;           // initial velocity, m/s
  double rate = 0;         // PARCELS per second (see parcel_rate)
  SizeDistribution sizes = SizeDistribution::monodisperse(0.65e-3);
  double coarse_grain = 1; // parcel diameter = s * d
  int material = 0;
  double period = 0;       // s between batches; 0: 100 DEM steps
  std::uint64_t seed = 12345;
  int max_tries = 50;
};

// Particle rate (real particles/s) from a proppant loading in lb/gal times a clean-fluid flow
// rate Q (m^3/s): mass rate = loading * 119.83 * Q, divided by the mean particle mass.
double particle_rate_from_loading(double lb_per_gal, double flow_rate, double density,
                                  const SizeDistribution& sizes);
// Coarse graining: a parcel stands for s^3 particles, so the parcel rate is rate / s^3.
inline double parcel_rate(double particle_rate, double s) { return particle_rate / (s * s * s); }

struct OutletRegion {
  std::string name = "outlet";
  Vec3 lo, hi;             // a particle whose centre enters [lo, hi] is removed
  bool contains(const Vec3& x) const {
    return x.x >= lo.x && x.x <= hi.x && x.y >= lo.y && x.y <= hi.y && x.z >= lo.z && x.z <= hi.z;
  }
};

// Uniform doubles in [0, 1) from a seeded engine, identical on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : eng_(seed) {}
  double uniform() { return static_cast<double>(eng_() >> 11) * 0x1.0p-53; }

 private:
  friend struct StateAccess;  // dem/checkpoint.cpp
  std::mt19937_64 eng_;
};

struct NewParticle {
  Vec3 x, v;
  double radius = 0;
  int material = 0;
};

struct ParticleData;

// The batches of one patch. `place` returns the particles due at time t, placed against the
// existing particles `pd` (and each other) without overlap.
class Inserter {
 public:
  Inserter(InsertionPatch patch, double dt);
  bool due(double t) const { return patch_.rate > 0 && t + 1e-12 * period_ >= next_; }
  std::vector<NewParticle> place(double t, const ParticleData& pd);
  const InsertionPatch& patch() const { return patch_; }
  std::uint64_t inserted() const { return inserted_; }
  double owed() const { return owed_; }  // particles due but not yet placed

 private:
  friend struct StateAccess;  // dem/checkpoint.cpp
  InsertionPatch patch_;
  Random rng_;
  double period_ = 0, next_ = 0, last_ = 0, owed_ = 0;
  std::uint64_t inserted_ = 0;
};

}  // namespace proppant::dem
