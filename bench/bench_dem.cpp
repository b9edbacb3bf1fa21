// `proppant bench dem [--particles N] [--threads N] [--steps N] [--json]`: particle-steps per
// second while N particles of the thesis sand (0.65 mm, Hertz-Mindlin + EDEM rolling friction,
// dt = 0.2 Rayleigh time) settle in the 0.2 x 0.1 m x 8 mm slot, and the memory per particle.
// The scene is verify/dem/scenes.hpp's SlotScene; --write-liggghts DIR writes the same initial state
// for LIGGGHTS (bench/liggghts/run.sh compares the two from one run).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <sys/resource.h>
#include <unistd.h>
#include <iostream>
#include <omp.h>

#include "bench/liggghts_io.hpp"
#include "coupling/app/errors.hpp"
#include "verify/report.hpp"
#include "verify/dem/scenes.hpp"
#include "dem/timestep.hpp"
#include "verify/dem/verification_bed.hpp"

namespace proppant::app {

namespace {

struct DemBenchOptions {
  std::vector<std::size_t> particles{20000, 100000};
  std::vector<int> threads{1, 2};
  int steps = 0;          // 0: 4e7 particle-steps per run, at least 200 steps
  int warmup = 200;
  int repeat = 1;
  bool json = false;
  bool profile = false;
  std::string liggghts_dir;
  std::string scene = "settle";
  std::string measure;
};

// --scene bed|heap|heap-mur0|heap-rough: write that verification scene for LIGGGHTS, or
// measure a LIGGGHTS dump of it, with the code `proppant verify` uses (verify/dem/verification_bed.hpp).
void slot_scene_io(const DemBenchOptions& o) {
  dem::SlotVariant v;
  if (!dem::parse_variant(o.scene, v))
    throw InputError("bench dem: unknown --scene '" + o.scene + "' (settle, bed, heap, heap-mur0, heap-rough)");
  const std::size_t n = o.particles.front();
  const auto s = dem::variant_scene(v, n);
  const auto table = dem::variant_materials(v);
  if (!o.measure.empty()) {
    std::vector<dem::Vec3> x;
    std::vector<double> r;
    std::string err;
    if (!dem::read_liggghts_dump(o.measure, x, r, err)) throw InputError("bench dem: " + err);
    if (v == dem::SlotVariant::bed) {
      const auto m = dem::measure_bed(x, r, s);
      std::cout << "solid_fraction " << m.solid_fraction << "\nbed_height " << m.height << "\n";
    } else {
      const auto m = dem::measure_heap(x, r, s);
      std::cout << "angle " << m.angle << "\nangle_left " << m.angle_left << "\nangle_right "
                << m.angle_right << "\npeak " << m.peak << "\n";
    }
    return;
  }
  dem::DemConfig cfg;
  cfg.dt = dem::auto_timestep(table, 0.5 * s.diameter, 0.0).dt_rayleigh;
  auto sys = dem::make_slot_system(s, table, cfg);
  const std::string path = o.liggghts_dir + "/data_" + o.scene + ".settle";
  dem::write_liggghts_data(sys, s, path);
  std::cout << "data=" << path << " dt=" << cfg.dt << " skin=" << 0.2 * s.diameter
            << " steps=" << static_cast<long>(dem::variant_end_time(v) / cfg.dt)
            << " mu=" << table.with_wall(0).mu_s << " mur=" << table.with_wall(0).mu_r << "\n";
}

// --profile: where the wall time of a run went, per thread (ms per step), to stderr.
void print_profile(const dem::PhaseProfile& p, std::size_t n, int threads, int steps, double wall) {
  const double ms = 1e3 / steps;
  std::fprintf(stderr, "profile n = %zu, %d thread(s): %.3f ms/step wall; %llu regions, %llu serial steps\n",
               n, threads, wall * ms, static_cast<unsigned long long>(p.regions),
               static_cast<unsigned long long>(p.serial_steps));
  std::fprintf(stderr, "  in regions %.3f, rebuild %.3f (lists %.3f), other serial %.3f ms/step\n",
               p.region * ms, p.rebuild * ms, p.rebuild_lists * ms, p.other_serial * ms);
  for (std::size_t k = 0; k < p.threads.size(); ++k) {
    const auto& t = p.threads[k];
    std::fprintf(stderr, "  thread %zu: drift %.3f + wait %.3f, forces %.3f + wait %.3f ms/step, %.1f chunks/step\n",
                 k, t.drift * ms, t.drift_wait * ms, t.force * ms, t.force_wait * ms,
                 static_cast<double>(t.chunks) / steps);
  }
}

dem::MaterialTable thesis_table() {
  return dem::MaterialTable({dem::thesis_sand()}, dem::thesis_wall());
}

std::vector<BenchRecord> run_dem_bench(const DemBenchOptions& o) {
  std::vector<BenchRecord> out;
  const auto table = thesis_table();
  const auto ts = dem::auto_timestep(table, 0.325e-3, 0.0);  // Rayleigh rule only, as LIGGGHTS
  for (std::size_t n : o.particles) {
    dem::SlotScene scene;
    scene.particles = n;
    const int steps = o.steps > 0 ? o.steps : std::max(200, static_cast<int>(4e7 / n));
    if (!o.liggghts_dir.empty()) {
      dem::DemConfig cfg;
      cfg.dt = ts.dt_rayleigh;
      auto sys = dem::make_slot_system(scene, table, cfg);
      const std::string path = o.liggghts_dir + "/data_" + std::to_string(n) + ".settle";
      dem::write_liggghts_data(sys, scene, path);
      std::cerr << "wrote " << path << " (dt = " << cfg.dt << " s, skin = " << 0.2 * scene.diameter
                << " m, warmup " << o.warmup << " + " << steps << " steps)\n";
    }
    for (int t : o.threads) {
      for (int rep = 0; rep < o.repeat; ++rep) {
        dem::DemConfig cfg;
        cfg.dt = ts.dt_rayleigh;
        cfg.threads = t;
        cfg.profile = o.profile;
        auto sys = dem::make_slot_system(scene, table, cfg);
        sys.run(static_cast<std::uint64_t>(o.warmup));
        const auto rebuilds0 = sys.counters().rebuilds;
        sys.reset_profile();
        const CpuClock c0 = CpuClock::now();
        const double wall = time_call([&] { sys.run(static_cast<std::uint64_t>(steps)); });
        const CpuClock c1 = CpuClock::now();
        if (o.profile) print_profile(sys.profile(), n, t, steps, wall);
        const double ps = static_cast<double>(n) * steps / wall;
        const std::string v = "settle-slot-" + std::to_string(n);
        out.push_back({"dem", v, t, ps, "particle-steps/s", {}, {}});
        out.push_back({"dem", v + "-other-cpu", t,
                       std::max(0.0, (c1.machine - c0.machine) - (c1.self - c0.self)) / wall,
                       "CPUs used by other processes", {}, {}});
        if (rep == 0 && t == o.threads.front()) {
          out.push_back({"dem", v + "-memory", t,
                         static_cast<double>(sys.bytes()) / static_cast<double>(n),
                         "bytes/particle", {}, {}});
          if (!o.json)
            std::cerr << "n = " << n << ": dt = " << cfg.dt << " s, " << steps << " steps, "
                      << sys.counters().rebuilds - rebuilds0 << " rebuilds, "
                      << sys.counters().pair_contacts << " pair + " << sys.counters().wall_contacts
                      << " wall contacts at the end\n";
        }
      }
    }
  }
  return out;
}

}  // namespace

void add_dem_bench(CLI::App& bench) {
  auto* cmd = bench.add_subcommand("dem", "DEM particle-steps/s settling thesis sand in the slot");
  auto o = std::make_shared<DemBenchOptions>();
  cmd->add_option("--particles", o->particles, "Particle counts (default 20000 100000)");
  cmd->add_option("--threads", o->threads, "OpenMP thread counts (default 1 2)");
  cmd->add_option("--steps", o->steps, "Timed steps per run (default: 4e7 particle-steps)");
  cmd->add_option("--warmup", o->warmup, "Untimed steps before timing (default 200)");
  cmd->add_option("--repeat", o->repeat, "Runs per setting, to show the spread (default 1)");
  cmd->add_flag("--json", o->json, "Print one JSON array of records");
  cmd->add_flag("--profile", o->profile, "Print the wall time per step of each phase and thread (stderr)");
  cmd->add_option("--write-liggghts", o->liggghts_dir, "Also write the initial states as LIGGGHTS data files into DIR");
  cmd->add_option("--scene", o->scene, "settle (the benchmark) or a verification scene for --write-liggghts / --measure: bed, heap, heap-mur0, heap-rough");
  cmd->add_option("--measure", o->measure, "Measure a LIGGGHTS dump of --scene (bed: solid fraction, height; heap: angle of repose)");
  cmd->callback([o] {
    if (o->scene != "settle") {
      if (o->liggghts_dir.empty() && o->measure.empty())
        throw InputError("bench dem: --scene " + o->scene + " needs --write-liggghts DIR or --measure FILE");
      slot_scene_io(*o);
      return;
    }
    for (int t : o->threads)
      if (t < 1) throw InputError("bench dem: --threads must be >= 1");
    print_bench(std::cout, run_dem_bench(*o), o->json);
  });
}

}  // namespace proppant::app
