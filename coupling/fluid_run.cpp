#include "coupling/fluid_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>

#include "coupling/checkpoint/schedule.hpp"
#include "coupling/dimensionless.hpp"
#include "coupling/driver/patches.hpp"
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
std::vector<io::Field> fluid_fields_si(const lbm::Solver<Real>& solver, const Units& u) {
  const auto f = solver.grid_fields();
  auto scaled = [](std::vector<double> v, auto fn) {
    for (auto& x : v) x = fn(x);
    return v;
  };
  return {
      {"velocity", 3, scaled(f.velocity, [&](double x) { return u.velocity_to_si(x); })},
      {"pressure", 1, scaled(f.pressure, [&](double x) { return u.pressure_to_si(x); })},
      {"viscosity", 1, scaled(f.viscosity, [&](double x) { return u.dynamic_viscosity_to_si(x); })},
      {"shear_rate", 1, scaled(f.shear_rate, [&](double x) { return u.shear_rate_to_si(x); })},
      {"epsilon", 1, f.epsilon},
      {"labels", 1, f.label},
  };
}

template std::vector<io::Field> fluid_fields_si(const lbm::Solver<double>&, const Units&);
template std::vector<io::Field> fluid_fields_si(const lbm::Solver<float>&, const Units&);

namespace {

template <class Real>
RunResult run_fluid_impl(const Scene& s, const Units& u, const std::string& out_dir, Progress& progress,
                         const RunControl& ctl) {
  namespace fs = std::filesystem;
  lbm::Solver<Real> solver(s.grid, fluid_config(s, u));
  apply_boundaries(solver, s, u, 0.0);
  solver.initialize_uniform();
  double ramp_end = 0;
  for (const auto& in : s.inlets) ramp_end = std::max(ramp_end, in.ramp_time);

  std::vector<driver::Patch> in_pg, out_pg;
  for (std::size_t k = 0; k < s.inlets.size(); ++k) in_pg.push_back(driver::find_patch(s.grid, lbm::inlet_label(int(k))));
  for (std::size_t k = 0; k < s.outlets.size(); ++k) out_pg.push_back(driver::find_patch(s.grid, lbm::outlet_label(int(k))));

  const long long steps = std::llround(std::ceil(s.run.end_time / u.dt() - 1e-9));
  const double out_dt = s.run.output_interval > 0 ? s.run.output_interval : s.run.end_time;
  const double mon_dt = s.run.monitor_interval > 0 ? s.run.monitor_interval : out_dt / 10;
  const long long out_every = std::max(1LL, std::llround(out_dt / u.dt()));
  const long long mon_every = std::max(1LL, std::llround(mon_dt / u.dt()));
  const long long check_every = std::min(mon_every, 200LL);

  io::PvdSeries pvd((fs::path(out_dir) / "fluid.pvd").string());
  const std::string mon_path = (fs::path(out_dir) / "monitors.csv").string();
  RunResult r;
  // Restart: solver arrays and counters from the checkpoint; the monitor table is cut back to
  // its length at the checkpoint (rows a killed run wrote after it go) and appended to.
  checkpoint::RunCounters cnt;
  const std::string ckpt_path = checkpoint::checkpoint_path(out_dir);
  if (ctl.restart) {
    const auto rd = checkpoint::Reader::read(ckpt_path);
    rd.require_compatible(checkpoint::make_header(s, u, 0, 0));
    checkpoint::restore_solver(rd, solver);
    cnt = checkpoint::restore_counters(rd);
    if (cnt.boundary_time >= 0) apply_boundaries(solver, s, u, cnt.boundary_time);
    std::error_code ec;
    const auto have = fs::file_size(mon_path, ec);
    if (ec || have < cnt.monitor_bytes)
      throw checkpoint::CheckpointError(mon_path + ": the monitor table is shorter (" + std::to_string(ec ? 0 : have) +
                                        " bytes) than at the checkpoint (" + std::to_string(cnt.monitor_bytes) +
                                        " bytes): rows are missing, cannot append");
    fs::resize_file(mon_path, cnt.monitor_bytes);
    pvd.restore(cnt.pvd);
    r.outputs = cnt.outputs;
    r.restart_step = cnt.step;
  }
  std::ofstream mon(mon_path, ctl.restart ? std::ios::app : std::ios::trunc);
  if (!mon) throw std::runtime_error("cannot write " + mon_path);
  if (!ctl.restart) {
    mon << "time_s,step";
    for (const auto& in : s.inlets) mon << ",inflow_m3s_" << in.name << ",p_mean_Pa_" << in.name;
    for (const auto& o : s.outlets) mon << ",outflow_m3s_" << o.name << ",p_mean_Pa_" << o.name;
    mon << ",pressure_drop_Pa,mass_lattice\n";
    mon.flush();
  }
  const double flow_si = u.dx() * u.dx() * u.dx() / u.dt();  // lattice mass per step -> m^3/s (rho_lat ~ 1)

  auto write_output = [&](long long t) {
    char name[64];
    std::snprintf(name, sizeof name, "fluid_%06d.vti", r.outputs);
    const std::string path = (fs::path(out_dir) / name).string();
    io::write_vti(path, s.grid.n, s.grid.dx, s.grid.origin, fluid_fields_si(solver, u));
    pvd.add(double(t) * u.dt(), path);
    ++r.outputs;
  };
  auto mean_pressure = [&](const driver::Patch& pg) {
    double p = 0;
    for (std::size_t gi : pg.fluid_neighbours) {
      const auto st = solver.cell_state(std::size_t(solver.cell_of(gi)));
      p += u.gauge_pressure_from_density(st.rho);
    }
    return pg.fluid_neighbours.empty() ? 0.0 : p / double(pg.fluid_neighbours.size());
  };
  auto write_monitor = [&](long long t) {
    mon << double(t) * u.dt() << "," << t;
    double p_in = 0, p_out = 0;
    for (std::size_t k = 0; k < in_pg.size(); ++k) {
      const double p = mean_pressure(in_pg[k]);
      p_in += p / double(in_pg.size());
      mon << "," << -solver.inlet_flux(int(k)) * flow_si << "," << p;
    }
    for (std::size_t k = 0; k < out_pg.size(); ++k) {
      const double p = mean_pressure(out_pg[k]);
      p_out += p / double(out_pg.size());
      mon << "," << solver.outlet_flux(int(k)) * flow_si << "," << p;
    }
    mon << "," << p_in - p_out << "," << solver.total_mass() << "\n";
    if (!mon.flush()) throw std::runtime_error("cannot write " + mon_path + " (disk full?)");
  };
  // Checkpoints when checkpoint/schedule.hpp says so; only a state that passed the checks is saved.
  checkpoint::Schedule ckpt(s.run.checkpoint_interval, u.dt(), ctl.checkpoint_wall_s, steps, progress.wall());
  auto write_checkpoint = [&](long long t) {
    checkpoint::Writer w;
    checkpoint::save_solver(w, solver);
    cnt.step = t;
    cnt.outputs = r.outputs;
    cnt.pvd = pvd.entries();
    cnt.monitor_bytes = std::uint64_t(mon.tellp());
    checkpoint::save_counters(w, cnt);
    w.write(ckpt_path, checkpoint::make_header(s, u, t, double(t) * u.dt()));
    r.checkpoint = ckpt_path;
    r.checkpoint_time = double(t) * u.dt();
    ckpt.written(progress.wall());
  };

  if (!ctl.restart) write_output(0);
  for (long long t = cnt.step + 1; t <= steps; ++t) {
    if (double(t - 1) * u.dt() <= ramp_end) {
      cnt.boundary_time = double(t - 1) * u.dt();
      apply_boundaries(solver, s, u, cnt.boundary_time);
    }
    solver.step();
    const int sig = checkpoint::stop_signal();
    const bool ckpt_due = ckpt.due(t, progress.wall(), sig != 0);
    if (t % check_every == 0 || t == steps || ckpt_due) {
      const auto d = solver.check();
      if (!d.ok) {
        r.diverged = true;
        char b[256];
        std::snprintf(b, sizeof b, " at t = %.6g s (step %lld, dt = %.4g s, dx = %.4g m, collision %s)",
                      double(t) * u.dt(), t, u.dt(), u.dx(), s.lattice.collision.c_str());
        r.diagnosis = d.message() + b;
        r.steps = t;
        r.sim_time = double(t) * u.dt();
        r.wall_s = progress.wall();
        return r;
      }
    }
    if (t % mon_every == 0) write_monitor(t);
    if (t % out_every == 0 || t == steps || sig) write_output(t);
    if (ckpt_due) write_checkpoint(t);
    progress.update(double(t) * u.dt());
    if (sig) {
      r.stop_signal = sig;
      r.steps = t;
      r.sim_time = double(t) * u.dt();
      r.wall_s = progress.wall();
      return r;
    }
  }
  r.steps = steps;
  r.sim_time = double(steps) * u.dt();
  progress.finish(r.sim_time);
  r.wall_s = progress.wall();
  return r;
}

}  // namespace

RunResult run_fluid(const Scene& s, const Units& u, const std::string& out_dir, Progress& progress,
                    const RunControl& ctl) {
  if (s.lattice.precision == "single") return run_fluid_impl<float>(s, u, out_dir, progress, ctl);
  return run_fluid_impl<double>(s, u, out_dir, progress, ctl);
}

}  // namespace proppant
