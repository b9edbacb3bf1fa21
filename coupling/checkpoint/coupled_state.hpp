#pragma once
// What a coupled run saves besides the fluid (fluid_state.hpp), the run counters
// (run_counters.hpp) and the DEM state (dem/checkpoint.hpp): docs/robustness.md "What a
// checkpoint holds". The solid fraction is stored to be checked, not restored: the restored
// grains must deposit it again bit for bit.
#include <array>
#include <cstdint>
#include <vector>

#include "coupling/checkpoint/checkpoint_file.hpp"
#include "coupling/monitors/equilibrium.hpp"

namespace proppant::checkpoint {

struct CoupledSections {
  std::vector<double> solid_fraction;  // per fluid cell
  std::array<double, 6> momentum{};    // exchanged so far: to the particles (x, y, z), to the fluid (x, y, z)
  double spinup_time = 0;              // one-way: the fluid's spin-up before it was frozen
  std::uint64_t dune_bytes = 0;        // length of dune_profiles.csv after the last row
  std::vector<monitors::Equilibrium::State> equilibrium;  // one per fracture segment
};

void save_coupled(Writer& w, const CoupledSections& c);
// Throws CheckpointError if the file is of a fluid-only run (no DEM state), a section is missing
// or has the wrong size for `fluid_cells`, or an equilibrium monitor's state is inconsistent.
CoupledSections restore_coupled(const Reader& r, std::size_t fluid_cells);

}  // namespace proppant::checkpoint
