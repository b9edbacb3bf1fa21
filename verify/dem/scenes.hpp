#pragma once
// Reference scenes shared by `proppant bench dem`, `proppant verify` and the LIGGGHTS
// comparison (bench/liggghts/): particles on a jittered lattice in the thesis slot
// (L x e x H = 0.2 x 0.008 x 0.1 m, x along the slot, y across the aperture, z up), released
// to settle under gravity. Everything is seeded, so both codes start from the same state
// (bench/liggghts_io.hpp writes it for LIGGGHTS's read_data).
#include <cstdint>
#include <string>

#include "dem/system.hpp"

namespace proppant::dem {

// A pour: `count` particles inserted at `rate` from a patch `patch_width` long (along x, centred
// on the slot) spanning the aperture, moving down at `speed`. The patch is moved every `stage`
// seconds so that its lower face is `gap` above the heap top (the highest particle slower than
// `slow`, or the floor); after the last particle the heap settles for `settle` seconds.
struct PourSpec {
  std::size_t count = 0;      // 0: no pour
  double rate = 20000;        // particles (parcels) per second
  double patch_width = 4e-3;  // m
  double gap = 2.6e-3;        // m (4 thesis diameters)
  double speed = 0.2;         // m/s, downwards
  double stage = 0.02;        // s between patch moves
  double period = 5e-4;       // s between insertion batches
  double settle = 0.1;        // s
  double slow = 0.1;          // m/s
};

struct SlotScene {
  double length = 0.2, aperture = 0.008, height = 0.1;  // m
  double diameter = 0.65e-3;                            // m (of a parcel if coarse_grain > 1)
  double coarse_grain = 1;    // parcels of `diameter` stand for particles of diameter / coarse_grain
  std::size_t particles = 20000;
  double spacing = 1.05;      // lattice spacing / d
  double jitter = 0.02;       // random offset amplitude / d
  double speed = 0.1;         // random initial velocity components in [-speed, speed], m/s
  double x_lo = 0, x_hi = -1; // lattice extent along x (default: the whole slot)
  double z_lo = 0;            // extra height of the lowest lattice layer above the floor, m
  bool rough_floor = false;   // a layer of fixed particles on the floor (square lattice, spacing d)
  double rough_diameter = 0;  // diameter of the fixed floor particles; 0: `diameter`
  PourSpec pour;
  std::uint64_t seed = 1;
};

// Adds the slot walls (six faces) to `walls`.
void add_slot_walls(const SlotScene& s, WallSet& walls);
// Fills the lattice (and the rough floor) into `system`; returns the number of free particles.
std::size_t fill_slot(const SlotScene& s, DemSystem& system, int material = 0);
double floor_height(const SlotScene& s);  // top of the rough layer, or 0
DemSystem make_slot_system(const SlotScene& s, const MaterialTable& table, const DemConfig& cfg);

}  // namespace proppant::dem
