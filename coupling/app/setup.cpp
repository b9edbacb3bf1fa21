#include "coupling/app/setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <unistd.h>
#include <ostream>

#include "coupling/dem_materials.hpp"
#include "coupling/driver/patches.hpp"
#include "coupling/drag/drag_laws.hpp"
#include "coupling/exchange/reaction.hpp"
#include "coupling/exchange/self_response.hpp"
#include "dem/insertion.hpp"
#include "coupling/app/accuracy_table.hpp"
#include "coupling/app/throughput_table.hpp"
#include "lbm/collision_table.hpp"
#include "lbm/solver.hpp"
#include "coupling/format.hpp"

namespace proppant::app {

StabilityLimits stability_limits(const std::string& collision, double smagorinsky, double qr) {
  // The operator's row of the one collision table (lbm/collision_table.hpp); the loader has
  // already refused names that are not in it.
  const auto* row = lbm::find_collision(collision);
  if (!row) return {0.1, 0.3};
  const auto& r = row->stability;
  const double t = qr >= 0.1 ? r.tau_minus_half_min_qr : smagorinsky >= 0.1 ? r.tau_minus_half_min_closure : r.tau_minus_half_min;
  return {t, r.u_lattice_max};
}

std::string selectable_models_text() {
  std::string t = "Collision operators (lattice.collision):\n";
  for (const auto& r : lbm::kCollisionTable) {
    t += "  " + std::string(r.name) + std::string(r.name.size() < 22 ? 22 - r.name.size() : 1, ' ') +
         std::string(r.summary) + "; refused below tau - 1/2 = " + format_value("%.2g", r.stability.tau_minus_half_min);
    if (r.stability.tau_minus_half_min_closure != r.stability.tau_minus_half_min)
      t += " (" + format_value("%.2g", r.stability.tau_minus_half_min_closure) + " with lattice.smagorinsky >= 0.1)";
    if (r.stability.tau_minus_half_min_qr != r.stability.tau_minus_half_min)
      t += " (" + format_value("%.2g", r.stability.tau_minus_half_min_qr) + " with lattice.qr >= 0.1)";
    t += "\n";
  }
  t += "Drag laws (coupling.drag):\n";
  for (const auto& l : coupling::drag::drag_laws())
    t += "  " + std::string(l.name) + std::string(l.name.size() < 22 ? 22 - l.name.size() : 1, ' ') +
         std::string(l.summary) + "\n";
  t += "Drag reactions on the fluid (coupling.reaction):\n";
  for (const auto& r : coupling::exchange::drag_reactions())
    t += "  " + std::string(r.name) + std::string(r.name.size() < 22 ? 22 - r.name.size() : 1, ' ') +
         std::string(r.summary) + "\n";
  t += "Self-velocity corrections (coupling.self_velocity):\n";
  for (const auto& m : coupling::exchange::self_velocity_models())
    t += "  " + std::string(m.name) + std::string(m.name.size() < 22 ? 22 - m.name.size() : 1, ' ') +
         std::string(m.summary) + "\n";
  return t;
}

namespace {

// A patch's area in voxels: those facing fluid, which the inlets drive (coupling/fluid_run.cpp).
std::size_t patch_voxels(const Scene& s, lbm::Label label) { return driver::find_patch(s.grid, label).voxels.size(); }

// Fracture scales from the first box (or the whole grid): aperture its smallest extent, height its
// z extent, length its largest horizontal one.
void fracture_scales(const Scene& s, Setup& st) {
  std::array<double, 3> ext{};
  if (!s.boxes.empty())
    for (int a = 0; a < 3; ++a) ext[a] = s.boxes.front().hi[a] - s.boxes.front().lo[a];
  else
    for (int a = 0; a < 3; ++a) ext[a] = (s.grid.n[a] - 2) * s.grid.dx;
  st.aperture = std::min({ext[0], ext[1], ext[2]});
  st.height = ext[2];
  st.length = std::max(ext[0], ext[1]);
}

// Lattice units, Mach number, relaxation times, cells, memory and step count.
void lattice_scales(const Scene& s, double v_in, double n, Setup& st) {
  const auto& F = s.fluid;
  // Largest expected speed: the peak of the developed slot profile.
  st.u_max = s.lattice.velocity_scale ? *s.lattice.velocity_scale : slot_peak_velocity(v_in, n);
  if (s.lattice.dt) st.units = Units(s.voxel_size, *s.lattice.dt, F.density);
  else st.units = Units::from_velocity_cap(s.voxel_size, st.u_max, s.lattice.u_lattice_max, F.density);
  const Units& U = st.units;
  st.u_max_lattice = U.velocity_to_lattice(st.u_max);
  st.mach = st.u_max_lattice * std::sqrt(3.0);
  const double mu_lo = F.power_law ? F.mu_min : F.viscosity, mu_hi = F.power_law ? F.mu_max : F.viscosity;
  st.nu_min_lat = U.dynamic_viscosity_to_lattice(mu_lo);
  st.nu_max_lat = U.dynamic_viscosity_to_lattice(mu_hi);
  st.tau_min = 3 * st.nu_min_lat + 0.5;
  st.tau_max = 3 * st.nu_max_lat + 0.5;
  st.fluid_cells = s.grid.count(lbm::kFluid);
  st.grid_cells = s.grid.size();
  // The solver's own bound for its layout (one population array, addresses, fields, the
  // cell <-> voxel maps; the fluid-fraction and force fields come with particles), plus the
  // scene's label grid (1 byte a voxel).
  // The per-cell shear-rate field comes with a power law (n != 1) or a closure.
  const bool single = s.lattice.precision == "single", fields = s.particles.enabled;
  const bool rate_field = (F.power_law && F.flow_index != 1.0) || s.lattice.smagorinsky > 0 || s.lattice.qr > 0;
  const double solver =
      single ? lbm::Solver<float>::bytes_estimate(st.fluid_cells, st.grid_cells, rate_field, fields, fields)
             : lbm::Solver<double>::bytes_estimate(st.fluid_cells, st.grid_cells, rate_field, fields, fields);
  st.lbm_bytes = solver + double(st.grid_cells);
  const double steps_d = std::ceil(s.run.end_time / U.dt());
  st.lbm_steps = steps_d < 9e18 ? std::llround(steps_d) : std::numeric_limits<long long>::max();
}

// Wall shear rate and viscosity of the groups, particle sizes and rates, the DEM time step and
// the particle count; returns the flow scales of the dimensionless groups.
FlowScales particle_scales(const Scene& s, double v_in, double n, Setup& st) {
  const auto& F = s.fluid;
  st.wall_shear_rate = slot_wall_shear_rate(std::max(v_in, 1e-12), st.aperture, n);
  st.mu_groups = F.power_law ? power_law_viscosity(F.consistency, n, st.wall_shear_rate, F.mu_min, F.mu_max)
                             : F.viscosity;
  const auto& P = s.particles;
  FlowScales fs{F.density, P.material.density, st.mu_groups, v_in, 0, st.aperture, st.height, st.length, 9.81};
  if (P.enabled && !P.sizes.empty()) {
    // Mass-weighted mean of the class midpoints.
    double dm = 0;
    st.min_diameter = 1e9;
    for (const auto& c : P.sizes) {
      dm += c.mass_fraction * 0.5 * (c.d_min + c.d_max);
      st.min_diameter = std::min(st.min_diameter, c.d_min);
      st.max_diameter = std::max(st.max_diameter, c.d_max);
    }
    st.mean_diameter = dm;
    st.cell_to_particle = s.voxel_size / dm;
    fs.d = dm;
    for (std::size_t k = 0; k < s.inlets.size(); ++k)
      if (s.inlets[k].name == P.inlet)
        st.inlet_flow_rate = s.inlets[k].velocity * double(patch_voxels(s, lbm::inlet_label(int(k)))) * s.voxel_size * s.voxel_size;
    if (P.rate) st.particle_rate = *P.rate;
    if (P.loading_lb_per_gal)
      st.particle_rate = dem::particle_rate_from_loading(*P.loading_lb_per_gal, st.inlet_flow_rate,
                                                         P.material.density, size_distribution(P));
  }
  if (P.enabled && !P.sizes.empty()) {
    const double cg = P.coarse_graining;
    double v_max = v_in;
    if (s.dem.max_impact_speed) v_max = *s.dem.max_impact_speed;
    st.dem_dt = dem::auto_timestep(material_table(s), 0.5 * st.min_diameter * cg, std::max(v_max, 1e-3),
                                   s.dem.timestep_fraction);
    if (s.dem.timestep) {
      st.dem_dt.dt = *s.dem.timestep;
      st.dem_dt.limited_by = "dem.timestep";
    }
    st.dem_substeps = s.coupling.dem_substeps > 0 ? s.coupling.dem_substeps : std::ceil(st.units.dt() / st.dem_dt.dt);
    // A settled bed (docs/coupling.md 5.4): the stiffness beta dt / (eps rho_f) of the explicit
    // reaction at alpha_s = 0.6, for the smallest grain (the largest beta) at the viscosity
    // clamp's ends; beta = c alpha_s / V_p (eq. 3.1) from the case's own drag law, at a slip of
    // 1e-4 m/s (the viscous limit that dominates in a bed).
    if (const auto* law = coupling::drag::find_drag_law(s.coupling.drag)) {
      constexpr double alpha = 0.6, eps = 0.4;
      const double d = st.min_diameter, vp = std::numbers::pi / 6 * d * d * d;
      auto stiffness = [&](double mu) {
        const double c = law->fn({d, 1e-4, eps, mu, F.density});
        return c * alpha / vp * st.units.dt() / (eps * F.density);
      };
      st.bed_stiffness_mu_min = stiffness(F.power_law ? F.mu_min : F.viscosity);
      st.bed_stiffness_mu_max = stiffness(F.power_law ? F.mu_max : F.viscosity);
    }
    st.particles_estimate = st.particle_rate / (cg * cg * cg) * s.run.end_time;
    st.dem_bytes = st.particles_estimate * 1024.0;
  }
  return fs;
}

// A new collision operator needs its measured rate before `check` can plan with it.
constexpr bool every_operator_has_a_throughput() {
  for (const auto& r : lbm::kCollisionTable)
    if (lbm_throughput_row(r.name) == kLbmThroughput.size()) return false;
  return true;
}
static_assert(every_operator_has_a_throughput(),
              "coupling/app/throughput_table.hpp: a collision operator has no row");

// The run's cost, and what cannot run (impossible) or is refused unless forced.
void cost_and_refusals(const Scene& s, Setup& st) {
  const Units& U = st.units;
  const auto& P = s.particles;
  const double steps_d = std::ceil(s.run.end_time / U.dt());
  // Cost (docs/robustness.md "Cost estimate"). The fluid at its operator's measured rate, or at
  // the rate a configuration measured on a thesis geometry (docs/accuracy.md) brings.
  const auto& rate = lbm_throughput(s.lattice.collision);  // every operator has a row (above)
  st.lbm_updates_per_s = rate.mlups * 1e6;
  st.lbm_rate_basis = std::string(rate.measured_on);
  st.accuracy = find_accuracy(s, st.aperture);
  if (!st.accuracy.empty()) {
    st.lbm_updates_per_s = st.accuracy.front()->mlups * 1e6;
    st.lbm_rate_basis = "measured at these settings, fluid only";
  }
  st.wall_estimate_s = steps_d * double(st.fluid_cells) / st.lbm_updates_per_s;
  if (P.enabled && st.particle_rate > 0 && st.dem_dt.dt > 0) {
    const double cg = P.coarse_graining;
    st.dem_steps = std::ceil(s.run.end_time / st.dem_dt.dt);
    st.dem_mean_parcels = st.particle_rate / (cg * cg * cg) * s.run.end_time / 2;
    st.dem_estimate_s = st.dem_mean_parcels * st.dem_steps / kDemParticleStepsPerS;
    st.exchange_estimate_s = steps_d * double(st.fluid_cells) * kExchangeSecondsPerCellStep;
  }
  st.machine_bytes = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
  const double need = st.lbm_bytes + st.dem_bytes;
  if (need > 0.8 * st.machine_bytes)
    st.impossible.push_back("the run needs about " + format_value("%.3g", need / 1073741824.0) + " GiB (LBM " +
                            format_value("%.3g", st.lbm_bytes / 1073741824.0) + " GiB, DEM " + format_value("%.3g", st.dem_bytes / 1073741824.0) +
                            " GiB at 1 KiB per particle), this machine has " + format_value("%.3g", st.machine_bytes / 1073741824.0) +
                            " GiB: use a larger voxel_size, fewer particles (rate, end_time) or coarse_graining");
  if (!(steps_d < 9e18))
    st.impossible.push_back("end_time = " + format_value("%.4g", s.run.end_time) + " s is " + format_value("%.3g", steps_d) +
                            " LBM steps of " + format_value("%.3g", U.dt()) + " s, more than a 64-bit step counter holds");
  else if (st.wall_estimate_s > 30 * 86400.0)  // a month of the fluid alone: more likely a unit slip than a plan
    st.refusals.push_back("end_time = " + format_value("%.4g", s.run.end_time) + " s is " + format_value("%.3g", steps_d) + " LBM steps, about " +
                          format_value("%.3g", st.wall_estimate_s / 86400) + " days of wall time for the fluid alone at " +
                          format_value("%.3g", st.lbm_updates_per_s / 1e6) + " MLUPS: shorten run.end_time");
  if (P.enabled && !P.sizes.empty() && st.max_diameter * P.coarse_graining >= st.aperture)
    st.refusals.push_back("the largest particle (" + format_value("%.4g", st.max_diameter * P.coarse_graining * 1e3) +
                          " mm" + (P.coarse_graining > 1 ? " as a coarse-grained parcel" : "") +
                          ") does not fit the aperture e = " + format_value("%.4g", st.aperture * 1e3) +
                          " mm: no particle can enter the fracture; use smaller particles or a wider fracture");
  const auto lim = stability_limits(s.lattice.collision, s.lattice.smagorinsky, s.lattice.qr);
  // A relative margin: a value at the limit computed as 0.0999999... is not "below 0.1".
  if (st.tau_min - 0.5 < lim.tau_minus_half_min * (1 - 1e-9))
    st.refusals.push_back("tau_min - 1/2 = " + format_value("%.3g", st.tau_min - 0.5) + " is below " +
                          format_value("%.3g", lim.tau_minus_half_min) + ", the smallest value the " + s.lattice.collision +
                          " operator has been seen to survive (docs/stability.md); use lattice.collision = \"central_moment\" with "
                          "lattice.qr = 0.1 (down to 6.8e-4, docs/lbm-qr-closure.md) or \"recursive_regularized\" "
                          "with lattice.smagorinsky = 0.1 (down to 6.8e-4, at a cost in accuracy), a smaller voxel_size, "
                          "a larger lattice.dt, or a larger fluid.mu_min, or --force to try");
  if (st.u_max_lattice > lim.u_lattice_max)
    st.refusals.push_back("the largest lattice speed " + format_value("%.3g", st.u_max_lattice) + " (Mach " + format_value("%.3g", st.mach) +
                          ") exceeds " + format_value("%.3g", lim.u_lattice_max) + "; lower lattice.u_lattice_max or lattice.dt");
  if (P.enabled && s.coupling.dem_substeps > 0 && st.units.dt() / s.coupling.dem_substeps > st.dem_dt.dt * (1 + 1e-9))
    st.refusals.push_back("coupling.dem_substeps = " + std::to_string(s.coupling.dem_substeps) + " gives a DEM step of " +
                          format_value("%.3g", st.units.dt() / s.coupling.dem_substeps) + " s, above the stable " +
                          format_value("%.3g", st.dem_dt.dt) + " s (" + st.dem_dt.limited_by + "); use at least " +
                          format_value("%.0f", std::ceil(st.units.dt() / st.dem_dt.dt)) + " or leave it out");
}

}  // namespace

Setup make_setup(const Scene& s) {
  Setup st;
  const auto& F = s.fluid;
  fracture_scales(s, st);
  double v_in = 0;
  for (const auto& in : s.inlets) v_in = std::max(v_in, in.velocity);
  const double n = F.power_law ? F.flow_index : 1.0;
  lattice_scales(s, v_in, n, st);
  const FlowScales fs = particle_scales(s, v_in, n, st);
  st.groups = dimensionless_groups(fs);
  FlowScales fs_min = fs;
  fs_min.mu = F.power_law ? F.mu_min : F.viscosity;
  st.groups_mu_min = dimensionless_groups(fs_min);
  if (!s.particles.enabled) {
    auto drop = [](std::vector<Group>& g) {
      std::erase_if(g, [](const Group& x) { return x.name == "Re_p" || x.name == "Shields" || x.name == "St/Fr"; });
    };
    drop(st.groups);
    drop(st.groups_mu_min);
  }
  cost_and_refusals(s, st);
  return st;
}

namespace {

// One printf-formatted line of the setup report (at most 511 characters).
class SetupLines {
 public:
  explicit SetupLines(std::ostream& os) : os_(os) {}
  template <class... A>
  void operator()(const char* f, A... a) {
    std::snprintf(b_, sizeof b_, f, a...);
    os_ << b_ << "\n";
  }

 private:
  std::ostream& os_;
  char b_[512];
};

// The scene: case, grid, primary fracture, inlets and outlets, fluid.
void print_scene(SetupLines& line, const Scene& s, const Setup& st) {
  const Units& U = st.units;
  line("case            %s (%s)", s.name.c_str(), s.file.c_str());
  if (!s.description.empty()) line("                %s", s.description.c_str());
  line("grid            %d x %d x %d voxels, dx = %.4g m; %zu fluid cells (%.1f%%)", s.grid.n[0], s.grid.n[1],
       s.grid.n[2], U.dx(), st.fluid_cells, 100.0 * double(st.fluid_cells) / double(st.grid_cells));
  line("primary         L = %.4g m, H = %.4g m, aperture e = %.4g m (%.1f cells)", st.length, st.height,
       st.aperture, st.aperture / U.dx());
  for (std::size_t k = 0; k < s.inlets.size(); ++k)
    line("inlet %zu         '%s': %.4g m/s %s, area %.4g m^2", k, s.inlets[k].name.c_str(), s.inlets[k].velocity,
         s.inlets[k].profile.c_str(), double(patch_voxels(s, lbm::inlet_label(int(k)))) * U.dx() * U.dx());
  for (std::size_t k = 0; k < s.outlets.size(); ++k)
    line("outlet %zu        '%s': %.4g Pa gauge, area %.4g m^2", k, s.outlets[k].name.c_str(), s.outlets[k].pressure,
         double(patch_voxels(s, lbm::outlet_label(int(k)))) * U.dx() * U.dx());
  line("fluid           %s, rho = %.4g kg/m^3", s.fluid.power_law ? "power law" : "Newtonian", s.fluid.density);
  if (s.fluid.power_law)
    line("                eta = %.4g gamma^(%.4g - 1) Pa s, clamped to [%.4g, %.4g] Pa s", s.fluid.consistency,
         s.fluid.flow_index, s.fluid.mu_min, s.fluid.mu_max);
}

// The lattice: operator, step, speed, viscosity and tau range, steps.
void print_lattice(SetupLines& line, const Scene& s, const Setup& st) {
  line("lattice         %s, dt = %.4g s, u_max = %.4g m/s -> %.4g lattice (Mach %.3g)", s.lattice.collision.c_str(),
       st.units.dt(), st.u_max, st.u_max_lattice, st.mach);
  line("                lattice viscosity [%.4g, %.4g], tau in [%.6g, %.6g] (tau_min - 1/2 = %.3g)", st.nu_min_lat,
       st.nu_max_lat, st.tau_min, st.tau_max, st.tau_min - 0.5);
  line("                %lld LBM steps for end_time = %.4g s", st.lbm_steps, s.run.end_time);
}

// The particles: sizes and rate, the DEM step and sub-steps, the bed's drag stiffness, memory.
void print_particles(SetupLines& line, const Scene& s, const Setup& st) {
  if (!s.particles.enabled) {
    line("particles       none (fluid only: no DEM objects are built)");
    line("memory          LBM <= %.1f MiB", st.lbm_bytes / 1048576.0);
    return;
  }
  line("particles       %zu size class(es), d in [%.4g, %.4g] mm, mass-mean %.4g mm; dx/d = %.3g",
       s.particles.sizes.size(), st.min_diameter * 1e3, st.max_diameter * 1e3, st.mean_diameter * 1e3,
       st.cell_to_particle);
  if (st.particle_rate > 0)
    line("                %.6g particles/s through '%s' (inlet flow %.4g m^3/s)", st.particle_rate,
         s.particles.inlet.c_str(), st.inlet_flow_rate);
  line("DEM             dt = %.4g s (limited by %s): Rayleigh time %.4g s x %.3g = %.4g s; Hertz contact time %.4g s / 20 = %.4g s",
       st.dem_dt.dt, st.dem_dt.limited_by, st.dem_dt.rayleigh_time, s.dem.timestep_fraction, st.dem_dt.dt_rayleigh,
       st.dem_dt.contact_time, st.dem_dt.dt_contact);
  line("                %.0f DEM sub-steps per LBM step; coarse graining %.3g", st.dem_substeps, s.particles.coarse_graining);
  const double mu_lo = s.fluid.power_law ? s.fluid.mu_min : s.fluid.viscosity;
  const double mu_hi = s.fluid.power_law ? s.fluid.mu_max : s.fluid.viscosity;
  const bool explicit_reaction = s.coupling.reaction == "explicit";
  line("bed drag        stiffness of a settled bed (alpha_s = 0.6): beta dt / (eps rho_f) = %.3g at mu = %.4g Pa s, "
       "%.3g at %.4g Pa s (reaction %s: %s, docs/coupling.md 5.4)",
       st.bed_stiffness_mu_min, mu_lo, st.bed_stiffness_mu_max, mu_hi, s.coupling.reaction.c_str(),
       explicit_reaction ? "unstable above 2" : "stable for any value");
  // Ergun's viscous term: the stiffness grows in proportion to the viscosity. The warning starts
  // at 1: the kernel concentrates a bed's drag, so the measured stiffness can be a few times the
  // estimate (docs/stability.md "Stiff and extreme scenes").
  if (explicit_reaction && st.bed_stiffness_mu_max > 1)
    line("WARNING         a settled bed whose viscosity exceeds %.3g Pa s may stop the run with the drag-stiffness "
         "diagnosis (docs/stability.md \"Stiff and extreme scenes\"; the fluid-side drag is explicit)",
         mu_lo / std::max(st.bed_stiffness_mu_min, 1e-300));
  line("memory          LBM <= %.1f MiB; DEM <= %.1f MiB (at most %.4g parcels injected by end_time, 1 KiB each)",
       st.lbm_bytes / 1048576.0, st.dem_bytes / 1048576.0, st.particles_estimate);
}

// The dimensionless groups (docs/setup.md), at the wall shear rate's viscosity and at mu_min.
void print_groups(SetupLines& line, const Scene& s, const Setup& st) {
  line("groups          (viscosity %.4g Pa s at the slot wall shear rate %.4g 1/s; in brackets at mu_min = %.4g Pa s, the thesis's convention)",
       st.mu_groups, st.wall_shear_rate, s.fluid.power_law ? s.fluid.mu_min : s.fluid.viscosity);
  for (std::size_t i = 0; i < st.groups.size(); ++i)
    line("  %-12s %12.5g  [%12.5g]  %s", st.groups[i].name.c_str(), st.groups[i].value, st.groups_mu_min[i].value,
         st.groups[i].definition.c_str());
}

// Cost and the accuracy measured at these settings (docs/accuracy.md).
void print_cost(SetupLines& line, const Setup& st) {
  const double total = st.wall_estimate_s + st.dem_estimate_s + st.exchange_estimate_s;
  line("cost            ~%.3g h wall on 2 threads; memory %.3g GiB of %.3g GiB", total / 3600,
       (st.lbm_bytes + st.dem_bytes) / 1073741824.0, st.machine_bytes / 1073741824.0);
  line("                fluid ~%.3g h: %lld steps x %zu cells at ~%.3g MLUPS (%s)", st.wall_estimate_s / 3600, st.lbm_steps,
       st.fluid_cells, st.lbm_updates_per_s / 1e6, st.lbm_rate_basis.c_str());
  if (st.dem_steps > 0) {
    line("                DEM <= ~%.3g h: %.4g parcels inside on average (none removed) x %.4g DEM steps at %.3g M "
         "particle-steps/s (the dense slot)",
         st.dem_estimate_s / 3600, st.dem_mean_parcels, st.dem_steps, kDemParticleStepsPerS / 1e6);
    line("                exchange ~%.3g h: %.2g s per fluid cell and LBM step (the quickstart's)", st.exchange_estimate_s / 3600,
         kExchangeSecondsPerCellStep);
  }
  if (st.accuracy.empty())
    line("accuracy        not measured at these settings (docs/accuracy.md lists the configurations measured against the FV)");
  for (const auto* r : st.accuracy)
    line("accuracy        measured on %s: centreline p(0.05 m) - p(0.15 m) %+.1f %%, centreline velocity within %.1f %%, "
         "aperture profile at x = 0.1 m within %.1f %% of its peak, drop inlet to outlets %+.0f %%; %.3g MLUPS, %s "
         "(docs/accuracy.md)",
         std::string(r->scene).c_str(), r->centre_dp, r->centre_u, r->profile, r->drop, r->mlups,
         r->seconds_to_steady > 0 ? ("steady after " + format_value("%.2g", r->seconds_to_steady) + " s").c_str()
                                  : "the drop does not settle to 0.1 % within the run measured");
}

// The notes of the loader, and the verdict: within the stable range or each refusal.
void print_verdict(SetupLines& line, const Scene& s, const Setup& st) {
  for (const auto& n : s.notes) line("note            %s", n.c_str());
  if (st.refusals.empty()) line("stability       within the stable range of the %s operator", s.lattice.collision.c_str());
  for (const auto& r : st.refusals) line("REFUSED         %s", r.c_str());
  for (const auto& r : st.impossible) line("REFUSED         %s (--force does not override this)", r.c_str());
}

}  // namespace

void print_setup(std::ostream& os, const Scene& s, const Setup& st) {
  SetupLines line(os);
  print_scene(line, s, st);
  print_lattice(line, s, st);
  print_particles(line, s, st);
  print_groups(line, s, st);
  print_cost(line, st);
  print_verdict(line, s, st);
}

}  // namespace proppant::app
