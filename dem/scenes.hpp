#pragma once
// Reference scenes shared by `proppant bench dem`, `proppant verify` and the LIGGGHTS
// comparison (bench/liggghts/): particles on a jittered lattice in the thesis slot
// (L x e x H = 0.2 x 0.008 x 0.1 m, x along the slot, y across the aperture, z up), released
// to settle under gravity. Everything is seeded, so both codes start from the same state
// (write_liggghts_data writes it for LIGGGHTS's read_data).
#include <cstdint>
#include <string>

#include "dem/system.hpp"

namespace proppant::dem {

struct SlotScene {
  double length = 0.2, aperture = 0.008, height = 0.1;  // m
  double diameter = 0.65e-3;                            // m
  std::size_t particles = 20000;
  double spacing = 1.05;      // lattice spacing / d
  double jitter = 0.02;       // random offset amplitude / d
  double speed = 0.1;         // random initial velocity components in [-speed, speed], m/s
  double x_lo = 0, x_hi = -1; // lattice extent along x (default: the whole slot)
  double z_lo = 0;            // extra height of the lowest lattice layer above the floor, m
  bool rough_floor = false;   // a layer of fixed particles on the floor (square lattice, spacing d)
  std::uint64_t seed = 1;
};

// Adds the slot walls (six faces) to `walls`.
void add_slot_walls(const SlotScene& s, WallSet& walls);
// Fills the lattice (and the rough floor) into `system`; returns the number of free particles.
std::size_t fill_slot(const SlotScene& s, DemSystem& system, int material = 0);
DemSystem make_slot_system(const SlotScene& s, const MaterialTable& table, const DemConfig& cfg);

// LIGGGHTS read_data file (atom_style granular: id type diameter density x y z; Velocities),
// particle type 1 (fixed particles type 3), walls are type 2 in the input script.
void write_liggghts_data(const DemSystem& system, const SlotScene& s, const std::string& path);

}  // namespace proppant::dem
