#pragma once
// A fluid-only run of a scene (no particles: no DEM objects exist): the LBM solver assembled
// from the scene through Units, with velocity inlets (plug or developed power-law profile),
// pressure outlets, .vti output series, a monitor table and the divergence guard.
#include <string>

#include "coupling/checkpoint/fluid_state.hpp"
#include "coupling/progress.hpp"
#include "coupling/scene.hpp"
#include "coupling/units.hpp"
#include "coupling/vtk_io.hpp"
#include "lbm/solver.hpp"

namespace proppant {

struct RunResult {
  bool diverged = false;
  std::string diagnosis;   // set when diverged: where, when, which parameter
  double sim_time = 0;     // s
  long long steps = 0;
  double wall_s = 0;
  int outputs = 0;
  int stop_signal = 0;     // SIGINT/SIGTERM stopped the run after a checkpoint (exit kExitInterrupted)
  long long restart_step = 0;     // step the run continued from (0: fresh start)
  double checkpoint_time = -1;    // simulated time of the last checkpoint written (-1: none)
  std::string checkpoint;         // its path
};

lbm::SolverConfig fluid_config(const Scene& s, const Units& u);

// Sets inlet velocities (along the inward normal) at simulated time t, following each inlet's
// start-up ramp, and the outlet densities.
template <class Real>
void apply_boundaries(lbm::Solver<Real>& solver, const Scene& s, const Units& u, double t);
double ramp_factor(double t, double ramp_time);
// Before the step that starts at from_step: while its time from_step x dt is within the inlets'
// ramp (ramp_end, s), the boundaries at that time, which boundary_time keeps (a checkpoint
// restores it).
template <class Real>
void ramp_boundaries(lbm::Solver<Real>& solver, const Scene& s, const Units& u, long long from_step, double ramp_end,
                     double& boundary_time);

// The solver's fields in SI for the .vti: velocity, pressure, viscosity, shear rate, epsilon, labels.
template <class Real>
std::vector<io::Field> fluid_fields_si(const lbm::Solver<Real>& solver, const Units& u);

// The run's length and its output and monitor intervals in LBM steps (run.end_time,
// run.output_interval, default the end time, run.monitor_interval, default a tenth of the output
// interval), shared by the fluid-only and the coupled run.
struct RunIntervals {
  long long steps = 0, out_every = 1, mon_every = 1;
};
RunIntervals run_intervals(const Scene& s, const Units& u);

// Runs to scene.run.end_time; writes out_dir/fluid_*.vti + fluid.pvd, out_dir/monitors.csv.
// A divergence stops the run with a diagnosis; everything written so far stays valid. With
// run.checkpoint_interval or ctl.checkpoint_wall_s it writes out_dir/checkpoint.ppck (and one at
// the end and on SIGINT/SIGTERM); ctl.restart continues from it, appending to the same series.
RunResult run_fluid(const Scene& s, const Units& u, const std::string& out_dir, Progress& progress,
                    const RunControl& ctl = {});

}  // namespace proppant
