// `proppant bench exchange [--scheme S ...] [--kernel-width W ...] [--steps N] [--repeat N] [--threads N] [--json]`:
// the cost of the LBM-DEM exchange (reading the fluid, stencils, deposition, interpolation,
// drag, spreading; docs/coupling.md section 6) against the DEM sub-steps of the same LBM step,
// measured in one run. Scene: a bed of 90 x 11 x 6 = 5940 thesis-sand grains (0.65 mm) on the
// floor of a slot of 128 x 16 x 62 cells of 0.5 mm (closed box), the
// thesis power-law fluid at rest, 10 DEM sub-steps per LBM step. The target of the coupling
// issue: coupling time <= 0.25 x DEM time.
#include <CLI/CLI.hpp>
#include <omp.h>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <random>
#include <sys/resource.h>
#include <unistd.h>

#include "coupling/app/errors.hpp"
#include "verify/report.hpp"
#include "coupling/exchange/coupler.hpp"
#include "dem/timestep.hpp"

namespace proppant::app {

namespace {

struct CouplingBenchOptions {
  std::vector<double> kernel_width{3.0, 1.5};
  std::vector<std::string> scheme{"pair", "separable"};
  int threads = 1;
  int steps = 20;
  int warmup = 3;
  int repeat = 1;
  bool json = false;
};

std::vector<BenchRecord> run_coupling_bench(const CouplingBenchOptions& o) {
  std::vector<BenchRecord> out;
  omp_set_num_threads(o.threads);
  constexpr int kNx = 128, kNy = 16, kNz = 62;
  constexpr double kDx = 0.5e-3, kD = 0.65e-3, kRhoF = 1000;
  const dem::MaterialTable table({dem::thesis_sand()}, dem::thesis_wall());
  const double dt_dem = dem::auto_timestep(table, 0.5 * kD, 0.0).dt_rayleigh;
  constexpr int kSub = 10;
  const double dt = kSub * dt_dem;
  for (const std::string& scheme_name : o.scheme)
  for (double kw : o.kernel_width) {
    for (int rep = 0; rep < o.repeat; ++rep) {
      const Units units(kDx, dt, kRhoF);
      lbm::LabelGrid grid({kNx, kNy, kNz}, kDx, lbm::kFluid);
      lbm::SolverConfig sc;
      sc.collision = lbm::Collision::TRT;
      sc.epsilon_field = true;
      sc.force_field = true;
      sc.power_law = true;
      sc.power_law_params = {units.consistency_to_lattice(0.0122, 0.727), 0.727,
                             units.dynamic_viscosity_to_lattice(1e-3), units.dynamic_viscosity_to_lattice(0.6)};
      lbm::Solver<double> fluid(grid, sc);
      dem::DemConfig dc;
      dc.dt = dt_dem;
      dc.threads = o.threads;
      const double lx = kNx * kDx, ly = kNy * kDx, lz = kNz * kDx;
      dem::WallSet walls;
      walls.add_box_container({0, 0, 0}, {lx, ly, lz});
      dem::DemSystem sys(table, walls, dc);
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> jit(-0.02 * kD, 0.02 * kD);
      const double sx = lx / 90, sy = ly / 11, sz = 1.02 * kD;
      for (int k = 0; k < 6; ++k)
        for (int j = 0; j < 11; ++j)
          for (int i = 0; i < 90; ++i)
            sys.add_particle({(i + 0.5) * sx + jit(rng), (j + 0.5) * sy + jit(rng), 0.5 * kD + k * sz + std::abs(jit(rng))},
                             {0, 0, 0}, 0.5 * kD);
      coupling::exchange::CouplerConfig cc;
      cc.kernel_width = kw;
      cc.scheme = coupling::exchange::find_exchange_scheme(scheme_name)->scheme;
      cc.dem_substeps = kSub;
      coupling::exchange::FluidParticleCoupler<double> cp(fluid, sys, units, cc);
      cp.run(o.warmup);
      cp.reset_times();
      const CpuClock c0 = CpuClock::now();
      const double wall = time_call([&] { cp.run(o.steps); });
      const CpuClock c1 = CpuClock::now();
      const auto& t = cp.times();
      const double ms = 1e3 / static_cast<double>(t.steps);
      char v[64];
      std::snprintf(v, sizeof v, "bed5940-slot128x16x62-%s-kernel%gd", scheme_name.c_str(), kw);
      const std::string s = v;
      out.push_back({"coupling", s + "-coupling", o.threads, t.coupling * ms, "ms/LBM step", {}, {}});
      out.push_back({"coupling", s + "-coupling-read", o.threads, t.read * ms, "ms/LBM step", {}, {}});
      out.push_back({"coupling", s + "-coupling-place", o.threads, t.place * ms, "ms/LBM step", {}, {}});
      out.push_back({"coupling", s + "-coupling-interpolate", o.threads, t.interpolate * ms, "ms/LBM step", {}, {}});
      out.push_back({"coupling", s + "-coupling-stiffness", o.threads, t.stiffness * ms, "ms/LBM step", {}, {}});
      out.push_back({"coupling", s + "-coupling-deposit", o.threads, t.deposit * ms, "ms/LBM step", {}, {}});
      out.push_back({"coupling", s + "-dem", o.threads, t.dem * ms, "ms/LBM step", {}, {}});
      out.push_back({"coupling", s + "-lbm", o.threads, t.lbm * ms, "ms/LBM step", {}, {}});
      out.push_back({"coupling", s + "-coupling-over-dem", o.threads, t.coupling / t.dem, "ratio (target <= 0.25)", {}, {}});
      out.push_back({"coupling", s + "-other-cpu", o.threads,
                     std::max(0.0, (c1.machine - c0.machine) - (c1.self - c0.self)) / wall,
                     "CPUs used by other processes", {}, {}});
      if (!o.json && rep == 0)
        std::cerr << scheme_name << " kernel " << kw << " d: h = " << kw * kD / kDx << " cells, dt_LBM = " << dt << " s, "
                  << kSub << " DEM sub-steps, " << o.steps << " timed LBM steps, max solid fraction "
                  << cp.last_exchange().max_solid_fraction << ", fluid cells read " << cp.cells_read() << " of "
                  << cp.fluid_cells().n_fluid << "\n";
    }
  }
  return out;
}

}  // namespace

void add_coupling_bench(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("exchange", "LBM-DEM exchange cost per LBM step against the DEM sub-steps (bed of 5940 grains)");
  auto o = std::make_shared<CouplingBenchOptions>();
  cmd->add_option("--kernel-width", o->kernel_width, "Kernel half-widths in grain diameters (default 3 1.5)");
  std::string schemes;
  for (const auto& s : coupling::exchange::exchange_schemes()) schemes += (schemes.empty() ? "" : ", ") + std::string(s.name);
  cmd->add_option("--scheme", o->scheme, "Exchange schemes (" + schemes + "; default all)");
  cmd->add_option("--threads", o->threads, "OpenMP threads of the DEM, the exchange and the LBM (default 1)");
  cmd->add_option("--steps", o->steps, "Timed LBM steps per run (default 20)");
  cmd->add_option("--warmup", o->warmup, "Untimed LBM steps before timing (default 3)");
  cmd->add_option("--repeat", o->repeat, "Runs per setting, to show the spread (default 1)");
  cmd->add_flag("--json", o->json, "Print one JSON array of records");
  cmd->callback([o] {
    if (o->threads < 1 || o->steps < 1 || o->warmup < 0) throw InputError("bench exchange: --threads and --steps must be >= 1, --warmup >= 0");
    for (const auto& s : o->scheme)
      if (!coupling::exchange::find_exchange_scheme(s)) throw InputError("bench exchange: unknown --scheme '" + s + "'");
    for (double w : o->kernel_width)
      if (!(w > 0)) throw InputError("bench exchange: --kernel-width must be > 0");
    print_bench(std::cout, run_coupling_bench(*o), o->json);
  });
}

}  // namespace proppant::app
