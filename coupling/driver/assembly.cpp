#include "coupling/driver/assembly.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "coupling/dem_materials.hpp"
#include "coupling/exchange/reaction.hpp"
#include "coupling/exchange/self_response.hpp"
#include "coupling/driver/patches.hpp"
#include "coupling/fluid_run.hpp"
#include "coupling/voxel_walls.hpp"
#include "dem/insertion.hpp"

namespace proppant::driver {

Mode mode_of(const Scene& s) {
  if (!s.particles.enabled) return Mode::FluidOnly;
  return s.coupling.mode == "one_way" ? Mode::OneWay : Mode::TwoWay;
}

const char* mode_name(Mode m) {
  switch (m) {
    case Mode::FluidOnly: return "fluid only";
    case Mode::OneWay: return "one-way (fluid frozen once converged)";
    case Mode::TwoWay: return "two-way";
  }
  return "?";
}

int dem_substeps(double lbm_dt, double dem_dt_max) {
  if (!(dem_dt_max > 0)) throw std::invalid_argument("dem_substeps: DEM step must be positive");
  return std::max(1, int(std::ceil(lbm_dt / dem_dt_max * (1 - 1e-12))));
}

coupling::exchange::CouplerConfig coupler_config(const Scene& s, int substeps) {
  coupling::exchange::CouplerConfig c;
  const auto* law = coupling::drag::find_drag_law(s.coupling.drag);
  if (!law) throw std::invalid_argument("coupler_config: unknown drag law '" + s.coupling.drag + "'");
  c.drag = law->fn;
  c.kernel_width = s.coupling.kernel_width;
  const auto* scheme = coupling::exchange::find_exchange_scheme(s.coupling.exchange);
  if (!scheme) throw std::invalid_argument("coupler_config: unknown exchange scheme '" + s.coupling.exchange + "'");
  c.scheme = scheme->scheme;
  // A continuous size range: widths on a grid of 8 steps per octave (+-4.4 %), a few groups of
  // passes instead of one per grain (docs/coupling.md 6.2).
  const auto& sz = s.particles.sizes;
  if (sz.size() == 1 && sz.front().d_min != sz.front().d_max) c.half_width_steps_per_octave = 8;
  c.dem_substeps = substeps;
  c.mode = s.coupling.mode == "one_way" ? coupling::exchange::CouplingMode::OneWay
                                        : coupling::exchange::CouplingMode::TwoWay;
  c.relinearize_every = s.coupling.relinearize_every;
  const auto* rs = coupling::exchange::find_drag_reaction(s.coupling.reaction);
  if (!rs) throw std::invalid_argument("coupler_config: unknown drag reaction '" + s.coupling.reaction + "'");
  c.reaction = rs->scheme;
  const auto* sv = coupling::exchange::find_self_velocity(s.coupling.self_velocity);
  if (!sv) throw std::invalid_argument("coupler_config: unknown self-velocity correction '" + s.coupling.self_velocity + "'");
  c.self_velocity = sv->model;
  c.coarse_graining = s.particles.coarse_graining;
  return c;
}

lbm::SolverConfig coupled_fluid_config(const Scene& s, const Units& u) {
  lbm::SolverConfig c = fluid_config(s, u);
  c.epsilon_field = true;
  c.force_field = true;
  return c;
}

DemAssembly build_dem(const Scene& s, const Units& u, const DemInputs& in) {
  const auto& P = s.particles;
  const double cg = P.coarse_graining;
  const dem::SizeDistribution sizes = size_distribution(P);
  DemAssembly a;
  // coupling.dem_substeps fixes N (the case loader checks it against the stable DEM step).
  a.substeps = s.coupling.dem_substeps > 0 ? s.coupling.dem_substeps : dem_substeps(u.dt(), in.dem_dt_max);

  dem::DemConfig cfg;
  cfg.gravity = {0, 0, -9.81};
  cfg.dt = u.dt() / a.substeps;
  cfg.skin = s.dem.skin * sizes.min_diameter() * cg;
  cfg.threads = in.threads;
  cfg.profile = in.profile;
  a.dem = std::make_unique<dem::DemSystem>(material_table(s), walls_from_labels(s.grid), cfg);

  // Particle inlet: the patch's rectangle on its fluid-side face, grains entering along the
  // inward normal at the inlet's fluid velocity.
  int inlet_k = -1;
  for (std::size_t k = 0; k < s.inlets.size(); ++k)
    if (s.inlets[k].name == P.inlet) inlet_k = int(k);
  if (inlet_k < 0) throw std::invalid_argument("build_dem: no inlet named '" + P.inlet + "'");
  const Patch ip = find_patch(s.grid, lbm::inlet_label(inlet_k));
  if (ip.empty()) throw std::invalid_argument("build_dem: inlet '" + P.inlet + "' has no voxel facing fluid");
  dem::InsertionPatch patch;
  patch.name = P.inlet;
  patch.axis = ip.axis;
  patch.position = ip.plane_m;
  patch.side = ip.normal[ip.axis];
  patch.lo = {ip.lo_m[0], ip.lo_m[1], ip.lo_m[2]};
  patch.hi = {ip.hi_m[0], ip.hi_m[1], ip.hi_m[2]};
  dem::Vec3 v{0, 0, 0};
  v[ip.axis] = patch.side * s.inlets[inlet_k].velocity;
  patch.velocity = v;
  a.parcel_rate = dem::parcel_rate(in.particle_rate, cg);
  patch.rate = a.parcel_rate;
  patch.sizes = sizes;
  patch.coarse_grain = cg;
  patch.seed = std::uint64_t(s.run.seed) * 7919u + 12345u;
  a.dem->add_inlet(patch);

  // Removal: a grain whose centre crosses a patch's fluid-side face leaves the domain. The
  // region extends far outward so no grain can step over it.
  double far = 0;
  for (int x = 0; x < 3; ++x) far = std::max(far, s.grid.n[x] * s.grid.dx);
  far *= 10;
  auto region = [&](const Patch& p, const std::string& name) {
    dem::OutletRegion r;
    r.name = name;
    for (int x = 0; x < 3; ++x) {
      r.lo[x] = p.lo_m[x];
      r.hi[x] = p.hi_m[x];
    }
    if (p.normal[p.axis] > 0) {  // fluid on the high side: the outside is below the plane
      r.lo[p.axis] = p.plane_m - far;
      r.hi[p.axis] = p.plane_m;
    } else {
      r.lo[p.axis] = p.plane_m;
      r.hi[p.axis] = p.plane_m + far;
    }
    a.dem->add_outlet(r);
    a.outlet_names.push_back(name);
  };
  for (std::size_t k = 0; k < s.outlets.size(); ++k) {
    const Patch op = find_patch(s.grid, lbm::outlet_label(int(k)));
    if (!op.empty()) region(op, s.outlets[k].name);
  }
  for (std::size_t k = 0; k < s.inlets.size(); ++k) {
    const Patch p = find_patch(s.grid, lbm::inlet_label(int(k)));
    if (!p.empty()) region(p, s.inlets[k].name + "_backflow");
  }
  return a;
}

}  // namespace proppant::driver
