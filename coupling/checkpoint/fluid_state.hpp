#pragma once
// What a fluid run saves and restores (docs/robustness.md): the solver's arrays (populations,
// power-law warm start, fluid fraction and force field last applied, boundary velocities and
// densities, last fluxes, step count) and the run's own counters (inlet ramp time last applied,
// output count, .pvd entries, monitor table length). The coupled driver adds its own sections
// (particles: dem/checkpoint.hpp; previous fluid fraction, monitor accumulators) to the same
// Writer before writing.
#include <atomic>
#include <string>
#include <utility>
#include <vector>

#include "coupling/checkpoint/checkpoint_file.hpp"
#include "coupling/checkpoint/run_counters.hpp"
#include "coupling/scene.hpp"
#include "coupling/units.hpp"
#include "lbm/solver.hpp"

namespace proppant::checkpoint {

// The case as a restart must find it: every input that changes the physics or the arrays
// (grid and labels, patches, fluid, lattice and its dt, particles, walls, DEM, coupling, seed).
// End time, output and monitor intervals, threads, the output directory and the checkpoint
// interval are left out: a restart may extend a run or change what it writes.
std::string case_fingerprint(const Scene& s, const Units& u);
Header make_header(const Scene& s, const Units& u, std::int64_t step, double time);

// File name inside the output directory.
inline constexpr const char* kFileName = "checkpoint.ppck";
std::string checkpoint_path(const std::string& out_dir);

template <class Real>
void save_solver(Writer& w, lbm::Solver<Real>& solver);
// Throws CheckpointError if an array's size or the precision differs (another grid or config).
template <class Real>
void restore_solver(const Reader& r, lbm::Solver<Real>& solver);


// Signals: SIGINT/SIGTERM set a flag the run loop polls after each step (finish the step, write a
// checkpoint and the outputs, exit with kExitInterrupted). SIGXFSZ is ignored so that a file-size
// limit shows as a write error with a message rather than killing the process.
void install_stop_handlers();
int stop_signal();                  // 0 if none arrived
void request_stop(int signal);      // for tests and the handler
inline constexpr int kExitInterrupted = 4;

}  // namespace proppant::checkpoint

namespace proppant {
// How a run checkpoints and whether it continues a previous one (`proppant run --restart`,
// `--checkpoint-every`); the simulated-time interval is the scene's run.checkpoint_interval.
struct RunControl {
  double checkpoint_wall_s = 0;  // wall seconds between checkpoints; 0 = none
  bool restart = false;          // continue from checkpoint_path(out_dir)
};
}  // namespace proppant
