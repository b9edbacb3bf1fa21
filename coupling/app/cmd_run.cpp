// `proppant run CASE [--set k=v]... [--threads N] [--out DIR]`: load, print the setup (refusing an
// unstable one unless --force), write the voxel geometry, then run the scene.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <csignal>
#include <omp.h>

#include "coupling/app/case_loader.hpp"
#include "coupling/app/commands.hpp"
#include "coupling/app/errors.hpp"
#include "coupling/app/setup.hpp"
#include "coupling/driver/coupled_run.hpp"
#include "coupling/fluid_run.hpp"
#include "coupling/geometry.hpp"

namespace proppant::app {

namespace {

void print_coupled_result(const driver::CoupledResult& r) {
  std::printf("done            %lld LBM steps x %d DEM sub-steps (%.3g s), %.4g s simulated in %.1f s wall; %d outputs\n",
              r.steps, r.substeps, r.dem_dt, r.sim_time, r.wall_s, r.outputs);
  std::printf("particles       injected %llu, inside %llu, removed %llu (accounting %s)\n",
              (unsigned long long)r.injected, (unsigned long long)r.inside, (unsigned long long)r.removed,
              r.accounting_exact ? "exact" : "BROKEN");
  const auto& p = r.momentum_to_particles;
  const auto& f = r.momentum_to_fluid;
  const auto& o = r.momentum_owed_to_fluid;
  std::printf("momentum        to particles (%.4g, %.4g, %.4g) N s, to fluid (%.4g, %.4g, %.4g) N s, owed to fluid "
              "(%.3g, %.3g, %.3g) N s, sum (%.3g, %.3g, %.3g)\n",
              p[0], p[1], p[2], f[0], f[1], f[2], o[0], o[1], o[2], p[0] + f[0] + o[0], p[1] + f[1] + o[1],
              p[2] + f[2] + o[2]);
  std::printf("drag stiffness  largest %.3g (reaction %s; an explicit reaction is unstable above 2)\n", r.max_drag_stiffness,
              r.reaction.c_str());
  std::printf("wall time       coupled steps %.1f s, monitors %.1f s, output %.1f s (split: proppant bench coupled)\n",
              r.times.total, r.monitor_s, r.output_s);
  std::cout << "equilibrium     " << r.equilibrium << "\n";
}

struct RunOpts {
  std::string file, out, restart;
  std::vector<std::string> sets;
  int threads = 0;
  bool force = false;
  double checkpoint_minutes = 0;
};

// The case with --set applied, writing to --out, or continuing in --restart's directory.
Scene load_run_scene(const RunOpts& o) {
  Scene s = load_scene(o.file, o.sets);
  if (!o.out.empty()) s.output.dir = o.out;
  if (!o.restart.empty()) {
    if (!o.out.empty() && o.out != o.restart)
      throw InputError("--restart " + o.restart + " continues in its own directory; drop --out " + o.out);
    s.output.dir = o.restart;
    if (!std::filesystem::is_regular_file(checkpoint::checkpoint_path(o.restart)))
      throw InputError("--restart " + o.restart + ": no checkpoint there (" + checkpoint::checkpoint_path(o.restart) +
                       "; a run writes one with run.checkpoint_interval or --checkpoint-every)");
  }
  return s;
}

// The setup printed (docs/setup.md); an impossible one is refused, an unstable one unless --force.
Setup checked_setup(const Scene& s, const RunOpts& o) {
  Setup st = make_setup(s);
  print_setup(std::cout, s, st);
  if (!st.impossible.empty()) {
    std::cerr << "error: " << o.file << ": " << st.impossible.front() << "\n";
    throw ExitRequest{2};
  }
  if (!st.refusals.empty() && !o.force) {
    std::cerr << "error: " << o.file << ": setup outside the stable range (see REFUSED above; --force to run anyway)\n";
    throw ExitRequest{2};
  }
  return st;
}

// The output directory, the voxel geometry (not on a restart) and the line saying what goes there.
void prepare_output(const Scene& s, const RunOpts& o) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(s.output.dir, ec);
  if (ec) throw InputError(s.output.dir + ": cannot create the output directory (" + ec.message() + ")");
  if (s.particles.enabled && s.coupling.slurry_viscosity != "none")
    throw InputError(o.file + ": coupling.slurry_viscosity: '" + s.coupling.slurry_viscosity +
                     "' is not in the coupled step of this build; use \"none\"");
  if (s.output.geometry && o.restart.empty()) geom::write_label_vti((fs::path(s.output.dir) / "geometry.vti").string(), s.grid);
  if (s.particles.enabled)
    std::cout << "mode            " << driver::mode_name(driver::mode_of(s)) << "\n"
              << "output          " << s.output.dir << "/ (geometry.vti, run.pvd = fluid_*.vti + particles_*.vtp, "
              << "monitors.csv, dune_profiles.csv); " << omp_get_max_threads() << " thread(s)\n";
  else
    std::cout << "output          " << s.output.dir << "/ (geometry.vti, fluid.pvd, monitors.csv); "
              << omp_get_max_threads() << " thread(s)\n";
}

// Disk full, unwritable directory: every file is written under a temporary name and renamed, so
// what is there is complete; say which checkpoint is the last good one (exit 5).
[[noreturn]] void report_write_failure(const Scene& s, const RunOpts& o, const std::exception& e) {
  std::cerr << "\nerror: " << e.what() << "\n";
  if (std::filesystem::is_regular_file(checkpoint::checkpoint_path(s.output.dir)))
    std::cerr << "       the last complete checkpoint is " << checkpoint::checkpoint_path(s.output.dir)
              << "; free space and resume with: proppant run " << o.file << " --restart " << s.output.dir << "\n";
  throw ExitRequest{5};
}

// The coupled run (result also in cr) or the fluid-only one; write failures and checkpoints that
// do not fit the case become their exit codes.
RunResult run_scene(const Scene& s, const Setup& st, const RunOpts& o, const RunControl& ctl, Progress& progress,
                    driver::CoupledResult& cr) {
  RunResult r;
  try {
    if (s.particles.enabled) {
      driver::CoupledOptions co;
      co.dem.particle_rate = st.particle_rate;
      co.dem.dem_dt_max = st.dem_dt.dt;
      co.dem.threads = omp_get_max_threads();
      co.inlet_flow_rate = st.inlet_flow_rate;
      cr = driver::run_coupled(s, st.units, co, s.output.dir, progress, ctl);
      r = cr;
    } else {
      // Fluid only: no DEM object is built (the path of coupling/fluid_run).
      r = run_fluid(s, st.units, s.output.dir, progress, ctl);
    }
  } catch (const checkpoint::WriteError& e) {
    report_write_failure(s, o, e);
  } catch (const checkpoint::CheckpointError& e) {
    throw InputError(e.what());
  } catch (const std::exception& e) {
    if (s.particles.enabled) throw;  // the coupled run marks its write failures as WriteError
    report_write_failure(s, o, e);
  }
  return r;
}

// A run stopped by a signal (exit kExitInterrupted, with the command that resumes it) or by a
// blow-up (exit 3, naming the last good state).
void report_stop(const Scene& s, const RunOpts& o, const RunControl& ctl, const RunResult& r) {
  if (r.stop_signal) {
    std::cerr << "\nstopped by " << (r.stop_signal == SIGINT ? "SIGINT" : r.stop_signal == SIGTERM ? "SIGTERM" : "a signal")
              << " after step " << r.steps << " (t = " << r.sim_time << " s); checkpoint and outputs written to "
              << s.output.dir << "\n       resume with: proppant run " << o.file << " --restart " << s.output.dir;
    // The same thread count: restarts are bit-identical at the same count (docs/robustness.md).
    if (o.threads) std::cerr << " --threads " << o.threads;
    for (const auto& set : o.sets) std::cerr << " --set " << set;
    std::cerr << "\n";
    throw ExitRequest{checkpoint::kExitInterrupted};
  }
  if (r.diverged) {
    std::cerr << "\nerror: the run went unstable: " << r.diagnosis << "\n"
              << "       output written so far is valid (" << r.outputs << " outputs in " << s.output.dir
              << (s.particles.enabled ? "/run.pvd, monitors.csv)\n" : ")\n");
    if (r.checkpoint_time >= 0 || ctl.restart)
      std::cerr << "       the last good state is the checkpoint " << checkpoint::checkpoint_path(s.output.dir) << "\n";
    throw ExitRequest{3};
  }
}

void run_command(const RunOpts& o) {
  const Scene s = load_run_scene(o);
  const int threads = o.threads ? o.threads : s.run.threads;
  if (threads > 0) omp_set_num_threads(threads);
  const Setup st = checked_setup(s, o);
  prepare_output(s, o);
  Progress progress(s.run.end_time);
  RunControl ctl;
  ctl.checkpoint_wall_s = o.checkpoint_minutes * 60;
  ctl.restart = !o.restart.empty();
  checkpoint::install_stop_handlers();
  driver::CoupledResult cr;
  const RunResult r = run_scene(s, st, o, ctl, progress, cr);
  if (s.particles.enabled) std::cout << "stepper         " << cr.stepper << "\n";
  if (r.restart_step) std::cout << "restarted       from step " << r.restart_step << " (" << checkpoint::checkpoint_path(s.output.dir) << ")\n";
  report_stop(s, o, ctl, r);
  if (s.particles.enabled) {
    print_coupled_result(cr);
    if (!cr.accounting_exact) throw ExitRequest{3};
    return;
  }
  const double mlups = double(st.fluid_cells) * double(r.steps - r.restart_step) / r.wall_s / 1e6;
  std::printf("done            %lld steps, %.4g s simulated in %.1f s wall (%.1f MLUPS); %d fluid outputs\n",
              r.steps, r.sim_time, r.wall_s, mlups, r.outputs);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("run", "Run a scene: VTK output, monitor tables");
  auto o = std::make_shared<RunOpts>();
  cmd->add_option("case", o->file, "Case file (TOML)")->required();
  cmd->add_option("--set", o->sets, "Override a key: --set run.end_time=0.05 (repeatable)")->allow_extra_args(false);
  cmd->add_option("--threads", o->threads, "OpenMP threads (default: run.threads, else all cores)")->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", o->out, "Output directory (default: output.dir, else runs/<case name>)");
  cmd->add_flag("--force", o->force, "Run a setup outside the known stable range");
  cmd->add_option("--restart", o->restart, "Continue the run whose output directory DIR holds checkpoint.ppck, appending to its series")
      ->type_name("DIR");
  cmd->add_option("--checkpoint-every", o->checkpoint_minutes, "Also write a checkpoint every M wall-clock minutes")
      ->type_name("M")->check(CLI::PositiveNumber);
  cmd->footer("Examples:\n  proppant run cases/quickstart.toml\n"
              "  proppant run cases/case2_t.toml --set run.end_time=0.05 --set particles.enabled=false --out runs/smoke\n\n" +
              selectable_models_text());
  cmd->callback([o] { run_command(*o); });
}

}  // namespace proppant::app
