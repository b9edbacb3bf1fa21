// fluidization: a bed of grains resting on a bottom wall with upward flow through it, at
// superficial velocities below and above minimum fluidization (docs/verification_coupled.md,
// "fluidization").
//
// Flow-through conditions as in packed_bed_ergun: the fluid is periodic on every axis and driven
// by an imposed mean pressure gradient (CouplerConfig::imposed_pressure_gradient); the bottom wall
// is a DEM plane only (a distributor the fluid passes freely), two cells above the bottom of the
// lattice so that the bed's kernel does not wrap to the top. The gradient is adjusted after every
// step so that the mean superficial velocity is the prescribed U (a flow-rate control): from the
// momentum the grains received and the velocity error, |dp/dz| = F_grains / V_box + rho_f (U -
// <U>) / (10 dt). In a periodic column all the resistance is the bed's, so the bed's pressure
// drop is dp = |dp/dz| H_box (time-averaged over the last part of each level, Column::average).
// References: below u_mf, Ergun's equation over the bed's height at its packing fraction
// (measured in the core of the settled bed); above u_mf, the bed's buoyant weight per area,
// N (rho_s - rho_f) V g / A. u_mf is where Ergun's drop equals the weight.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "coupling/exchange/coupler.hpp"
#include "dem/timestep.hpp"
#include "verify/coupled/common.hpp"
#include "verify/coupled/problems.hpp"

namespace proppant::app::coupled_problems {

namespace {

using coupling::exchange::CouplerConfig;
using coupling::exchange::FluidParticleCoupler;
namespace drag = coupling::drag;
constexpr const char* kFluidization = "fluidization";
constexpr double kKernelWidth = 1.5;  // grain diameters: h = 1 cell at dx = 1.5 d

// Ergun's pressure gradient of a bed at solid fraction a for superficial velocity U.
double ergun_gradient(double a, double mu, double d, double U) {
  const double e = 1 - a;
  return 150 * a * a * mu * U / (e * e * e * d * d) + 1.75 * a * kRhoF * U * U / (e * e * e * d);
}

struct Level {
  double u_over_umf = 0, U = 0, dp = 0, dp_ergun = 0, dp_weight = 0, U_measured = 0;
  double bed_top = 0;  // highest grain centre above the wall, in d, at the end of the level
  // Ergun summed over the layers of the deposited solid fraction (layer means): what the drag
  // law gives on the field the coupling made, against dp_ergun on the bed's bulk fraction.
  double dp_ergun_field = 0;
  // What the DEM walls carry, per column area, means over the averaged part: the distributor's
  // elastic load, and the Coulomb bound mu_s F_n of the side walls' vertical friction. In the
  // periodic column dp + these = the buoyant weight (less the grains' momentum change).
  double plane_load = 0, side_friction_bound = 0;
};

struct FluidizationResult {
  double alpha_bed = 0, u_mf = 0, re_mf = 0, bed_height = 0, weight_per_area = 0;
  std::size_t grains = 0;
  int substeps = 0;
  std::vector<Level> levels;
};

// The column: grains, fluid, lattice, the LBM step and the schedule
// (docs/verification_coupled.md "fluidization" has the measurements behind each choice).
struct Column {
  double d = 0.65e-3, mu = 1e-3, dx = 1.5 * 0.65e-3;
  double V = std::numbers::pi * d * d * d / 6, drho = kRhoS - kRhoF;
  int nxy = 6, nz = 22;
  double Lxy = 0, A = 0, Lz = 0, z_wall = 0, dt = 0;
  double bed_d = 10;        // settled height aimed at, in d
  int settle_steps = 0, level_steps = 0;
  double average = 1.0 / 3; // the averaged last part of each level
};

Column column(bool quick) {
  Column c;
  // Full size: a 20 d bed. What rests on the distributor is a bottom layer of about the same
  // weight per area at any height, so its share of the weight halves from a 10 d bed to a 20 d
  // one; a column twice as wide carries more there (it channels). Quick: the 8 d bed.
  c.bed_d = quick ? 8 : 20;
  c.nz = quick ? 18 : 34;  // room for the bed expanded at 4 u_mf (top ~31 d)
  c.Lxy = c.nxy * c.dx;
  c.A = c.Lxy * c.Lxy;
  c.Lz = c.nz * c.dx;
  c.z_wall = 2 * c.dx;
  // The fluid-side drag of a resting bed (docs/coupling.md 5.4): beta dt / (eps rho_f) = S for a
  // bed at alpha_s = 0.64 at 3 u_mf (estimated at 0.6). S = 0.6 keeps the explicit reaction
  // stable; the default (implicit) reaction needs no bound. The full size takes S = 0.3: at 0.6
  // (tau - 1/2 = 0.0016) the free fluid over the bed at 3-4 u_mf grew lattice speeds from 0.09 to
  // 0.4 and diverged within 0.17-0.7 s of a level, at 0.3 the separable scheme's levels ran
  // through (the pair scheme's 4 u_mf level still diverges); the quick levels (0.2 s) did not.
  const double S = quick ? 0.6 : 0.3;
  const double a_max = 0.64, e_max = 1 - a_max;
  const double u_est = c.drho * kG * c.d * c.d * std::pow(0.4, 3) / (150 * 0.6 * c.mu);
  const double beta = 150 * a_max * a_max * c.mu / (e_max * c.d * c.d) + 1.75 * a_max * kRhoF * 3 * u_est / c.d;
  c.dt = S * e_max * kRhoF / beta;
  // Settling 0.5 s (quick 0.3 s). A level: the drop overshoots for ~0.07 s as the bed expands,
  // then swings +-2 % with a period of ~0.15-0.2 s (the bed's slugging); the full level is 0.6 s,
  // averaged over its last 0.4 s (quick: 0.2 s, averaged over the last 0.067 s).
  c.settle_steps = quick ? 600 : 2000;
  c.level_steps = quick ? 400 : 2400;
  c.average = quick ? 1.0 / 3 : 2.0 / 3;
  return c;
}

dem::Material fluidized_grain() {
  dem::Material grain = dem::thesis_sand();
  grain.name = "soft sand";
  grain.youngs = 2.5e5;  // softer than the thesis sand (2.5e7): ~10 DEM steps per LBM step
  return grain;
}

// The periodic fluid box with the DEM's bottom wall (the distributor) and side walls.
PeriodicBox make_column(const Column& c, const dem::Material& grain, int substeps) {
  dem::WallSet walls;
  walls.add_plane({0, 0, c.z_wall}, {0, 0, 1});
  // Side walls for the grains only (the DEM has no periodic images): the fluid stays periodic.
  walls.add_plane({0, 0, 0}, {1, 0, 0});
  walls.add_plane({c.Lxy, 0, 0}, {-1, 0, 0});
  walls.add_plane({0, 0, 0}, {0, 1, 0});
  walls.add_plane({0, c.Lxy, 0}, {0, -1, 0});
  FluidChoice fl;
  fl.mu = c.mu;
  return make_box({c.nxy, c.nxy, c.nz}, c.dx, c.dt, fl, substeps, {0, 0, -kG}, grain, std::move(walls));
}

// A loose jittered lattice above the wall, to be settled under gravity; returns the grains.
std::size_t place_grains(const Column& c, dem::DemSystem& dem) {
  const double d = c.d, bed_d = c.bed_d;
  const int per_row = static_cast<int>(std::floor(c.Lxy / (1.1 * d)));
  const double s = c.Lxy / per_row;
  const auto n = static_cast<std::size_t>(std::lround(0.6 * c.A * bed_d * d / c.V));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> J(-0.04 * d, 0.04 * d);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t layer = i / (per_row * per_row), k = i % (per_row * per_row);
    dem.add_particle({(k % per_row + 0.5) * s + J(rng), (k / per_row + 0.5) * s + J(rng),
                      c.z_wall + 0.6 * d + layer * 1.05 * d + J(rng)},
                     {0, 0, 0}, d / 2);
  }
  return n;
}

// The grains' elastic (Hertz) load on the DEM walls, per column area (see Level).
struct WallLoad {
  double plane = 0, side_friction_bound = 0;
};
WallLoad wall_load(const Column& c, const dem::DemSystem& dem) {
  const auto& pd = dem.particles();
  WallLoad w;
  for (std::size_t i = 0; i < pd.size(); ++i) {
    const double r = pd.radius[i];
    const auto& pp = dem.materials().with_wall(pd.material[i]);
    auto hertz = [&](double gap) {  // gap: centre to wall
      const double delta = r - gap;
      return delta > 0 ? 4.0 / 3.0 * pp.e_star * std::sqrt(r) * std::pow(delta, 1.5) : 0.0;
    };
    const dem::Vec3& x = pd.pos[i];
    w.plane += hertz(x.z - c.z_wall);
    w.side_friction_bound += pp.mu_s * (hertz(x.x) + hertz(c.Lxy - x.x) + hertz(x.y) + hertz(c.Lxy - x.y));
  }
  w.plane /= c.A;
  w.side_friction_bound /= c.A;
  return w;
}

// The flow-rate control: the imposed gradient |dp/dz| after every step from the momentum the
// grains received and the error of the mean superficial velocity.
class FlowControl {
 public:
  FlowControl(const Column& c, PeriodicBox& b, FluidParticleCoupler<double>& cp) : c_(c), b_(b), cp_(cp) {}
  // `steps` steps at the target U; G_avg, U_avg: means over the last Column::average of them
  // (NaN: diverged).
  void advance(double U_target, int steps, double& G_avg, double& U_avg, WallLoad* load = nullptr) {
    const double V_box = c_.A * c_.Lz, dt = c_.dt;
    G_avg = 0;
    U_avg = 0;
    int m = 0;
    const int first_averaged = steps - static_cast<int>(std::lround(c_.average * steps));
    for (int t = 0; t < steps; ++t) {
      cp_.set_imposed_pressure_gradient({0, 0, -G_});
      cp_.step();
      const double Um = mean_U();
      const double F = cp_.last_exchange().to_particles[2] / dt;
      G_ = F / V_box + kRhoF * (U_target - Um) / (10 * dt);
      if (!std::isfinite(G_)) { G_avg = NAN; return; }
      if (t >= first_averaged) {
        G_avg += G_;
        U_avg += Um;
        if (load) {
          const WallLoad w = wall_load(c_, *b_.dem);
          load->plane += w.plane;
          load->side_friction_bound += w.side_friction_bound;
        }
        ++m;
      }
    }
    G_avg /= m;
    U_avg /= m;
    if (load) {
      load->plane /= m;
      load->side_friction_bound /= m;
    }
  }

 private:
  double mean_U() const {
    double U = 0;
    for (std::size_t c = 0; c < b_.fluid->num_fluid_cells(); ++c) U += b_.fluid->cell_state(c).u[2];
    return b_.units.velocity_to_si(U / static_cast<double>(b_.fluid->num_fluid_cells()));
  }
  const Column& c_;
  PeriodicBox& b_;
  FluidParticleCoupler<double>& cp_;
  double G_ = 0;  // |dp/dz|, Pa/m
};

// The bed's top (highest centre above the wall) and the solid fraction of its core (centres
// between 2 d above the wall and 2 d below the top).
void bed_state(const Column& c, const dem::DemSystem& dem, double& top, double& alpha_core) {
  const auto& pd = dem.particles();
  const double d = c.d, z_wall = c.z_wall;
  top = 0;
  for (std::size_t i = 0; i < pd.size(); ++i) top = std::max(top, pd.pos[i].z - z_wall);
  const double lo = 2 * d, hi = top - 2 * d;
  std::size_t n = 0;
  for (std::size_t i = 0; i < pd.size(); ++i) n += pd.pos[i].z - z_wall >= lo && pd.pos[i].z - z_wall < hi;
  alpha_core = hi > lo ? n * c.V / (c.A * (hi - lo)) : NAN;
}

// u_mf: Ergun's drop over the bed equals its buoyant weight per area (bisection).
double minimum_fluidization(const Column& c, double alpha, double height, double weight_per_area) {
  double lo = 0, hi = 1;
  for (int it = 0; it < 200; ++it) {
    const double u = 0.5 * (lo + hi);
    (ergun_gradient(alpha, c.mu, c.d, u) * height > weight_per_area ? hi : lo) = u;
  }
  return 0.5 * (lo + hi);
}

// Ergun summed over the z layers of the deposited solid fraction (layer means).
double ergun_on_field(const Column& c, const PeriodicBox& b, const FluidParticleCoupler<double>& cp, double U) {
  const auto al = cp.solid_fraction();
  std::vector<double> layer(c.nz, 0.0);
  for (std::size_t cell = 0; cell < b.fluid->num_fluid_cells(); ++cell) {
    const std::size_t g = b.fluid->grid_index_of(cell);
    layer[g / (static_cast<std::size_t>(c.nxy) * c.nxy)] += al[cell] / (c.nxy * c.nxy);
  }
  double dp = 0;
  for (double a : layer) dp += c.dx * ergun_gradient(std::min(a, 0.64), c.mu, c.d, U);
  return dp;
}

FluidizationResult fluidization_run(const std::vector<double>& u_over_umf, bool quick) {
  const Column col = column(quick);
  const dem::Material grain = fluidized_grain();
  const dem::MaterialTable table({grain}, dem::thesis_wall());
  FluidizationResult r;
  r.substeps = std::max(1, static_cast<int>(std::ceil(col.dt / dem::auto_timestep(table, col.d / 2, 0.05).dt)));
  auto b = make_column(col, grain, r.substeps);
  const std::size_t n = place_grains(col, *b.dem);
  r.grains = n;
  r.weight_per_area = n * col.drho * col.V * kG / col.A;
  CouplerConfig cc;
  cc.drag = &drag::gidaspow;
  // The bed is a few kernel widths tall: the narrowest kernel (one cell) keeps its edges sharp
  // (the kernel smears alpha_s over +-h cells, and Ergun's alpha^2/eps^3 is convex).
  cc.kernel_width = kKernelWidth;
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  FlowControl flow(col, b, cp);
  // Settle with the flow held at zero.
  double g0, u0;
  flow.advance(0, col.settle_steps, g0, u0);
  double top = 0;
  bed_state(col, *b.dem, top, r.alpha_bed);
  r.bed_height = n * col.V / (col.A * r.alpha_bed);
  r.u_mf = minimum_fluidization(col, r.alpha_bed, r.bed_height, r.weight_per_area);
  r.re_mf = kRhoF * r.u_mf * col.d / col.mu;
  for (double f : u_over_umf) {
    Level L;
    L.u_over_umf = f;
    L.U = f * r.u_mf;
    double Gm = 0;
    WallLoad load;
    flow.advance(L.U, col.level_steps, Gm, L.U_measured, &load);
    L.plane_load = load.plane;
    L.side_friction_bound = load.side_friction_bound;
    L.dp = Gm * col.Lz;
    L.dp_ergun = ergun_gradient(r.alpha_bed, col.mu, col.d, L.U) * r.bed_height;
    L.dp_weight = r.weight_per_area;
    L.dp_ergun_field = ergun_on_field(col, b, cp, L.U);
    double a_unused = 0;
    bed_state(col, *b.dem, L.bed_top, a_unused);
    L.bed_top /= col.d;
    r.levels.push_back(L);
    // Long problem: each level as it finishes.
    std::fprintf(stderr, "  fluidization: U/u_mf = %.3g (u_mf = %.4g m/s, alpha_bed = %.3g): dp/weight = %.4f, Ergun/weight = %.4f, "
                 "on the deposited field %.4f, top = %.2f d; walls carry: distributor %.4f, side friction <= %.4f\n", f,
                 r.u_mf, r.alpha_bed, L.dp / L.dp_weight, L.dp_ergun / L.dp_weight, L.dp_ergun_field / L.dp_weight,
                 L.bed_top, L.plane_load / L.dp_weight, L.side_friction_bound / L.dp_weight);
  }
  return r;
}

}  // namespace

std::vector<VerifyRecord> fluidization(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  const std::vector<double> levels =
      o.quick ? std::vector<double>{0.5, 3.0} : std::vector<double>{0.25, 0.5, 0.75, 1.5, 2.0, 3.0, 4.0};
  FluidizationResult r;
  const double wall = time_call([&] { r = fluidization_run(levels, o.quick); });
  const std::string base = "gidaspow water d=0.65mm grains=" + std::to_string(r.grains) +
                           format_value(" alpha_bed=%.3g", r.alpha_bed) + format_value(" H=%.3gd", r.bed_height / 0.65e-3) +
                           format_value(" u_mf=%.3gmm/s", r.u_mf * 1e3) + format_value(" Re_mf=%.3g", r.re_mf);
  bool first = true;
  for (const auto& L : r.levels) {
    const std::string set = base + format_value(" U/u_mf=%.3g", L.u_over_umf);
    if (L.u_over_umf < 1)
      out.push_back(rec(kFluidization, set, "rel_err_dp_vs_ergun", std::abs(L.dp / L.dp_ergun - 1), 0.05, first ? wall : 0));
    else
      out.push_back(rec(kFluidization, set, "rel_err_dp_vs_buoyant_weight", std::abs(L.dp / L.dp_weight - 1), 0.03,
                        first ? wall : 0));
    first = false;
    out.push_back(info(kFluidization, set, "dp_over_weight", L.dp / L.dp_weight));
    out.push_back(info(kFluidization, set, "ergun_over_weight", L.dp_ergun / L.dp_weight));
    out.push_back(info(kFluidization, set, "ergun_on_deposited_field_over_weight", L.dp_ergun_field / L.dp_weight));
    out.push_back(info(kFluidization, set, "U_measured_over_U", L.U_measured / L.U));
    out.push_back(info(kFluidization, set, "bed_top_over_d", L.bed_top));
    out.push_back(info(kFluidization, set, "distributor_load_over_weight", L.plane_load / L.dp_weight));
    out.push_back(info(kFluidization, set, "side_wall_friction_bound_over_weight", L.side_friction_bound / L.dp_weight));
  }
  std::fprintf(stderr, "  %s: %d DEM sub-steps per LBM step, %.1f s\n", kFluidization, r.substeps, wall);
  return out;
}

}  // namespace proppant::app::coupled_problems
