#pragma once
// Scene -> the objects a run needs (docs/coupled-run.md "Assembly"): the run mode, the DEM system
// (materials, voxel walls, particle inlet, outlet regions, timestep, coarse graining) and the
// LBM configuration with the fluid-fraction and force fields on. A scene without particles
// builds no DEM object at all (fluid-only runs stay on coupling/fluid_run).
#include <memory>
#include <string>
#include <vector>

#include "coupling/scene.hpp"
#include "coupling/exchange/coupler.hpp"
#include "coupling/units.hpp"
#include "dem/system.hpp"
#include "lbm/solver.hpp"

namespace proppant::driver {

enum class Mode { FluidOnly, OneWay, TwoWay };
Mode mode_of(const Scene& s);
const char* mode_name(Mode m);

// What coupling/app/setup computed for the particles, passed in so the driver does not depend
// on the command line layer.
struct DemInputs {
  double particle_rate = 0;  // real particles/s through the particle inlet
  double dem_dt_max = 0;     // s, largest stable DEM step (dem/timestep)
  int threads = 0;
  bool profile = false;      // DEM phase clocks (bench coupled)
};

struct DemAssembly {
  std::unique_ptr<dem::DemSystem> dem;
  int substeps = 1;        // DEM steps per LBM step; dem->dt() = lbm dt / substeps exactly
  double parcel_rate = 0;  // parcels/s (= particle rate / cg^3)
  // Outlet regions in DEM order: first the scene's outlets, then one behind each inlet
  // ("<inlet>_backflow") so a grain carried back out of an inlet is counted, not lost.
  std::vector<std::string> outlet_names;
};

// DEM steps per LBM step so that lbm_dt / substeps <= dem_dt_max.
int dem_substeps(double lbm_dt, double dem_dt_max);

// The coupler's configuration from the scene: drag law from the one table, kernel width,
// mode, sub-steps (those of the assembled DEM), re-linearization, coarse graining.
coupling::exchange::CouplerConfig coupler_config(const Scene& s, int substeps);

DemAssembly build_dem(const Scene& s, const Units& u, const DemInputs& in);

// LBM configuration of a coupled run: the fluid-only configuration with the per-cell fluid
// fraction (initially 1) and body-force density fields on.
lbm::SolverConfig coupled_fluid_config(const Scene& s, const Units& u);

}  // namespace proppant::driver
