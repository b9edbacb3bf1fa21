#pragma once
// A run with particles (docs/coupled-run.md; the step itself: docs/coupling.md 5.1): the LBM
// solver with the fluid fraction and force fields, the DEM system, a Stepper for the mode, and at
// intervals the monitors (CSV) and one output per interval in out_dir/run.pvd holding the fluid
// .vti (part 0, with the solid fraction) and the particle .vtp (part 1). Every check interval
// the fluid (density, Mach) and the grains (finite, not faster than the blow-up speed, inside
// the grid) are checked; a failure stops the run with a diagnosis naming the cell or the grain,
// after writing a last output and monitor row, so every file stays readable.
#include <array>
#include <string>

#include "coupling/driver/assembly.hpp"
#include "coupling/driver/stepper.hpp"
#include "coupling/fluid_run.hpp"
#include "coupling/progress.hpp"

namespace proppant::driver {

struct CoupledOptions {
  DemInputs dem;
  double inlet_flow_rate = 0;   // m^3/s through the particle inlet (for "primary volumes")
  bool profile = false;         // time the DEM phases (bench coupled)
  double blowup_speed = 0;      // m/s; 0: 20 x the largest inlet velocity (at least 1 m/s)
  double spinup_max = 2.0;      // s, one-way mode: longest fluid spin-up before freezing
  double spinup_tol = 1e-3;     // one-way: relative change of the velocity field per 100 steps
};

struct CoupledResult : RunResult {
  std::string stepper;          // Stepper::description()
  bool coupled = false;
  int substeps = 0;
  double dem_dt = 0;
  std::uint64_t injected = 0, inside = 0, removed = 0;
  bool accounting_exact = true;
  StepTimes times;               // wall time of the coupled steps
  double output_s = 0, monitor_s = 0;
  double neighbour_s = 0;       // DEM list rebuilds (only with profile)
  double dem_profiled_s = 0;    // all of DemSystem::run by its phase clocks (only with profile)
  double spinup_time = 0;       // s of fluid spin-up before the grains (one-way)
  double particle_steps = 0;    // sum over DEM steps of the grains inside
  double cell_updates = 0;      // fluid cells x LBM steps advanced with the grains
  std::string equilibrium;      // per segment "name: t_eq" or "not reached"
  std::string out_dir;
  // Momentum exchanged over the whole run (restarts included), N s: what the particles received
  // from the fluid (drag and pressure gradient) and what was spread into the fluid cells. They
  // cancel to round-off unless grains were outside every kernel (ExchangeTotals::missed).
  std::array<double, 3> momentum_to_particles{0, 0, 0}, momentum_to_fluid{0, 0, 0};
  // Implicit reaction: received by the particles in the last step, given to the fluid in the next
  // (as the momentum owed to the fluid; exchange::ExchangeTotals::owed_to_fluid).
  std::array<double, 3> momentum_owed_to_fluid{0, 0, 0};
  // Largest drag stiffness of the run (exchange::ExchangeTotals::max_drag_stiffness), and with
  // which reaction (docs/coupling.md 5.4: the explicit one is unstable above 2).
  double max_drag_stiffness = 0;
  std::string reaction;
};

// With run.checkpoint_interval or ctl.checkpoint_wall_s it writes out_dir/checkpoint.ppck (and
// one at the end and on SIGINT/SIGTERM, after which it returns with stop_signal set): the fluid
// solver, the DEM state (dem/checkpoint.hpp), the coupler's solid fraction, the exchange totals,
// the monitors' accumulators and table lengths, the output counters and the .pvd series with its
// parts. ctl.restart continues from it in out_dir, appending to the same series and tables.
// Writing failures throw checkpoint::WriteError; a checkpoint that does not fit the case,
// checkpoint::CheckpointError.
CoupledResult run_coupled(const Scene& s, const Units& u, const CoupledOptions& o,
                          const std::string& out_dir, Progress& progress, const RunControl& ctl = {});

}  // namespace proppant::driver
