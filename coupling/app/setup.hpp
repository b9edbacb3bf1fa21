#pragma once
// What a scene becomes before it runs (docs/physics.md section 1): units, lattice parameters, their
// stability check, the dimensionless groups, sizes and memory. `proppant check` prints it;
// `proppant run` prints it and refuses the same setups unless --force.
#include <iosfwd>
#include <string>
#include <vector>

#include "coupling/scene.hpp"
#include "coupling/dimensionless.hpp"
#include "coupling/units.hpp"
#include "dem/timestep.hpp"

namespace proppant::app {

struct StabilityLimits {
  double tau_minus_half_min;  // smallest tau - 1/2 the operator survives (docs/stability.md)
  double u_lattice_max;       // largest lattice speed (Mach = u sqrt(3))
};
StabilityLimits stability_limits(const std::string& collision, double smagorinsky, double qr = 0);
// The selectable models by case-file name with one line each, from their tables (collision
// operators: lbm/collision_table.hpp; drag laws: coupling/drag/drag_laws.hpp), for --help.
std::string selectable_models_text();

struct AccuracyRow;  // coupling/app/accuracy_table.hpp

struct Setup {
  Units units{1, 1, 1};
  double u_max = 0;              // m/s, largest expected fluid speed
  double u_max_lattice = 0;
  double mach = 0;
  double nu_min_lat = 0, nu_max_lat = 0;
  double tau_min = 0, tau_max = 0;
  double aperture = 0, height = 0, length = 0;  // m, of the primary fracture
  std::size_t fluid_cells = 0, grid_cells = 0;
  double lbm_bytes = 0;
  double mean_diameter = 0, min_diameter = 0, max_diameter = 0;  // m (0 if no particles)
  double particle_rate = 0;      // particles/s injected (0 if none)
  double inlet_flow_rate = 0;    // m^3/s through the particle inlet
  double cell_to_particle = 0;   // dx / d_mean
  double mu_groups = 0;          // viscosity used for the groups (wall shear rate)
  double wall_shear_rate = 0;
  dem::TimestepInfo dem_dt;      // automatic DEM step (or the fixed one in dem_dt.dt)
  double dem_substeps = 0;       // DEM steps per LBM step
  // Explicit-reaction stiffness of a settled bed at the viscosity clamp's ends (docs/coupling.md 5.4).
  double bed_stiffness_mu_min = 0, bed_stiffness_mu_max = 0;
  double particles_estimate = 0; // upper bound of particles inside: rate x end_time
  double dem_bytes = 0;          // at 1 KiB per particle (issue 4's bound)
  std::vector<Group> groups;          // at mu_groups
  std::vector<Group> groups_mu_min;   // at mu_min (the thesis's convention)
  long long lbm_steps = 0;
  std::vector<std::string> refusals;  // why the setup is outside the stable range
  // What it would cost (docs/robustness.md "Cost estimate"): wall time of the fluid, the DEM and
  // the exchange at the throughputs of coupling/app/throughput_table.hpp, memory against this
  // machine's. `impossible` refusals (more memory than the machine has, more steps than a 64-bit
  // counter) hold even with --force.
  double lbm_updates_per_s = 0, wall_estimate_s = 0, machine_bytes = 0;
  std::string lbm_rate_basis;           // where the fluid's rate was measured
  double dem_estimate_s = 0;            // parcels inside growing as rate x t, none removed: an upper bound
  double exchange_estimate_s = 0;       // per fluid cell and LBM step
  double dem_mean_parcels = 0, dem_steps = 0;
  std::vector<std::string> impossible;
  std::vector<const AccuracyRow*> accuracy;  // rows of coupling/app/accuracy_table.hpp at these settings
};

Setup make_setup(const Scene& s);
void print_setup(std::ostream& os, const Scene& s, const Setup& st);

}  // namespace proppant::app
