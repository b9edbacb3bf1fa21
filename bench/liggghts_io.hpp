#pragma once
// Files exchanged with LIGGGHTS for the DEM comparison (bench/liggghts/run.sh, scenes.sh): the
// initial state of a slot scene as a read_data file, the pour stages as an include file, and the
// final positions back from a dump, measured by the same code as our own runs.
#include <string>
#include <vector>

#include "verify/dem/scenes.hpp"

namespace proppant::dem {

// LIGGGHTS read_data file (atom_style granular: id type diameter density x y z; Velocities),
// particle type 1 (fixed particles type 3), walls are type 2 in the input script. For a pour
// it also writes `path`.pour, a LIGGGHTS include file with the insertion stages.
void write_liggghts_data(const DemSystem& system, const SlotScene& s, const std::string& path);

// LIGGGHTS include file with the same stages as run_pour (regions, insert/rate/region fixes,
// runs), used by bench/liggghts/pour.in. Seeds are primes (LIGGGHTS requires them).
void write_liggghts_pour(const SlotScene& s, double dt, double density, const std::string& path);

// Positions and radii of the free particles of a LIGGGHTS `dump custom ... id type radius x y z`.
bool read_liggghts_dump(const std::string& path, std::vector<Vec3>& x, std::vector<double>& r,
                        std::string& error);

}  // namespace proppant::dem
