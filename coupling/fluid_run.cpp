#include "coupling/fluid_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "coupling/checkpoint/schedule.hpp"
#include "coupling/dimensionless.hpp"
#include "coupling/driver/patches.hpp"
#include "coupling/format.hpp"
#include "coupling/vtk_io.hpp"
#include "lbm/d3q19.hpp"
#include "lbm/collision_table.hpp"

namespace proppant {

namespace {

// Mass the velocity bounce-back injects through one inlet voxel per unit normal velocity: the
// momentum term 6 w_q c_q.u over the voxel's links into fluid. A voxel with all five links gives
// exactly 1 (one face); at the patch's edges the diagonal links into the walls are missing, so
// an uncorrected plug delivers ~5% less than its nominal flow rate on an 8 x 50 cell patch.
double injected_per_unit_velocity(const lbm::LabelGrid& g, const std::array<int, 3>& v,
                                  const std::array<int, 3>& normal) {
  double s = 0;
  for (int q = 1; q < lbm::kQ; ++q) {
    const auto& c = lbm::kC[q];
    const int cn = c[0] * normal[0] + c[1] * normal[1] + c[2] * normal[2];
    if (cn <= 0) continue;
    const int a = v[0] + c[0], b = v[1] + c[1], d = v[2] + c[2];
    if (g.inside(a, b, d) && g.at(a, b, d) == lbm::kFluid) s += 6.0 * lbm::kW[q] * cn;
  }
  return s;
}

}  // namespace

lbm::SolverConfig fluid_config(const Scene& s, const Units& u) {
  lbm::SolverConfig c;
  const auto op = lbm::collision_from_name(s.lattice.collision);
  if (!op) throw std::invalid_argument("fluid_config: unknown collision operator '" + s.lattice.collision + "'");
  c.collision = *op;
  c.trt_magic = s.lattice.trt_magic;
  c.smagorinsky = s.lattice.smagorinsky;
  c.qr = s.lattice.qr;
  c.bulk_relaxation = s.lattice.bulk_relaxation;
  c.outlet = s.lattice.outlet == "extrapolation" ? lbm::OutletScheme::NonEquilibriumExtrapolation
                                                 : lbm::OutletScheme::AntiBounceBack;
  if (s.fluid.power_law && s.fluid.flow_index != 1.0) {
    c.power_law = true;
    c.power_law_params.k = u.consistency_to_lattice(s.fluid.consistency, s.fluid.flow_index);
    c.power_law_params.n = s.fluid.flow_index;
    c.power_law_params.nu_min = u.dynamic_viscosity_to_lattice(s.fluid.mu_min);
    c.power_law_params.nu_max = u.dynamic_viscosity_to_lattice(s.fluid.mu_max);
  } else {
    // n = 1 is Newtonian: no shear-rate work at all (docs/physics.md section 2.5).
    const double mu = s.fluid.power_law ? std::clamp(s.fluid.consistency, s.fluid.mu_min, s.fluid.mu_max) : s.fluid.viscosity;
    c.tau = u.tau_of_viscosity(mu);
  }
  return c;
}

double ramp_factor(double t, double ramp_time) {
  if (t >= ramp_time) return 1.0;
  return 0.5 * (1.0 - std::cos(std::numbers::pi * t / ramp_time));
}

template <class Real>
void apply_boundaries(lbm::Solver<Real>& solver, const Scene& s, const Units& u, double t) {
  const auto& g = s.grid;
  const double n = s.fluid.power_law ? s.fluid.flow_index : 1.0;
  for (std::size_t k = 0; k < s.inlets.size(); ++k) {
    const auto pg = driver::find_patch(g, lbm::inlet_label(int(k)));
    const double ul = u.velocity_to_lattice(s.inlets[k].velocity) * ramp_factor(t, s.inlets[k].ramp_time);
    const int axis = pg.axis;
    const double sign = pg.normal[axis];
    // Shape of the profile per voxel: plug, or the developed power law across the thin
    // transverse axis (the aperture), plug along the other.
    const bool plug = s.inlets[k].profile == "plug";
    const auto& lo = pg.lo;
    const auto& hi = pg.hi;
    const int t1 = (axis + 1) % 3, t2 = (axis + 2) % 3;
    const int thin = (hi[t1] - lo[t1]) <= (hi[t2] - lo[t2]) ? t1 : t2;
    const double e = hi[thin] - lo[thin] + 1, centre = 0.5 * (lo[thin] + hi[thin]);
    auto shape = [&](int c_thin) { return plug ? 1.0 : power_law_profile_shape((c_thin - centre) / e, n); };
    // Scale so that the injected volume flow equals velocity x patch area exactly.
    double injected = 0;
    for (const auto& v : pg.voxels) injected += shape(v[thin]) * injected_per_unit_velocity(g, v, pg.normal);
    const double scale = ul * double(pg.voxels.size()) / injected;
    solver.set_inlet_profile(int(k), [&](int i, int j, int kk) {
      const int c[3] = {i, j, kk};
      lbm::Vec3 w{0, 0, 0};
      w[axis] = sign * scale * shape(c[thin]);
      return w;
    });
  }
  for (std::size_t k = 0; k < s.outlets.size(); ++k)
    solver.set_outlet_density(int(k), u.density_from_gauge_pressure(s.outlets[k].pressure));
}

template void apply_boundaries(lbm::Solver<double>&, const Scene&, const Units&, double);
template void apply_boundaries(lbm::Solver<float>&, const Scene&, const Units&, double);

template <class Real>
void ramp_boundaries(lbm::Solver<Real>& solver, const Scene& s, const Units& u, long long from_step, double ramp_end,
                     double& boundary_time) {
  if (double(from_step) * u.dt() > ramp_end) return;
  boundary_time = double(from_step) * u.dt();
  apply_boundaries(solver, s, u, boundary_time);
}

template void ramp_boundaries(lbm::Solver<double>&, const Scene&, const Units&, long long, double, double&);
template void ramp_boundaries(lbm::Solver<float>&, const Scene&, const Units&, long long, double, double&);

template <class Real>
std::vector<io::Field> fluid_fields_si(const lbm::Solver<Real>& solver, const Units& u) {
  // Scaled in place and moved into the fields (an initializer list would copy every array):
  // each array spans the whole grid, 8.8 M voxels for the thesis T.
  auto f = solver.grid_fields();
  auto scaled = [](std::vector<double>& v, auto fn) -> std::vector<double>&& {
    for (auto& x : v) x = fn(x);
    return std::move(v);
  };
  std::vector<io::Field> out;
  out.reserve(6);
  out.push_back({"velocity", 3, scaled(f.velocity, [&](double x) { return u.velocity_to_si(x); })});
  out.push_back({"pressure", 1, scaled(f.pressure, [&](double x) { return u.pressure_to_si(x); })});
  out.push_back({"viscosity", 1, scaled(f.viscosity, [&](double x) { return u.dynamic_viscosity_to_si(x); })});
  out.push_back({"shear_rate", 1, scaled(f.shear_rate, [&](double x) { return u.shear_rate_to_si(x); })});
  out.push_back({"epsilon", 1, std::move(f.epsilon)});
  out.push_back({"labels", 1, std::move(f.label)});
  return out;
}

template std::vector<io::Field> fluid_fields_si(const lbm::Solver<double>&, const Units&);
template std::vector<io::Field> fluid_fields_si(const lbm::Solver<float>&, const Units&);

RunIntervals run_intervals(const Scene& s, const Units& u) {
  RunIntervals iv;
  iv.steps = std::llround(std::ceil(s.run.end_time / u.dt() - 1e-9));
  const double out_dt = s.run.output_interval > 0 ? s.run.output_interval : s.run.end_time;
  const double mon_dt = s.run.monitor_interval > 0 ? s.run.monitor_interval : out_dt / 10;
  iv.out_every = std::max(1LL, std::llround(out_dt / u.dt()));
  iv.mon_every = std::max(1LL, std::llround(mon_dt / u.dt()));
  return iv;
}

namespace {

// One fluid-only run: assembly, restart from a checkpoint, the monitor table, outputs, the
// step with its divergence guard, checkpoints. The constructor assembles (and restores); run()
// advances to the end or to the first stop.
template <class Real>
class FluidRun {
 public:
  FluidRun(const Scene& s, const Units& u, const std::string& out_dir, Progress& progress, const RunControl& ctl);
  RunResult run();

 private:
  void restore_checkpoint();
  void open_monitor_table();
  bool advance(long long t);
  void stop(long long t);
  void write_output(long long t);
  double mean_pressure(const driver::Patch& pg) const;
  void write_monitor(long long t);
  void write_checkpoint(long long t);

  const Scene& s_;
  const Units& u_;
  const std::string out_dir_;
  Progress& progress_;
  const RunControl& ctl_;
  lbm::Solver<Real> solver_;
  double ramp_end_ = 0;
  std::vector<driver::Patch> in_pg_, out_pg_;
  RunIntervals iv_;
  long long check_every_;
  io::PvdSeries pvd_;
  const std::string mon_path_;
  RunResult r_;
  checkpoint::RunCounters cnt_;
  const std::string ckpt_path_;
  std::ofstream mon_;
  const double flow_si_;  // lattice mass per step -> m^3/s (rho_lat ~ 1)
  std::optional<checkpoint::Schedule> ckpt_;
};

template <class Real>
FluidRun<Real>::FluidRun(const Scene& s, const Units& u, const std::string& out_dir, Progress& progress,
                         const RunControl& ctl)
    : s_(s),
      u_(u),
      out_dir_(out_dir),
      progress_(progress),
      ctl_(ctl),
      solver_(s.grid, fluid_config(s, u)),
      iv_(run_intervals(s, u)),
      check_every_(std::min(iv_.mon_every, 200LL)),
      pvd_((std::filesystem::path(out_dir) / "fluid.pvd").string()),
      mon_path_((std::filesystem::path(out_dir) / "monitors.csv").string()),
      ckpt_path_(checkpoint::checkpoint_path(out_dir)),
      flow_si_(u.dx() * u.dx() * u.dx() / u.dt()) {
  apply_boundaries(solver_, s, u, 0.0);
  solver_.initialize_uniform();
  for (const auto& in : s.inlets) ramp_end_ = std::max(ramp_end_, in.ramp_time);
  for (std::size_t k = 0; k < s.inlets.size(); ++k) in_pg_.push_back(driver::find_patch(s.grid, lbm::inlet_label(int(k))));
  for (std::size_t k = 0; k < s.outlets.size(); ++k) out_pg_.push_back(driver::find_patch(s.grid, lbm::outlet_label(int(k))));
  if (ctl.restart) restore_checkpoint();
  open_monitor_table();
  // Checkpoints when checkpoint/schedule.hpp says so; only a state that passed the checks is saved.
  ckpt_.emplace(s.run.checkpoint_interval, u.dt(), ctl.checkpoint_wall_s, iv_.steps, progress.wall());
}

// Restart: solver arrays and counters from the checkpoint; the monitor table is cut back to its
// length at the checkpoint (rows a killed run wrote after it go) and appended to.
template <class Real>
void FluidRun<Real>::restore_checkpoint() {
  namespace fs = std::filesystem;
  const auto rd = checkpoint::Reader::read(ckpt_path_);
  rd.require_compatible(checkpoint::make_header(s_, u_, 0, 0));
  checkpoint::restore_solver(rd, solver_);
  cnt_ = checkpoint::restore_counters(rd);
  if (cnt_.boundary_time >= 0) apply_boundaries(solver_, s_, u_, cnt_.boundary_time);
  std::error_code ec;
  const auto have = fs::file_size(mon_path_, ec);
  if (ec || have < cnt_.monitor_bytes)
    throw checkpoint::CheckpointError(mon_path_ + ": the monitor table is shorter (" + std::to_string(ec ? 0 : have) +
                                      " bytes) than at the checkpoint (" + std::to_string(cnt_.monitor_bytes) +
                                      " bytes): rows are missing, cannot append");
  fs::resize_file(mon_path_, cnt_.monitor_bytes);
  pvd_.restore(cnt_.pvd);
  r_.outputs = cnt_.outputs;
  r_.restart_step = cnt_.step;
}

// monitors.csv (docs/coupled-run.md "Modes", fluid only): flow and mean pressure of every patch,
// the pressure drop and the lattice mass; its header on a fresh start.
template <class Real>
void FluidRun<Real>::open_monitor_table() {
  mon_.open(mon_path_, ctl_.restart ? std::ios::app : std::ios::trunc);
  if (!mon_) throw std::runtime_error("cannot write " + mon_path_);
  if (!ctl_.restart) {
    mon_ << "time_s,step";
    for (const auto& in : s_.inlets) mon_ << ",inflow_m3s_" << in.name << ",p_mean_Pa_" << in.name;
    for (const auto& o : s_.outlets) mon_ << ",outflow_m3s_" << o.name << ",p_mean_Pa_" << o.name;
    mon_ << ",pressure_drop_Pa,mass_lattice\n";
    mon_.flush();
  }
}

template <class Real>
RunResult FluidRun<Real>::run() {
  if (!ctl_.restart) write_output(0);
  for (long long t = cnt_.step + 1; t <= iv_.steps; ++t)
    if (!advance(t)) return r_;
  r_.steps = iv_.steps;
  r_.sim_time = double(iv_.steps) * u_.dt();
  progress_.finish(r_.sim_time);
  r_.wall_s = progress_.wall();
  return r_;
}

// One LBM step and what follows it: the divergence check, a monitor row, an output, a
// checkpoint, a stop by signal. False: the run stops at step t (result finished).
template <class Real>
bool FluidRun<Real>::advance(long long t) {
  ramp_boundaries(solver_, s_, u_, t - 1, ramp_end_, cnt_.boundary_time);
  solver_.step();
  const int sig = checkpoint::stop_signal();
  const bool ckpt_due = ckpt_->due(t, progress_.wall(), sig != 0);
  if (t % check_every_ == 0 || t == iv_.steps || ckpt_due) {
    const auto d = solver_.check(lbm::Solver<Real>::TauRange::on_failure);
    if (!d.ok) {
      r_.diverged = true;
      r_.diagnosis = d.message() + format_value(" at t = %.6g s (step %lld, dt = %.4g s, dx = %.4g m, collision %s)",
                                                double(t) * u_.dt(), t, u_.dt(), u_.dx(), s_.lattice.collision.c_str());
      stop(t);
      return false;
    }
  }
  if (t % iv_.mon_every == 0) write_monitor(t);
  if (t % iv_.out_every == 0 || t == iv_.steps || sig) write_output(t);
  if (ckpt_due) write_checkpoint(t);
  progress_.update(double(t) * u_.dt());
  if (sig) {
    r_.stop_signal = sig;
    stop(t);
    return false;
  }
  return true;
}

template <class Real>
void FluidRun<Real>::stop(long long t) {
  r_.steps = t;
  r_.sim_time = double(t) * u_.dt();
  r_.wall_s = progress_.wall();
}

template <class Real>
void FluidRun<Real>::write_output(long long t) {
  const std::string path = (std::filesystem::path(out_dir_) / format_value("fluid_%06d.vti", r_.outputs)).string();
  io::write_vti(path, s_.grid.n, s_.grid.dx, s_.grid.origin, fluid_fields_si(solver_, u_));
  pvd_.add(double(t) * u_.dt(), path);
  ++r_.outputs;
}

template <class Real>
double FluidRun<Real>::mean_pressure(const driver::Patch& pg) const {
  double p = 0;
  for (std::size_t gi : pg.fluid_neighbours) {
    const auto st = solver_.cell_state(std::size_t(solver_.cell_of(gi)));
    p += u_.gauge_pressure_from_density(st.rho);
  }
  return pg.fluid_neighbours.empty() ? 0.0 : p / double(pg.fluid_neighbours.size());
}

template <class Real>
void FluidRun<Real>::write_monitor(long long t) {
  mon_ << double(t) * u_.dt() << "," << t;
  double p_in = 0, p_out = 0;
  for (std::size_t k = 0; k < in_pg_.size(); ++k) {
    const double p = mean_pressure(in_pg_[k]);
    p_in += p / double(in_pg_.size());
    mon_ << "," << -solver_.inlet_flux(int(k)) * flow_si_ << "," << p;
  }
  for (std::size_t k = 0; k < out_pg_.size(); ++k) {
    const double p = mean_pressure(out_pg_[k]);
    p_out += p / double(out_pg_.size());
    mon_ << "," << solver_.outlet_flux(int(k)) * flow_si_ << "," << p;
  }
  mon_ << "," << p_in - p_out << "," << solver_.total_mass() << "\n";
  if (!mon_.flush()) throw std::runtime_error("cannot write " + mon_path_ + " (disk full?)");
}

template <class Real>
void FluidRun<Real>::write_checkpoint(long long t) {
  checkpoint::Writer w;
  checkpoint::save_solver(w, solver_);
  cnt_.step = t;
  cnt_.outputs = r_.outputs;
  cnt_.pvd = pvd_.entries();
  cnt_.monitor_bytes = std::uint64_t(mon_.tellp());
  checkpoint::save_counters(w, cnt_);
  w.write(ckpt_path_, checkpoint::make_header(s_, u_, t, double(t) * u_.dt()));
  r_.checkpoint = ckpt_path_;
  r_.checkpoint_time = double(t) * u_.dt();
  ckpt_->written(progress_.wall());
}

}  // namespace

RunResult run_fluid(const Scene& s, const Units& u, const std::string& out_dir, Progress& progress,
                    const RunControl& ctl) {
  if (s.lattice.precision == "single") return FluidRun<float>(s, u, out_dir, progress, ctl).run();
  return FluidRun<double>(s, u, out_dir, progress, ctl).run();
}

}  // namespace proppant
