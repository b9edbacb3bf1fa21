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

// One run with particles, in the sections of docs/coupled-run.md: assembly, restart from a
// checkpoint, monitors, outputs, the one-way spin-up, the step with its blow-up guard,
// checkpoints and the result. The constructor assembles (and restores) in that order; run()
// advances to the end or to the first stop.
template <class Real>
class CoupledRun {
 public:
  CoupledRun(const Scene& s, const Units& u, const CoupledOptions& o, const std::string& out_dir, Progress& progress,
             const RunControl& ctl);
  CoupledResult run();

 private:
  dem::DemSystem& dem() { return *da_.dem; }
  const dem::DemSystem& dem() const { return *da_.dem; }
  void restore_checkpoint();
  void open_monitors();
  void set_intervals();
  void make_stepper();
  bool spin_up_fluid();
  void check_restored_solid_fraction();
  bool advance(long long t);
  void add_exchange_totals();
  std::string blowup_diagnosis(long long t, bool check_fluid);
  void stop_diverged(long long t, const std::string& why);
  void write_output(double t);
  void sample(double t, long long step);
  std::string status() const;
  void write_checkpoint(long long t);
  void finish(long long t);

  const Scene& s_;
  const Units& u_;
  const CoupledOptions& o_;
  const std::string out_dir_;
  Progress& progress_;
  const RunControl& ctl_;
  CoupledResult r_;
  lbm::Solver<Real> solver_;
  double ramp_end_ = 0, v_in_ = 0;
  DemAssembly da_;
  std::unique_ptr<CoupledStepper<Real>> stepper_;
  // Restart state (docs/robustness.md).
  const std::string ckpt_path_;
  checkpoint::RunCounters cnt_;
  std::optional<monitors::MonitorResume> mon_resume_;
  std::vector<double> saved_alpha_;
  // Monitors and outputs.
  monitors::MonitorConfig mc_;
  std::unique_ptr<monitors::MonitorSet> mon_;
  std::unique_ptr<monitors::FlowMonitor> flow_;
  RunIntervals iv_;
  long long check_every_ = 1;
  double vmax_ = 0;
  io::PvdSeries pvd_;
  std::optional<checkpoint::Schedule> ckpt_;
};

template <class Real>
CoupledRun<Real>::CoupledRun(const Scene& s, const Units& u, const CoupledOptions& o, const std::string& out_dir,
                             Progress& progress, const RunControl& ctl)
    : s_(s),
      u_(u),
      o_(o),
      out_dir_(out_dir),
      progress_(progress),
      ctl_(ctl),
      solver_(s.grid, coupled_fluid_config(s, u)),
      ckpt_path_(checkpoint::checkpoint_path(out_dir)),
      pvd_((std::filesystem::path(out_dir) / "run.pvd").string()) {
  r_.out_dir = out_dir;
  apply_boundaries(solver_, s, u, 0.0);
  solver_.initialize_uniform();
  for (const auto& in : s.inlets) ramp_end_ = std::max(ramp_end_, in.ramp_time), v_in_ = std::max(v_in_, in.velocity);

  DemInputs di = o.dem;
  di.profile = di.profile || o.profile;
  da_ = build_dem(s, u, di);
  r_.substeps = da_.substeps;
  r_.dem_dt = dem().dt();
  if (o.profile) dem().reset_profile();

  if (ctl.restart) restore_checkpoint();
  open_monitors();
  set_intervals();
  if (ctl.restart) writing([&] { pvd_.restore(cnt_.pvd, cnt_.pvd_parts); });
  // Checkpoints when checkpoint/schedule.hpp says so; only a state that passed the checks is saved.
  ckpt_.emplace(s.run.checkpoint_interval, u.dt(), ctl.checkpoint_wall_s, iv_.steps, progress.wall());
}

// Restart (docs/robustness.md): every piece of state from the checkpoint, checked against the
// case first.
template <class Real>
void CoupledRun<Real>::restore_checkpoint() {
  const auto rd = checkpoint::Reader::read(ckpt_path_);
  rd.require_compatible(checkpoint::make_header(s_, u_, 0, 0));
  checkpoint::restore_solver(rd, solver_);
  cnt_ = checkpoint::restore_counters(rd);
  if (cnt_.boundary_time >= 0) apply_boundaries(solver_, s_, u_, cnt_.boundary_time);
  auto cs = checkpoint::restore_coupled(rd, solver_.num_fluid_cells());
  try {
    dem::restore_state(dem(), rd.section("dem.state"));
  } catch (const std::runtime_error& e) {
    throw checkpoint::CheckpointError(ckpt_path_ + ": " + e.what());
  }
  saved_alpha_ = std::move(cs.solid_fraction);
  for (int a = 0; a < 3; ++a) r_.momentum_to_particles[a] = cs.momentum[a], r_.momentum_to_fluid[a] = cs.momentum[3 + a];
  // The implicit reaction's remainder owed to the fluid is held in the DEM's impulse array.
  for (const auto& m : dem().drag_impulse())
    r_.momentum_owed_to_fluid[0] -= m.x, r_.momentum_owed_to_fluid[1] -= m.y, r_.momentum_owed_to_fluid[2] -= m.z;
  r_.spinup_time = cs.spinup_time;
  monitors::MonitorResume mr;
  mr.csv_bytes = cnt_.monitor_bytes;
  mr.dune_bytes = cs.dune_bytes;
  mr.equilibrium = std::move(cs.equilibrium);
  mon_resume_ = std::move(mr);
  r_.outputs = cnt_.outputs;
  r_.restart_step = cnt_.step;
}

// Monitors (docs/coupled-run.md "Monitors"): segments, patch names, the zone and equilibrium
// thresholds; a restart cuts the tables back to their length at the checkpoint.
template <class Real>
void CoupledRun<Real>::open_monitors() {
  mc_.segments = s_.boxes.empty() ? std::vector<monitors::Segment>{monitors::segment_from_grid(s_.grid, "domain")}
                                  : monitors::segments_from_boxes(s_.boxes, s_.voxel_size);
  for (const auto& in : s_.inlets) mc_.inlet_names.push_back(in.name);
  for (const auto& ot : s_.outlets) mc_.outlet_names.push_back(ot.name);
  mc_.removal_names = da_.outlet_names;
  mc_.zones.v_rest = 0.03 * std::max(v_in_, 1e-3);
  const double d_parcel = size_distribution(s_.particles).min_diameter() * s_.particles.coarse_graining;
  mc_.equilibrium_floor = 2 * d_parcel;
  mc_.equilibrium_window = std::min(1.0, 0.25 * s_.run.end_time);
  const auto& seg0 = mc_.segments.front();
  mc_.primary_volume = (seg0.hi[0] - seg0.lo[0]) * (seg0.hi[1] - seg0.lo[1]) * (seg0.hi[2] - seg0.lo[2]);
  mc_.inlet_flow_rate = o_.inlet_flow_rate;
  try {
    mon_ = std::make_unique<monitors::MonitorSet>(mc_, out_dir_, mon_resume_ ? &*mon_resume_ : nullptr);
  } catch (const std::runtime_error& e) {
    if (ctl_.restart) throw checkpoint::CheckpointError(e.what());
    throw checkpoint::WriteError(e.what());
  }
  flow_ = std::make_unique<monitors::FlowMonitor>(s_.grid, int(s_.inlets.size()), int(s_.outlets.size()));
}

// Steps of the run, of the output, monitor and check intervals, and the blow-up speed
// (docs/coupled-run.md "Blow-up").
template <class Real>
void CoupledRun<Real>::set_intervals() {
  iv_ = run_intervals(s_, u_);
  check_every_ = std::min(iv_.mon_every, 50LL);
  vmax_ = o_.blowup_speed > 0 ? o_.blowup_speed : std::max(1.0, 20 * v_in_);
}

template <class Real>
void CoupledRun<Real>::make_stepper() {
  stepper_ = std::make_unique<CoupledStepper<Real>>(solver_, dem(), u_, coupler_config(s_, da_.substeps));
  r_.stepper = stepper_->description();
  r_.coupled = true;
}

// One-way: the fluid alone, inlets ramped, until its velocity field changes by less than
// spinup_tol (relative, per 100 steps) or spinup_max; then it is frozen and only the grains move.
// A restart finds the frozen fluid in the checkpoint. False: the fluid diverged (result finished).
template <class Real>
bool CoupledRun<Real>::spin_up_fluid() {
  if (!ctl_.restart) {
    std::vector<double> prev = solver_.grid_fields().velocity;
    long long k = 0;
    const long long kmax = std::max(100LL, std::llround(o_.spinup_max / u_.dt()));
    for (; k < kmax; ++k) {
      ramp_boundaries(solver_, s_, u_, k, ramp_end_, cnt_.boundary_time);
      solver_.step();
      if ((k + 1) % 100 || double(k + 1) * u_.dt() <= ramp_end_) continue;
      std::vector<double> cur = solver_.grid_fields().velocity;
      double dmax = 0, umax = 0;
      for (std::size_t i = 0; i < cur.size(); ++i) dmax = std::max(dmax, std::abs(cur[i] - prev[i])), umax = std::max(umax, std::abs(cur[i]));
      prev = std::move(cur);
      if (dmax <= o_.spinup_tol * umax) { ++k; break; }
    }
    if (const auto d = solver_.check(lbm::Solver<Real>::TauRange::on_failure); !d.ok) {
      r_.diverged = true;
      r_.diagnosis = "fluid spin-up: " + d.message();
      finish(0);
      return false;
    }
    r_.spinup_time = double(k) * u_.dt();
  }
  ramp_end_ = -1;  // boundaries stay as converged
  return true;
}

// The deposition of the restored grains must give back the saved solid fraction bit for bit (it
// is a pure function of the positions, summed in particle order); otherwise the particles and the
// fluid of the file do not belong together.
template <class Real>
void CoupledRun<Real>::check_restored_solid_fraction() {
  stepper_->refresh_solid_fraction();
  const auto sf = stepper_->solid_fraction();
  std::size_t differ = 0;
  double worst = 0;
  for (std::size_t c = 0; c < sf.size(); ++c)
    if (sf[c] != saved_alpha_[c]) ++differ, worst = std::max(worst, std::abs(sf[c] - saved_alpha_[c]));
  if (differ)
    throw checkpoint::CheckpointError(ckpt_path_ + format_value(": the restored particles deposit a solid fraction that differs "
                                                                "from the saved one in %zu cells (by up to %.3g): the particle and "
                                                                "fluid states do not belong together", differ, worst));
}

template <class Real>
CoupledResult CoupledRun<Real>::run() {
  if (mode_of(s_) == Mode::OneWay && !spin_up_fluid()) return r_;
  make_stepper();
  if (ctl_.restart) {
    check_restored_solid_fraction();
  } else {
    sample(0, 0);
    write_output(0);
  }
  for (long long t = cnt_.step + 1; t <= iv_.steps; ++t)
    if (!advance(t)) return r_;
  finish(iv_.steps);
  progress_.finish(r_.sim_time, status());
  r_.wall_s = progress_.wall();
  return r_;
}

// The step (docs/coupling.md 5.1) and what follows it: the blow-up guard, monitor rows, outputs,
// a checkpoint, a stop by signal. False: the run stops at step t (result finished).
template <class Real>
bool CoupledRun<Real>::advance(long long t) {
  ramp_boundaries(solver_, s_, u_, t - 1, ramp_end_, cnt_.boundary_time);
  try {
    stepper_->step();
  } catch (const std::runtime_error& e) {
    // The DEM refuses to go on with particles that have blown up (dem/neighbor_list.cpp).
    r_.diverged = true;
    r_.diagnosis = std::string(e.what()) + format_value(" during t = %.6g s (LBM step %lld, dt = %.4g s, %d DEM sub-steps of %.4g s)",
                                                        double(t) * u_.dt(), t, u_.dt(), da_.substeps, dem().dt());
    finish(t - 1);
    return false;
  }
  add_exchange_totals();
  r_.particle_steps += double(dem().inside()) * da_.substeps;
  if (!stepper_->fluid_frozen()) r_.cell_updates += double(solver_.num_fluid_cells());
  const int sig = checkpoint::stop_signal();
  const bool ckpt_due = ckpt_->due(t, progress_.wall(), sig != 0);
  if (const std::string why = blowup_diagnosis(t, t % check_every_ == 0 || t == iv_.steps || ckpt_due); !why.empty()) {
    stop_diverged(t, why);
    return false;
  }
  // No monitor row for a stop by signal, so a resumed run's table equals an uninterrupted one's.
  const bool out_due = t % iv_.out_every == 0 || t == iv_.steps;
  if (t % iv_.mon_every == 0 || out_due) sample(double(t) * u_.dt(), t);
  if (out_due || sig) write_output(double(t) * u_.dt());
  if (ckpt_due) write_checkpoint(t);
  progress_.update(double(t) * u_.dt(), status());
  if (sig) {
    r_.stop_signal = sig;
    finish(t);
    return false;
  }
  return true;
}

// Momentum exchanged in the last step, summed over the run (CoupledResult).
template <class Real>
void CoupledRun<Real>::add_exchange_totals() {
  const auto& ex = stepper_->coupler().last_exchange();
  for (int a = 0; a < 3; ++a) r_.momentum_to_particles[a] += ex.to_particles[a], r_.momentum_to_fluid[a] += ex.to_fluid[a];
  r_.momentum_owed_to_fluid = ex.owed_to_fluid;
}

// Grains every step (a runaway grain must be caught before the next list rebuild sees it), the
// fluid when check_fluid (every check interval and before a checkpoint). "" if all is well.
template <class Real>
std::string CoupledRun<Real>::blowup_diagnosis(long long t, bool check_fluid) {
  std::string why = grain_diagnosis(dem(), s_.grid, vmax_);
  if (why.empty() && check_fluid)
    if (const auto d = solver_.check(lbm::Solver<Real>::TauRange::on_failure); !d.ok) why = "fluid: " + d.message();
  if (why.empty()) return why;
  // The explicit fluid-side drag is unstable above a stiffness of 2 (docs/coupling.md 5.4); a
  // fluid made unstable by it may first show as a grain it accelerates. The implicit one is
  // stable for any stiffness: there the figure only describes the bed.
  const auto& ex = stepper_->coupler().last_exchange();
  if (ex.drag_stiffness_cell >= 0) {
    const auto ijk = solver_.ijk_of(std::size_t(ex.drag_stiffness_cell));
    why += format_value("; largest drag stiffness of the last step %.3g in cell (%d, %d, %d) (reaction %s; an explicit "
                        "reaction is unstable above 2)",
                        ex.max_drag_stiffness, ijk[0], ijk[1], ijk[2], s_.coupling.reaction.c_str());
  }
  return why + format_value(" at t = %.6g s (LBM step %lld, dt = %.4g s, %d DEM sub-steps of %.4g s, dx = %.4g m)",
                            double(t) * u_.dt(), t, u_.dt(), da_.substeps, dem().dt(), u_.dx());
}

// The stop on a blow-up keeps every output readable: a last monitor row and output of the state
// that failed.
template <class Real>
void CoupledRun<Real>::stop_diverged(long long t, const std::string& why) {
  r_.diverged = true;
  r_.diagnosis = why;
  sample(double(t) * u_.dt(), t);
  write_output(double(t) * u_.dt());
  finish(t);
}

// One output (docs/coupled-run.md "Outputs"): the fluid .vti with the coupler's solid fraction
// (part 0) and the particle .vtp (part 1) in run.pvd.
template <class Real>
void CoupledRun<Real>::write_output(double t) {
  namespace fs = std::filesystem;
  const double w0 = progress_.wall();
  writing([&] {
    if (s_.output.fluid) {
      auto fields = fluid_fields_si(solver_, u_);
      const auto sf = stepper_ ? stepper_->solid_fraction() : std::span<const double>{};
      std::vector<double> solid(s_.grid.size(), 0.0);
      if (!sf.empty())
        for (std::size_t c = 0; c < sf.size(); ++c) solid[solver_.grid_index_of(c)] = sf[c];
      else
        for (const auto& f : fields)
          if (f.name == "epsilon")
            for (std::size_t gi = 0; gi < solid.size(); ++gi) solid[gi] = s_.grid.label[gi] == lbm::kFluid ? 1.0 - f.values[gi] : 0.0;
      fields.push_back({"solid_fraction", 1, std::move(solid)});
      const std::string path = (fs::path(out_dir_) / format_value("fluid_%06d.vti", r_.outputs)).string();
      io::write_vti(path, s_.grid.n, s_.grid.dx, s_.grid.origin, fields);
      pvd_.add(t, path, 0);
    }
    if (s_.output.particles) {
      const std::string path = (fs::path(out_dir_) / format_value("particles_%06d.vtp", r_.outputs)).string();
      write_particles_vtp(path, dem());
      pvd_.add(t, path, 1);
    }
  });
  ++r_.outputs;
  r_.output_s += progress_.wall() - w0;
}

template <class Real>
void CoupledRun<Real>::sample(double t, long long step) {
  const double w0 = progress_.wall();
  writing([&] { mon_->sample(t, step, dem(), flow_->sample(solver_, u_)); });
  r_.monitor_s += progress_.wall() - w0;
}

template <class Real>
std::string CoupledRun<Real>::status() const {
  const auto c = monitors::particle_counts(dem());
  return format_value("inside %llu injected %llu removed %llu", (unsigned long long)c.inside,
                      (unsigned long long)c.injected, (unsigned long long)c.removed_total());
}

// Checkpoint (docs/robustness.md): the solver, the counters and the .pvd series, the DEM state,
// the coupler's solid fraction, the exchange totals and the monitors' accumulators.
template <class Real>
void CoupledRun<Real>::write_checkpoint(long long t) {
  checkpoint::Writer w;
  checkpoint::save_solver(w, solver_);
  cnt_.step = t;
  cnt_.outputs = r_.outputs;
  cnt_.pvd = pvd_.entries();
  cnt_.pvd_parts = pvd_.parts();
  const auto ms = mon_->resume_state();
  cnt_.monitor_bytes = ms.csv_bytes;
  checkpoint::save_counters(w, cnt_);
  w.add_vector("dem.state", dem::save_state(dem()));
  checkpoint::CoupledSections cs;
  const auto sf = stepper_->solid_fraction();
  cs.solid_fraction.assign(sf.begin(), sf.end());
  for (int k = 0; k < 3; ++k) cs.momentum[k] = r_.momentum_to_particles[k], cs.momentum[3 + k] = r_.momentum_to_fluid[k];
  cs.spinup_time = r_.spinup_time;
  cs.dune_bytes = ms.dune_bytes;
  cs.equilibrium = ms.equilibrium;
  checkpoint::save_coupled(w, cs);
  w.write(ckpt_path_, checkpoint::make_header(s_, u_, t, double(t) * u_.dt()));
  r_.checkpoint = ckpt_path_;
  r_.checkpoint_time = double(t) * u_.dt();
  ckpt_->written(progress_.wall());
}

// The result at step t: counts, the stepper's clocks and drag stiffness, the DEM phase clocks,
// the equilibrium time of each segment.
template <class Real>
void CoupledRun<Real>::finish(long long t) {
  const auto c = monitors::particle_counts(dem());
  r_.steps = t;
  r_.sim_time = double(t) * u_.dt();
  r_.injected = c.injected;
  r_.inside = c.inside;
  r_.removed = c.removed_total();
  r_.accounting_exact = c.exact();
  if (stepper_) {
    r_.times = stepper_->times();
    r_.max_drag_stiffness = stepper_->coupler().total_exchange().max_drag_stiffness;
  }
  r_.reaction = s_.coupling.reaction;
  if (o_.profile) {
    const auto& p = dem().profile();
    r_.neighbour_s = p.rebuild;
    r_.dem_profiled_s = p.region + p.rebuild + p.other_serial;
  }
  for (std::size_t k = 0; k < mc_.segments.size(); ++k) {
    const auto te = mon_->equilibrium_time(k);
    r_.equilibrium += (k ? "; " : "") + mc_.segments[k].name + ": " +
                      (te ? format_value("%.3g s", *te) : std::string("not reached"));
  }
  r_.wall_s = progress_.wall();
}

}  // namespace

CoupledResult run_coupled(const Scene& s, const Units& u, const CoupledOptions& o, const std::string& out_dir,
                          Progress& progress, const RunControl& ctl) {
  if (s.lattice.precision == "single") return CoupledRun<float>(s, u, o, out_dir, progress, ctl).run();
  return CoupledRun<double>(s, u, o, out_dir, progress, ctl).run();
}

}  // namespace proppant::driver
