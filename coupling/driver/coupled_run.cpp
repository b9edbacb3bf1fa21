#include "coupling/driver/coupled_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "coupling/checkpoint/coupled_state.hpp"
#include "coupling/checkpoint/fluid_state.hpp"
#include "coupling/checkpoint/schedule.hpp"
#include "coupling/dem_materials.hpp"
#include "coupling/format.hpp"
#include "coupling/monitors/monitor_set.hpp"
#include "coupling/particle_output.hpp"
#include "coupling/vtk_io.hpp"
#include "dem/checkpoint.hpp"

namespace proppant::driver {

namespace {

// First grain that is not finite, faster than vmax or outside the grid's box; "" if none.
std::string grain_diagnosis(const dem::DemSystem& dem, const lbm::LabelGrid& g, double vmax) {
  const auto& pd = dem.particles();
  for (std::size_t i = 0; i < pd.size(); ++i) {
    if (pd.parked[i]) continue;
    const auto& x = pd.pos[i];
    const auto& v = pd.vel[i];
    const double speed = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    const bool finite = std::isfinite(x.x) && std::isfinite(x.y) && std::isfinite(x.z) && std::isfinite(speed);
    bool inside = true;
    int c[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      c[a] = finite ? int(std::floor((x[a] - g.origin[a]) / g.dx)) : -1;
      inside &= c[a] >= 0 && c[a] < g.n[a];
    }
    if (finite && speed <= vmax && inside) continue;
    const char* why = !finite ? "is not finite" : speed > vmax ? "is faster than the blow-up speed" : "has left the grid";
    std::string m = format_value("grain id %u (radius %.4g m) %s: position (%.6g, %.6g, %.6g) m, velocity (%.4g, %.4g, %.4g) m/s, "
                        "|v| = %.4g m/s (limit %.4g m/s)", unsigned(pd.id[i]), pd.radius[i], why, x.x, x.y, x.z,
                        v.x, v.y, v.z, speed, vmax);
    if (finite && inside) m += format_value(", in cell (%d, %d, %d)", c[0], c[1], c[2]);
    m += "; a DEM step too large for the contacts (dem.timestep_fraction) or a drag too stiff for the sub-step";
    return m;
  }
  return "";
}

// Outputs and table rows: a failure to write them is a WriteError (exit 5, the last checkpoint
// named), not an internal error.
template <class F>
void writing(F&& f) {
  try {
    f();
  } catch (const checkpoint::CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw checkpoint::WriteError(e.what());
  }
}

template <class Real>
CoupledResult run_impl(const Scene& s, const Units& u, const CoupledOptions& o, const std::string& out_dir,
                       Progress& progress, const RunControl& ctl) {
  namespace fs = std::filesystem;
  CoupledResult r;
  r.out_dir = out_dir;
  lbm::Solver<Real> solver(s.grid, coupled_fluid_config(s, u));
  apply_boundaries(solver, s, u, 0.0);
  solver.initialize_uniform();
  double ramp_end = 0, v_in = 0;
  for (const auto& in : s.inlets) ramp_end = std::max(ramp_end, in.ramp_time), v_in = std::max(v_in, in.velocity);

  DemInputs di = o.dem;
  di.profile = di.profile || o.profile;
  DemAssembly da = build_dem(s, u, di);
  dem::DemSystem& dem = *da.dem;
  r.substeps = da.substeps;
  r.dem_dt = dem.dt();
  if (o.profile) dem.reset_profile();

  std::unique_ptr<CoupledStepper<Real>> stepper;
  auto make_stepper = [&] {
    stepper = std::make_unique<CoupledStepper<Real>>(solver, dem, u, coupler_config(s, da.substeps));
    r.stepper = stepper->description();
    r.coupled = true;
  };

  // Restart (docs/robustness.md): every piece of state from the checkpoint, checked against the
  // case first.
  const std::string ckpt_path = checkpoint::checkpoint_path(out_dir);
  checkpoint::RunCounters cnt;
  std::optional<checkpoint::Reader> rd;
  std::optional<monitors::MonitorResume> mon_resume;
  std::vector<double> saved_alpha;
  if (ctl.restart) {
    rd = checkpoint::Reader::read(ckpt_path);
    rd->require_compatible(checkpoint::make_header(s, u, 0, 0));
    checkpoint::restore_solver(*rd, solver);
    cnt = checkpoint::restore_counters(*rd);
    if (cnt.boundary_time >= 0) apply_boundaries(solver, s, u, cnt.boundary_time);
    auto cs = checkpoint::restore_coupled(*rd, solver.num_fluid_cells());
    try {
      dem::restore_state(dem, rd->section("dem.state"));
    } catch (const std::runtime_error& e) {
      throw checkpoint::CheckpointError(ckpt_path + ": " + e.what());
    }
    saved_alpha = std::move(cs.solid_fraction);
    for (int a = 0; a < 3; ++a) r.momentum_to_particles[a] = cs.momentum[a], r.momentum_to_fluid[a] = cs.momentum[3 + a];
    // The implicit reaction's remainder owed to the fluid is held in the DEM's impulse array.
    for (const auto& m : dem.drag_impulse()) r.momentum_owed_to_fluid[0] -= m.x, r.momentum_owed_to_fluid[1] -= m.y, r.momentum_owed_to_fluid[2] -= m.z;
    r.spinup_time = cs.spinup_time;
    monitors::MonitorResume mr;
    mr.csv_bytes = cnt.monitor_bytes;
    mr.dune_bytes = cs.dune_bytes;
    mr.equilibrium = std::move(cs.equilibrium);
    mon_resume = std::move(mr);
    r.outputs = cnt.outputs;
    r.restart_step = cnt.step;
  }

  // Monitors.
  monitors::MonitorConfig mc;
  mc.segments = s.boxes.empty() ? std::vector<monitors::Segment>{monitors::segment_from_grid(s.grid, "domain")}
                                : monitors::segments_from_boxes(s.boxes, s.voxel_size);
  for (const auto& in : s.inlets) mc.inlet_names.push_back(in.name);
  for (const auto& ot : s.outlets) mc.outlet_names.push_back(ot.name);
  mc.removal_names = da.outlet_names;
  mc.zones.v_rest = 0.03 * std::max(v_in, 1e-3);
  const double d_parcel = size_distribution(s.particles).min_diameter() * s.particles.coarse_graining;
  mc.equilibrium_floor = 2 * d_parcel;
  mc.equilibrium_window = std::min(1.0, 0.25 * s.run.end_time);
  const auto& seg0 = mc.segments.front();
  mc.primary_volume = (seg0.hi[0] - seg0.lo[0]) * (seg0.hi[1] - seg0.lo[1]) * (seg0.hi[2] - seg0.lo[2]);
  mc.inlet_flow_rate = o.inlet_flow_rate;
  std::unique_ptr<monitors::MonitorSet> mon_ptr;
  try {
    mon_ptr = std::make_unique<monitors::MonitorSet>(mc, out_dir, mon_resume ? &*mon_resume : nullptr);
  } catch (const std::runtime_error& e) {
    if (ctl.restart) throw checkpoint::CheckpointError(e.what());
    throw checkpoint::WriteError(e.what());
  }
  monitors::MonitorSet& mon = *mon_ptr;
  monitors::FlowMonitor flow(s.grid, int(s.inlets.size()), int(s.outlets.size()));

  const long long steps = std::llround(std::ceil(s.run.end_time / u.dt() - 1e-9));
  const double out_dt = s.run.output_interval > 0 ? s.run.output_interval : s.run.end_time;
  const double mon_dt = s.run.monitor_interval > 0 ? s.run.monitor_interval : out_dt / 10;
  const long long out_every = std::max(1LL, std::llround(out_dt / u.dt()));
  const long long mon_every = std::max(1LL, std::llround(mon_dt / u.dt()));
  const long long check_every = std::min(mon_every, 50LL);
  const double vmax = o.blowup_speed > 0 ? o.blowup_speed : std::max(1.0, 20 * v_in);

  io::PvdSeries pvd((fs::path(out_dir) / "run.pvd").string());
  if (ctl.restart) writing([&] { pvd.restore(cnt.pvd, cnt.pvd_parts); });
  const bool write_fluid = s.output.fluid, write_grains = s.output.particles;
  auto write_output = [&](double t) {
    const double w0 = progress.wall();
    writing([&] {
      if (write_fluid) {
        auto fields = fluid_fields_si(solver, u);
        const auto sf = stepper ? stepper->solid_fraction() : std::span<const double>{};
        std::vector<double> solid(s.grid.size(), 0.0);
        if (!sf.empty())
          for (std::size_t c = 0; c < sf.size(); ++c) solid[solver.grid_index_of(c)] = sf[c];
        else
          for (const auto& f : fields)
            if (f.name == "epsilon")
              for (std::size_t gi = 0; gi < solid.size(); ++gi) solid[gi] = s.grid.label[gi] == lbm::kFluid ? 1.0 - f.values[gi] : 0.0;
        fields.push_back({"solid_fraction", 1, std::move(solid)});
        const std::string path = (fs::path(out_dir) / format_value("fluid_%06d.vti", r.outputs)).string();
        io::write_vti(path, s.grid.n, s.grid.dx, s.grid.origin, fields);
        pvd.add(t, path, 0);
      }
      if (write_grains) {
        const std::string path = (fs::path(out_dir) / format_value("particles_%06d.vtp", r.outputs)).string();
        write_particles_vtp(path, dem);
        pvd.add(t, path, 1);
      }
    });
    ++r.outputs;
    r.output_s += progress.wall() - w0;
  };
  auto sample = [&](double t, long long step) {
    const double w0 = progress.wall();
    writing([&] { mon.sample(t, step, dem, flow.sample(solver, u)); });
    r.monitor_s += progress.wall() - w0;
  };
  auto status = [&] {
    const auto c = monitors::particle_counts(dem);
    return format_value("inside %llu injected %llu removed %llu", (unsigned long long)c.inside,
               (unsigned long long)c.injected, (unsigned long long)c.removed_total());
  };
  auto finish = [&](long long t) {
    const auto c = monitors::particle_counts(dem);
    r.steps = t;
    r.sim_time = double(t) * u.dt();
    r.injected = c.injected;
    r.inside = c.inside;
    r.removed = c.removed_total();
    r.accounting_exact = c.exact();
    if (stepper) {
      r.times = stepper->times();
      r.max_drag_stiffness = stepper->coupler().total_exchange().max_drag_stiffness;
    }
    r.reaction = s.coupling.reaction;
    if (o.profile) {
      const auto& p = dem.profile();
      r.neighbour_s = p.rebuild;
      r.dem_profiled_s = p.region + p.rebuild + p.other_serial;
    }
    for (std::size_t k = 0; k < mc.segments.size(); ++k) {
      const auto te = mon.equilibrium_time(k);
      r.equilibrium += (k ? "; " : "") + mc.segments[k].name + ": " +
                       (te ? format_value("%.3g s", *te) : std::string("not reached"));
    }
    r.wall_s = progress.wall();
  };

  // Checkpoints when checkpoint/schedule.hpp says so; only a state that passed the checks is saved.
  checkpoint::Schedule ckpt(s.run.checkpoint_interval, u.dt(), ctl.checkpoint_wall_s, steps, progress.wall());
  auto write_checkpoint = [&](long long t) {
    checkpoint::Writer w;
    checkpoint::save_solver(w, solver);
    cnt.step = t;
    cnt.outputs = r.outputs;
    cnt.pvd = pvd.entries();
    cnt.pvd_parts = pvd.parts();
    const auto ms = mon.resume_state();
    cnt.monitor_bytes = ms.csv_bytes;
    checkpoint::save_counters(w, cnt);
    w.add_vector("dem.state", dem::save_state(dem));
    checkpoint::CoupledSections cs;
    const auto sf = stepper->solid_fraction();
    cs.solid_fraction.assign(sf.begin(), sf.end());
    for (int k = 0; k < 3; ++k) cs.momentum[k] = r.momentum_to_particles[k], cs.momentum[3 + k] = r.momentum_to_fluid[k];
    cs.spinup_time = r.spinup_time;
    cs.dune_bytes = ms.dune_bytes;
    cs.equilibrium = ms.equilibrium;
    checkpoint::save_coupled(w, cs);
    w.write(ckpt_path, checkpoint::make_header(s, u, t, double(t) * u.dt()));
    r.checkpoint = ckpt_path;
    r.checkpoint_time = double(t) * u.dt();
    ckpt.written(progress.wall());
  };

  // One-way: the fluid alone, inlets ramped, until its velocity field changes by less than
  // spinup_tol (relative, per 100 steps) or spinup_max; then it is frozen and only the grains move.
  // A restart finds the frozen fluid in the checkpoint.
  if (mode_of(s) == Mode::OneWay) {
    if (!ctl.restart) {
      std::vector<double> prev = solver.grid_fields().velocity;
      long long k = 0;
      const long long kmax = std::max(100LL, std::llround(o.spinup_max / u.dt()));
      for (; k < kmax; ++k) {
        if (double(k) * u.dt() <= ramp_end) {
          cnt.boundary_time = double(k) * u.dt();
          apply_boundaries(solver, s, u, cnt.boundary_time);
        }
        solver.step();
        if ((k + 1) % 100 || double(k + 1) * u.dt() <= ramp_end) continue;
        std::vector<double> cur = solver.grid_fields().velocity;
        double dmax = 0, umax = 0;
        for (std::size_t i = 0; i < cur.size(); ++i) dmax = std::max(dmax, std::abs(cur[i] - prev[i])), umax = std::max(umax, std::abs(cur[i]));
        prev = std::move(cur);
        if (dmax <= o.spinup_tol * umax) { ++k; break; }
      }
      if (const auto d = solver.check(); !d.ok) {
        r.diverged = true;
        r.diagnosis = "fluid spin-up: " + d.message();
        finish(0);
        return r;
      }
      r.spinup_time = double(k) * u.dt();
    }
    ramp_end = -1;  // boundaries stay as converged
  }
  make_stepper();
  if (ctl.restart) {
    // The deposition of the restored grains must give back the saved solid fraction bit for bit
    // (it is a pure function of the positions, summed in particle order); otherwise the particles
    // and the fluid of the file do not belong together.
    stepper->refresh_solid_fraction();
    const auto sf = stepper->solid_fraction();
    std::size_t differ = 0;
    double worst = 0;
    for (std::size_t c = 0; c < sf.size(); ++c)
      if (sf[c] != saved_alpha[c]) ++differ, worst = std::max(worst, std::abs(sf[c] - saved_alpha[c]));
    if (differ)
      throw checkpoint::CheckpointError(ckpt_path + format_value(": the restored particles deposit a solid fraction that differs "
                                                        "from the saved one in %zu cells (by up to %.3g): the particle and "
                                                        "fluid states do not belong together", differ, worst));
  } else {
    sample(0, 0);
    write_output(0);
  }
  for (long long t = cnt.step + 1; t <= steps; ++t) {
    if (double(t - 1) * u.dt() <= ramp_end) {
      cnt.boundary_time = double(t - 1) * u.dt();
      apply_boundaries(solver, s, u, cnt.boundary_time);
    }
    try {
      stepper->step();
    } catch (const std::runtime_error& e) {
      // The DEM refuses to go on with particles that have blown up (dem/neighbor_list.cpp).
      r.diverged = true;
      r.diagnosis = std::string(e.what()) + format_value(" during t = %.6g s (LBM step %lld, dt = %.4g s, %d DEM sub-steps of %.4g s)",
                                                 double(t) * u.dt(), t, u.dt(), da.substeps, dem.dt());
      finish(t - 1);
      return r;
    }
    {
      const auto& ex = stepper->coupler().last_exchange();
      for (int a = 0; a < 3; ++a) r.momentum_to_particles[a] += ex.to_particles[a], r.momentum_to_fluid[a] += ex.to_fluid[a];
      r.momentum_owed_to_fluid = ex.owed_to_fluid;
    }
    r.particle_steps += double(dem.inside()) * da.substeps;
    if (!stepper->fluid_frozen()) r.cell_updates += double(solver.num_fluid_cells());
    const int sig = checkpoint::stop_signal();
    const bool ckpt_due = ckpt.due(t, progress.wall(), sig != 0);
    // Grains every step (a runaway grain must be caught before the next list rebuild sees it),
    // the fluid every check interval and before a checkpoint.
    {
      std::string why = grain_diagnosis(dem, s.grid, vmax);
      if (why.empty() && (t % check_every == 0 || t == steps || ckpt_due))
        if (const auto d = solver.check(); !d.ok) why = "fluid: " + d.message();
      if (!why.empty()) {
        // The explicit fluid-side drag is unstable above a stiffness of 2 (docs/coupling.md 5.4); a
        // fluid made unstable by it may first show as a grain it accelerates. The implicit one is
        // stable for any stiffness: there the figure only describes the bed.
        const auto& ex = stepper->coupler().last_exchange();
        if (ex.drag_stiffness_cell >= 0) {
          const auto ijk = solver.ijk_of(std::size_t(ex.drag_stiffness_cell));
          why += format_value("; largest drag stiffness of the last step %.3g in cell (%d, %d, %d) (reaction %s; an explicit "
                     "reaction is unstable above 2)",
                     ex.max_drag_stiffness, ijk[0], ijk[1], ijk[2], s.coupling.reaction.c_str());
        }
        r.diverged = true;
        r.diagnosis = why + format_value(" at t = %.6g s (LBM step %lld, dt = %.4g s, %d DEM sub-steps of %.4g s, dx = %.4g m)",
                                double(t) * u.dt(), t, u.dt(), da.substeps, dem.dt(), u.dx());
        // Keep every output readable: a last monitor row and output of the state that failed.
        sample(double(t) * u.dt(), t);
        write_output(double(t) * u.dt());
        finish(t);
        return r;
      }
    }
    // No monitor row for a stop by signal, so a resumed run's table equals an uninterrupted one's.
    const bool out_due = t % out_every == 0 || t == steps;
    if (t % mon_every == 0 || out_due) sample(double(t) * u.dt(), t);
    if (out_due || sig) write_output(double(t) * u.dt());
    if (ckpt_due) write_checkpoint(t);
    progress.update(double(t) * u.dt(), status());
    if (sig) {
      r.stop_signal = sig;
      finish(t);
      return r;
    }
  }
  finish(steps);
  progress.finish(r.sim_time, status());
  r.wall_s = progress.wall();
  return r;
}

}  // namespace

CoupledResult run_coupled(const Scene& s, const Units& u, const CoupledOptions& o, const std::string& out_dir,
                          Progress& progress, const RunControl& ctl) {
  if (s.lattice.precision == "single") return run_impl<float>(s, u, o, out_dir, progress, ctl);
  return run_impl<double>(s, u, o, out_dir, progress, ctl);
}

}  // namespace proppant::driver
