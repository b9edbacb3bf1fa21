// `proppant bench coupled [--case FILE] [--sim-time S] [--threads N] [--project FILE] [--json]`:
// wall time per simulated second of a coupled run (default: the quickstart), split into LBM,
// DEM contacts and integration, neighbour search (list rebuilds), coupling (exchange) and
// output (VTK + monitors); then a projection for a thesis case at full resolution to its end
// time from the measured cost per cell update and per particle-step (docs/coupled-run.md
// "Speed", with the assumptions printed).
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <omp.h>

#include "coupling/app/case_loader.hpp"
#include "coupling/app/errors.hpp"
#include "verify/report.hpp"
#include "coupling/app/setup.hpp"
#include "coupling/driver/coupled_run.hpp"
#include "coupling/fluid_run.hpp"
#include "coupling/format.hpp"
#include "verify/dem/scenes.hpp"
#include "dem/timestep.hpp"

namespace proppant::app {

namespace {

struct CoupledBenchOptions {
  std::string case_file = std::string(PROPPANT_SOURCE_DIR) + "/cases/quickstart.toml";
  std::string project = std::string(PROPPANT_SOURCE_DIR) + "/cases/case2_t.toml";
  double sim_time = 1.0;
  double project_time = 20.0;
  int threads = 2;
  bool json = false;
};

// The LBM step's cost, timed apart on a solver of the same configuration (the coupler runs it
// inside its step): the mean of 40 steps after 10 untimed ones.
double lbm_step_seconds(const Scene& s, const Setup& st) {
  lbm::Solver<double> probe(s.grid, driver::coupled_fluid_config(s, st.units));
  apply_boundaries(probe, s, st.units, 1e9);
  probe.initialize_uniform();
  probe.run(10);
  return time_call([&] { probe.run(40); }) / 40;
}

// The run's wall time split into its parts (docs/coupled-run.md "Speed"), s: the LBM timed
// apart, the DEM by its phase clocks, the coupling the rest of the coupled steps; and the costs
// per fluid-cell update (s) and per particle-step of DEM and coupling together (s).
struct CoupledSplit {
  double lbm = 0, dem = 0, coupling = 0, contacts = 0, output = 0;
  double lbm_cost = 0, dem_cost = 0;
};

CoupledSplit split_of(const driver::CoupledResult& r, double lbm_step_s) {
  CoupledSplit c;
  c.lbm = r.cell_updates > 0 ? lbm_step_s * double(r.steps) : 0;
  c.dem = r.dem_profiled_s;
  c.coupling = std::max(0.0, r.times.total - c.lbm - c.dem);
  c.contacts = std::max(0.0, c.dem - r.neighbour_s);
  c.output = r.output_s + r.monitor_s;
  c.lbm_cost = r.cell_updates > 0 ? c.lbm / r.cell_updates : 0;
  // DEM and coupling together per particle-step: both scale with the grains.
  c.dem_cost = r.particle_steps > 0 ? (c.dem + c.coupling) / r.particle_steps : 0;
  return c;
}

// The DEM rate of a dense case, particle-steps/s: the settling slot of `bench dem` (20000 thesis
// grains, 0.65 mm, in the 0.2 x 0.1 m x 8 mm slot) on the same threads.
double dense_dem_rate(int threads) {
  dem::SlotScene slot;
  slot.particles = 20000;
  const dem::MaterialTable table({dem::thesis_sand()}, dem::thesis_wall());
  dem::DemConfig dcfg;
  dcfg.dt = dem::auto_timestep(table, 0.325e-3, 0.0).dt_rayleigh;
  dcfg.threads = threads;
  auto sys = dem::make_slot_system(slot, table, dcfg);
  sys.run(100);
  const int dsteps = 400;
  const double dwall = time_call([&] { sys.run(dsteps); });
  return double(slot.particles) * dsteps / dwall;
}

// Projection of o.project to o.project_time. The quickstart holds few grains, so its DEM cost per
// particle-step is mostly per-step overhead; the DEM is projected at the dense slot's rate. The
// coupling is dominated by per-cell work (the fluid fields read and the pressure gradient of
// every cell once the stencils cover a seventh of the domain), so it is projected per cell and
// LBM step; its per-grain part at 3e5 grains is not measured here.
void add_projection(const CoupledBenchOptions& o, const std::string& v, const driver::CoupledResult& r, const CoupledSplit& c,
                    std::vector<BenchRecord>& out) {
  const double dense_rate = dense_dem_rate(o.threads);
  out.push_back({"coupled", v + "-dense-dem-20000", o.threads, dense_rate, "particle-steps/s", {}, {}});
  const double coupling_cell_cost = r.cell_updates > 0 ? c.coupling / r.cell_updates : 0;  // s per cell and LBM step

  Scene p = load_scene(o.project, {format_value("run.end_time=%.9g", o.project_time)});
  const Setup ps = make_setup(p);
  const double cells = double(ps.fluid_cells);
  const double lbm_steps = o.project_time / ps.units.dt();
  const double dem_steps = o.project_time / ps.dem_dt.dt;
  // Grains inside grow as rate x t (none leave: an upper bound), so their mean is rate x T / 2.
  const double cg = p.particles.coarse_graining;
  const double mean_inside = ps.particle_rate / (cg * cg * cg) * o.project_time / 2;
  const double t_lbm = cells * lbm_steps * c.lbm_cost;
  const double t_cpl = cells * lbm_steps * coupling_cell_cost;
  const double t_dem = mean_inside * dem_steps / dense_rate;
  const std::string pv = p.name + "-projected-" + std::to_string(int(o.project_time)) + "s";
  out.push_back({"coupled", pv + "-total", o.threads, (t_lbm + t_cpl + t_dem) / 3600, "h (projected; target 8)", {}, {}});
  out.push_back({"coupled", pv + "-lbm", o.threads, t_lbm / 3600, "h (projected)", {}, {}});
  out.push_back({"coupled", pv + "-coupling-per-cell", o.threads, t_cpl / 3600, "h (projected)", {}, {}});
  out.push_back({"coupled", pv + "-dem", o.threads, t_dem / 3600, "h (projected)", {}, {}});
  std::fprintf(stderr,
               "projection %s to %.3g s: %.0f fluid cells x %.4g LBM steps at %.3g MLUPS (LBM) and %.3g s per "
               "million cell-steps (coupling); mean %.4g grains inside (rate %.5g /s x T / 2, no removal) x %.4g "
               "DEM steps of %.3g s at the dense slot's %.4g particle-steps/s\n",
               p.name.c_str(), o.project_time, cells, lbm_steps, 1e-6 / c.lbm_cost, coupling_cell_cost * 1e6,
               mean_inside, ps.particle_rate, dem_steps, ps.dem_dt.dt, dense_rate);
}

std::vector<BenchRecord> run_coupled_bench(const CoupledBenchOptions& o) {
  omp_set_num_threads(o.threads);
  Scene s = load_scene(o.case_file, {format_value("run.end_time=%.9g", o.sim_time)});
  if (!s.particles.enabled) throw InputError(o.case_file + ": bench coupled needs a scene with particles");
  const Setup st = make_setup(s);
  const auto dir = std::filesystem::temp_directory_path() / ("proppant_bench_coupled_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  driver::CoupledOptions co;
  co.dem = {st.particle_rate, st.dem_dt.dt, o.threads, true};
  const double lbm_step_s = lbm_step_seconds(s, st);
  co.inlet_flow_rate = st.inlet_flow_rate;
  co.profile = true;
  Progress progress(s.run.end_time);
  const CpuClock c0 = CpuClock::now();
  const auto r = driver::run_coupled(s, st.units, co, dir.string(), progress);
  const CpuClock c1 = CpuClock::now();
  std::filesystem::remove_all(dir);
  if (r.diverged) throw InputError("bench coupled: the run went unstable: " + r.diagnosis);

  const double per = 1.0 / r.sim_time;
  const CoupledSplit c = split_of(r, lbm_step_s);
  const std::string v = s.name;
  std::vector<BenchRecord> out;
  auto rec = [&](const std::string& what, double value, const std::string& unit) {
    out.push_back({"coupled", v + "-" + what, o.threads, value, unit, {}, {}});
  };
  rec("total", r.wall_s * per, "wall s per simulated s");
  rec("lbm", c.lbm * per, "wall s per simulated s");
  rec("dem-contacts", c.contacts * per, "wall s per simulated s");
  rec("neighbour-search", r.neighbour_s * per, "wall s per simulated s");
  rec("coupling", c.coupling * per, "wall s per simulated s");
  rec("output", c.output * per, "wall s per simulated s");
  rec("other-cpu", std::max(0.0, (c1.machine - c0.machine) - (c1.self - c0.self)) / r.wall_s,
      "CPUs used by other processes");
  rec("lbm-cost", c.lbm_cost > 0 ? 1e-6 / c.lbm_cost : 0, "MLUPS");
  rec("dem+coupling-cost", c.dem_cost > 0 ? 1 / c.dem_cost : 0, "particle-steps/s");
  rec("coupling/dem", c.dem > 0 ? c.coupling / c.dem : 0, "ratio (target <= 0.25)");
  std::fprintf(stderr,
               "%s: %.3g s simulated in %.1f s wall on %d threads; %llu parcels inside at the end (%llu injected); "
               "stepper: %s\n",
               v.c_str(), r.sim_time, r.wall_s, o.threads, (unsigned long long)r.inside,
               (unsigned long long)r.injected, r.stepper.c_str());
  if (!o.project.empty() && c.lbm_cost > 0) add_projection(o, v, r, c, out);
  return out;
}

}  // namespace

void add_coupled_bench(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("coupled", "Coupled LBM-DEM: wall time per simulated second, split, and a thesis-case projection");
  auto o = std::make_shared<CoupledBenchOptions>();
  cmd->add_option("--case", o->case_file, "Scene to time (default cases/quickstart.toml)");
  cmd->add_option("--sim-time", o->sim_time, "Simulated seconds to run (default 1)")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->threads, "OpenMP threads (default 2)")->check(CLI::PositiveNumber);
  cmd->add_option("--project", o->project, "Scene to project to --project-time (default cases/case2_t.toml; '' for none)");
  cmd->add_option("--project-time", o->project_time, "Simulated seconds of the projection (default 20)")->check(CLI::PositiveNumber);
  cmd->add_flag("--json", o->json, "Print one JSON array of records");
  cmd->callback([o] { print_bench(std::cout, run_coupled_bench(*o), o->json); });
}

}  // namespace proppant::app
