// The coupled step (docs/coupling.md section 5): stiff drag relaxation, momentum exchange,
// modes, coarse graining.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>
#include <set>
#include <utility>

#include "coupling/exchange/coupler.hpp"
#include "coupling/units.hpp"
#include "dem/system.hpp"
#include "lbm/solver.hpp"

using namespace proppant;
using namespace proppant::coupling;
using exchange::CouplerConfig;
using exchange::CouplingMode;
using exchange::FluidParticleCoupler;

namespace {

// A fully periodic box of n^3 cells of 1 mm, fluid of viscosity mu at tau = 0.8; the DEM with
// `walls` (none by default) at dt_LBM / substeps.
struct Box {
  Units units{1, 1, 1};
  std::unique_ptr<lbm::Solver<double>> fluid;
  std::unique_ptr<dem::DemSystem> dem;

  Box(int n, double mu, int substeps, dem::Vec3 gravity, lbm::Vec3 u0 = {0, 0, 0}, dem::WallSet walls = {}) {
    const double dx = 1e-3, rho = 1000, tau = 0.8;
    const double nu_lat = (tau - 0.5) / 3;
    units = Units(dx, nu_lat * dx * dx / (mu / rho), rho);
    lbm::LabelGrid g({n, n, n}, dx, lbm::kFluid);
    g.periodic = {true, true, true};
    lbm::SolverConfig sc;
    sc.collision = lbm::Collision::BGK;
    sc.tau = tau;
    sc.epsilon_field = true;
    sc.force_field = true;
    fluid = std::make_unique<lbm::Solver<double>>(g, sc);
    fluid->initialize_uniform(1.0, {units.velocity_to_lattice(u0[0]), units.velocity_to_lattice(u0[1]),
                                    units.velocity_to_lattice(u0[2])});
    dem::DemConfig dc;
    dc.gravity = gravity;
    dc.dt = units.dt() / substeps;
    dc.threads = 1;
    dem = std::make_unique<dem::DemSystem>(dem::MaterialTable({dem::thesis_sand()}, dem::thesis_wall()),
                                           std::move(walls), dc);
  }

  // Raw lattice momentum sum_q f_q c_q = rho u - F/2 over the fluid cells.
  std::array<double, 3> fluid_momentum() const {
    std::array<double, 3> j{0, 0, 0};
    auto& f = *fluid;
    for (std::size_t c = 0; c < f.num_fluid_cells(); ++c) {
      const auto s = f.cell_state(c);
      for (int a = 0; a < 3; ++a) j[a] += s.rho * s.u[a] - 0.5 * f.force(a)[c];
    }
    return j;
  }
};
}  // namespace

TEST_CASE("100 mesh sand in 0.6 Pa s fluid relaxes to the fluid velocity without overshoot (tau_p < DEM step)") {
  // d = 0.149 mm, rho_s = 2660: tau_p = rho_s d^2 / (18 mu) = 5.5e-6 s. The DEM step is
  // dt_LBM / 10 = 1.67e-5 s, three relaxation times.
  const double mu = 0.6, d = 0.149e-3;
  for (auto mode : {CouplingMode::OneWay, CouplingMode::TwoWay}) {
    CAPTURE(static_cast<int>(mode));
    Box b(8, mu, 10, {0, 0, -9.81}, {0.05, 0, 0});
    const double tau_p = 2660 * d * d / (18 * mu);
    REQUIRE(b.dem->dt() > 2.5 * tau_p);
    b.dem->add_particle({4e-3, 4e-3, 4e-3}, {0, 0, 0}, d / 2);
    CouplerConfig cc;
    cc.drag = &drag::gidaspow;
    cc.mode = mode;
    FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
    CHECK(cp.substeps() == 10);
    double prev = 0;
    for (int s = 0; s < 20; ++s) {
      cp.step();
      const double v = b.dem->particles().vel[0].x;
      const auto& p = cp.particle_fluid()[0];
      const double u = p.u_f[0];  // the fluid velocity the DEM relaxed toward during this step
      // Never past it: the terminal velocity is u + F_x / c, F_x the (tiny) pressure-gradient
      // force along x.
      const double Fx = -std::numbers::pi * d * d * d / 6 * p.grad_p[0];
      CHECK(v <= u + std::max(0.0, Fx / p.drag_coefficient) + 1e-12 * u);
      // Monotone in a frozen fluid; two-way, the grain follows the fluid's own small slow-down
      // where its reaction decelerates it.
      if (mode == CouplingMode::OneWay) CHECK(v >= prev - 1e-14 * u);  // round-off once arrived
      prev = v;
    }
    // After 200 DEM steps (600 tau_p) the grain moves with the fluid.
    const auto& pf = cp.particle_fluid()[0];
    CHECK(std::abs(b.dem->particles().vel[0].x - pf.u_f[0]) < 1e-6 * pf.u_f[0]);
    // Vertically it sits at the balance of drag against weight, buoyancy and the pressure
    // gradient at the fluid velocity interpolated there: v = u_f + F / c.
    const double m = b.dem->particles().mass[0], V = std::numbers::pi * d * d * d / 6;
    const double F = -9.81 * m + 1000 * V * 9.81 - V * pf.grad_p[2];
    CHECK(b.dem->particles().vel[0].z == doctest::Approx(pf.u_f[2] + F / pf.drag_coefficient).epsilon(1e-6));
    // ... close to Stokes's (rho_s - rho_f) g d^2 / (18 mu) = 3.3e-5 m/s relative to the fluid.
    const double vs = (2660 - 1000) * 9.81 * d * d / (18 * mu);
    CHECK(pf.u_f[2] - b.dem->particles().vel[0].z == doctest::Approx(vs).epsilon(0.02));
  }
}

TEST_CASE("two-way exchange: the fluid gains minus the particles' momentum and the change of what it is owed, to round-off") {
  for (const auto& reaction : exchange::drag_reactions())
  for (const auto& scheme : exchange::exchange_schemes()) {
  CAPTURE(scheme.name);
  CAPTURE(reaction.name);
  // No gravity: in a periodic box the weight would accelerate the whole suspension.
  Box b(10, 0.01, 8, {0, 0, 0});
  // 27 grains on a 3.3 mm lattice (no contacts), random positions within their sites and
  // random velocities.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-0.8e-3, 0.8e-3), uv(-0.005, 0.005);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        b.dem->add_particle({(i + 0.5) * 3.33e-3 + ux(rng), (j + 0.5) * 3.33e-3 + ux(rng), (k + 0.5) * 3.33e-3 + ux(rng)},
                            {uv(rng), uv(rng), uv(rng)}, 0.325e-3);
  CouplerConfig cc;
  cc.drag = &drag::di_felice;
  cc.scheme = scheme.scheme;
  cc.reaction = reaction.scheme;
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  std::array<double, 3> owed{0, 0, 0};  // the implicit reaction's remainder, given in the next step
  for (int s = 0; s < 15; ++s) {
    const auto j0 = b.fluid_momentum();
    cp.step();
    const auto j1 = b.fluid_momentum();
    const auto& ex = cp.last_exchange();
    if (reaction.scheme == exchange::DragReaction::Explicit) CHECK(ex.owed_to_fluid == std::array<double, 3>{0, 0, 0});
    // Round-off relative to the exchange's magnitude (all components: one can be near zero).
    double scale = 1e-30;
    for (int a = 0; a < 3; ++a) scale = std::max({scale, std::abs(ex.to_particles[a]), std::abs(ex.owed_to_fluid[a])});
    for (int a = 0; a < 3; ++a) {
      const double fluid_si = b.units.force_to_si(j1[a] - j0[a]) * b.units.dt();
      const double owed_change = ex.owed_to_fluid[a] - owed[a];
      owed[a] = ex.owed_to_fluid[a];
      CHECK(std::abs(ex.to_fluid[a] + ex.to_particles[a] + owed_change) <= 1e-12 * scale);
      // The fluid's momentum is a sum over 1000 cells of populations near 1/18: its round-off
      // is ~1e-16 of the sum of |rho u| per cell, far below the exchange.
      const double roundoff = b.units.force_to_si(1e-14) * b.units.dt();  // 1e-14 lattice momentum
      CHECK(std::abs(fluid_si + ex.to_particles[a] + owed_change) <= 1e-12 * scale + roundoff);
    }
    CHECK(ex.volume_deposited == doctest::Approx(ex.volume_particles).epsilon(1e-13));
    CHECK(ex.missed == 0);
  }
  }
}

TEST_CASE("one-way coupling leaves the fluid untouched and still drags the particles") {
  Box b(8, 0.01, 4, {0, 0, 0}, {0.02, 0, 0});
  b.dem->add_particle({4e-3, 4e-3, 4e-3}, {0, 0, 0}, 0.325e-3);
  CouplerConfig cc;
  cc.mode = CouplingMode::OneWay;
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  const auto j0 = b.fluid_momentum();
  cp.run(5);
  const auto j1 = b.fluid_momentum();
  CHECK(j1[0] == doctest::Approx(j0[0]).epsilon(1e-15));
  CHECK(b.fluid->time_step() == 0);
  CHECK(b.dem->particles().vel[0].x > 0.001);
}

TEST_CASE("coarse-grained parcel: drag is cg^3 times the primary grain's at the same slip") {
  // A parcel of 2 x 0.3 mm in a fluid moving at 1 cm/s, at rest: c = 8 c(0.3 mm) with Stokes.
  Box b(8, 0.01, 4, {0, 0, 0}, {0.01, 0, 0});
  b.dem->add_particle({4e-3, 4e-3, 4e-3}, {0, 0, 0}, 0.3e-3);  // parcel diameter 0.6 mm
  CouplerConfig cc;
  cc.drag = &drag::stokes;
  cc.coarse_graining = 2;
  cc.mode = CouplingMode::OneWay;
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  cp.step();
  CHECK(cp.particle_fluid()[0].drag_coefficient == doctest::Approx(8 * 3 * std::numbers::pi * 0.01 * 0.3e-3).epsilon(1e-12));
}

TEST_CASE("coupler refuses an LBM step that is not a whole number of DEM steps") {
  Box b(6, 0.01, 4, {0, 0, 0});
  CouplerConfig cc;
  cc.dem_substeps = 3;
  CHECK_THROWS_AS(FluidParticleCoupler<double>(*b.fluid, *b.dem, b.units, cc), std::invalid_argument);
}

TEST_CASE("drag stiffness reports beta dt / (eps rho_f) of the explicit fluid-side drag") {
  // One grain at rest in fluid at rest, Stokes drag c = 3 pi mu d, kernel half-width 1.5
  // cells: the largest cell weight w_max gives c w_max dt / (eps rho_f dx^3).
  Box b(8, 0.01, 4, {0, 0, 0});
  b.dem->add_particle({4e-3, 4e-3, 4e-3}, {0, 0, 0}, 0.325e-3);
  CouplerConfig cc;
  cc.drag = &drag::stokes;
  cc.kernel_width = 1.5 / 0.65;  // h = 1.5 cells
  cc.scheme = exchange::ExchangeScheme::Pair;  // the weights below are the pair scheme's
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  cp.step();
  // Centre at a cell corner (4 mm on 1 mm cells): per axis the cell centres lie at 0.5 and 1.5
  // cells on either side, weights bell(0.5) and bell(1.5) = 0, so the 8 cells around the
  // corner share the top weight (bell(0.5) / (2 bell(0.5)))^3 = 1/8.
  const double w1 = 0.5 * (1 + std::cos(std::numbers::pi * 0.5 / 1.5)), w2 = 0.5 * (1 + std::cos(std::numbers::pi * 1.5 / 1.5));
  const double axis_sum = 2 * w1 + 2 * w2;  // cells at -1.5, -0.5, 0.5, 1.5 (w2 = 0)
  const double w_max = std::pow(w1 / axis_sum, 3);
  const double c = 3 * std::numbers::pi * 0.01 * 0.65e-3;
  const double eps = b.fluid->epsilon()[cp.last_exchange().drag_stiffness_cell];
  const double expect = c * w_max * b.units.dt() / (eps * 1000 * 1e-9);
  CHECK(cp.last_exchange().max_drag_stiffness == doctest::Approx(expect).epsilon(1e-10));
}

TEST_CASE("drag stiffness with the separable scheme: the largest composite weight, computed by hand") {
  // Grain at a cell corner (4 mm on 1 mm cells): per axis the trilinear step gives 1/2 to the
  // two cells either side; the bell pass at h = 1.5 (taps b(0) = 1, b(+-1) = 1/4, line sum
  // N = 3/2 in the open periodic box) gives each of them (1/2 + 1/8) / (3/2) = 5/12, the top
  // weight of the composite kernel is (5/12)^3.
  Box b(8, 0.01, 4, {0, 0, 0});
  b.dem->add_particle({4e-3, 4e-3, 4e-3}, {0, 0, 0}, 0.325e-3);
  CouplerConfig cc;
  cc.drag = &drag::stokes;
  cc.kernel_width = 1.5 / 0.65;  // h = 1.5 cells
  cc.scheme = exchange::ExchangeScheme::Separable;
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  cp.step();
  const double w_max = std::pow(5.0 / 12.0, 3);
  const double c = 3 * std::numbers::pi * 0.01 * 0.65e-3;
  const double eps = b.fluid->epsilon()[cp.last_exchange().drag_stiffness_cell];
  CHECK(cp.last_exchange().max_drag_stiffness == doctest::Approx(c * w_max * b.units.dt() / (eps * 1000 * 1e-9)).epsilon(1e-10));
  // The same weights deposit the volume: the cell's solid fraction is V w_max / dx^3.
  CHECK(cp.last_exchange().max_solid_fraction == doctest::Approx(std::numbers::pi / 6 * std::pow(0.65e-3, 3) * w_max / 1e-9).epsilon(1e-10));
}

TEST_CASE("cell_moments agrees with cell_state for Newtonian and power-law fluid") {
  // The coupler reads rho, u and nu with the cheaper cell_moments(); for a power law its
  // viscosity is the one of the shear rate the last collision solved.
  for (bool pl : {false, true}) {
    lbm::LabelGrid g({12, 8, 6}, 1.0, lbm::kFluid);
    for (int k = 0; k < 6; ++k)
      for (int i = 0; i < 12; ++i) g.at(i, 0, k) = g.at(i, 7, k) = lbm::kSolid;
    g.periodic = {true, false, true};
    lbm::SolverConfig sc;
    sc.tau = 0.9;
    sc.power_law = pl;
    sc.power_law_params = {0.05, 0.7, 0.01, 0.5};
    sc.body_force = {1e-5, 0, 0};
    lbm::Solver<double> s(g, sc);
    s.run(200);
    for (std::size_t c = 0; c < s.num_fluid_cells(); c += 7) {
      const auto a = s.cell_state(c), b = s.cell_moments(c);
      CHECK(b.rho == doctest::Approx(a.rho).epsilon(1e-14));
      CHECK(b.u[0] == doctest::Approx(a.u[0]).epsilon(1e-12));
      // The kernel's warm start is its accepted solve (|dx| < 1e-3, error < 2.5e-10 in ln gamma).
      CHECK(b.nu == doctest::Approx(a.nu).epsilon(pl ? 1e-6 : 1e-14));
    }
  }
}

TEST_CASE("with a closure cell_moments gives the fluid's power-law viscosity of the warm start and cell_state the total") {
  // Smagorinsky (recursive regularized) and QR (central moment): the eddy viscosity is the
  // closure's, not the fluid's; the coupling's drag reads the fluid's (docs/coupling.md 4).
  for (int closure = 0; closure < 2; ++closure) {
    CAPTURE(closure);
    lbm::LabelGrid g({12, 8, 6}, 1.0, lbm::kFluid);
    for (int k = 0; k < 6; ++k)
      for (int i = 0; i < 12; ++i) g.at(i, 0, k) = g.at(i, 7, k) = lbm::kSolid;
    g.periodic = {true, false, true};
    lbm::SolverConfig sc;
    sc.power_law = true;
    sc.power_law_params = {0.05, 0.7, 0.01, 0.5};
    sc.body_force = {1e-4, 0, 0};
    if (closure == 0) {
      sc.collision = lbm::Collision::RecursiveRegularized;
      sc.smagorinsky = 0.3;
    } else {
      sc.collision = lbm::Collision::CentralMoment;
      sc.qr = 0.3;
    }
    lbm::Solver<double> s(g, sc);
    s.run(300);
    const auto warm = s.state_arrays().warm_start;
    int eddy = 0;
    for (std::size_t c = 0; c < s.num_fluid_cells(); c += 5) {
      const auto a = s.cell_state(c), b = s.cell_moments(c);
      CHECK(b.rho == doctest::Approx(a.rho).epsilon(1e-14));
      CHECK(b.u[0] == doctest::Approx(a.u[0]).epsilon(1e-12));
      CHECK(b.nu == doctest::Approx(s.power_law()->viscosity(std::exp(double(warm[c])))).epsilon(1e-14));
      CHECK(b.nu <= a.nu * (1 + 1e-9));  // the total viscosity holds the eddy part on top
      eddy += a.nu > b.nu * (1 + 1e-6);
    }
    // Smagorinsky acts wherever there is shear; QR's invariant vanishes in a plane shear flow.
    if (closure == 0) CHECK(eddy > 0);
  }
}

TEST_CASE("separable exchange: cells that particles leave get eps = 1 and no force again") {
  // Grains settling through a periodic box cross several cells; the coupler resets and writes
  // only the cells of this and the last step's depositions, so a stale value would show as a
  // fluid fraction that is not 1 - alpha_s or a force density summing to more than the
  // momentum handed to the fluid.
  // 24^3 cells, grains in the middle (x, y) starting high: the regions stay clear of the
  // periodic seams, so they are smaller than the box and move with the grains.
  Box b(24, 0.01, 8, {0, 0, -9.81});
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> ux(10e-3, 14e-3), uz(17e-3, 19e-3);
  for (int i = 0; i < 6; ++i) b.dem->add_particle({ux(rng), ux(rng), uz(rng)}, {0, 0, 0}, 0.325e-3);
  CouplerConfig cc;
  cc.scheme = exchange::ExchangeScheme::Separable;
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  const double scale = b.units.force_to_lattice(1.0 / b.units.dt());
  const auto z0 = b.dem->particles().pos[0].z;
  for (int s = 0; s < 30; ++s) {
    cp.step();
    const auto alpha = cp.solid_fraction();
    const auto eps = b.fluid->epsilon();
    std::size_t wrong = 0;
    for (std::size_t c = 0; c < alpha.size(); ++c) wrong += eps[c] != std::max(1.0 - alpha[c], cc.eps_min_fluid);
    CHECK(wrong == 0);
    const auto& ex = cp.last_exchange();
    for (int a = 0; a < 3; ++a) {
      double sum = 0, mag = 0;
      for (double f : b.fluid->force(a)) {
        sum += f;
        mag += std::abs(f);
      }
      CHECK(std::abs(sum / scale - ex.to_fluid[a]) <= 1e-12 * (mag / scale) + 1e-30);
    }
  }
  // The grains moved by more than two cells.
  CHECK(std::abs(b.dem->particles().pos[0].z - z0) > 2e-3);
}

TEST_CASE("separable exchange with a continuous size range: a few groups of passes, volume still exact") {
  // 300 grains of diameters uniform in [0.3, 1.2] mm: exact widths would make one group (one
  // set of passes) per grain; on a grid of 8 steps per octave they make at most 17.
  Box b(16, 0.01, 4, {0, 0, 0});
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> ux(0.5e-3, 15.5e-3), ud(0.3e-3, 1.2e-3);
  for (int i = 0; i < 300; ++i) b.dem->add_particle({ux(rng), ux(rng), ux(rng)}, {0, 0, 0}, 0.5 * ud(rng));
  for (int steps : {0, 8}) {
    CAPTURE(steps);
    CouplerConfig cc;
    cc.scheme = exchange::ExchangeScheme::Separable;
    cc.half_width_steps_per_octave = steps;
    FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
    cp.refresh_solid_fraction();
    // Exact widths: one group per distinct max(3 d / dx, 1) (the grains below 1/3 mm share h = 1).
    std::set<double> distinct;
    for (double r : b.dem->particles().radius) distinct.insert(std::max(3 * 2 * r / 1e-3, 1.0));
    if (steps == 0) CHECK(cp.exchange_groups() == distinct.size());
    else CHECK(cp.exchange_groups() <= 17);
    const auto& ex = cp.last_exchange();
    CHECK(std::abs(ex.volume_deposited / ex.volume_particles - 1) <= 1e-12);
  }
}

TEST_CASE("the DEM's planes reach the kernel: grains on a distributor deposit their whole volume in front of it, both schemes") {
  // A distributor at z = 2 mm and a side wall at x = 0 for the grains only (the fluid stays
  // periodic), grains of 0.65 mm next to both (kernel 3 d: h = 1.95 cells; docs/coupling.md 2.1).
  const int n = 8;
  const double dx = 1e-3, d = 0.65e-3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(0.3e-3, 1.5e-3), uy(0, n * dx), uz(2.3e-3, 5e-3);
  std::vector<dem::Vec3> at;
  for (int i = 0; i < 12; ++i) at.push_back({ux(rng), uy(rng), i < 4 ? 2.33e-3 : uz(rng)});
  for (auto scheme : {exchange::ExchangeScheme::Pair, exchange::ExchangeScheme::Separable}) {
    CAPTURE(static_cast<int>(scheme));
    dem::WallSet walls;
    walls.add_plane({0, 0, 2 * dx}, {0, 0, 1});
    walls.add_plane({0, 0, 0}, {1, 0, 0});
    Box b(n, 1e-3, 10, {0, 0, -9.81}, {0, 0, 0}, std::move(walls));
    for (const auto& x : at) b.dem->add_particle(x, {0, 0, 0}, d / 2);
    CouplerConfig cc;
    cc.drag = &drag::gidaspow;
    cc.scheme = scheme;
    FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
    CHECK(!cp.support().periodic[0]);
    CHECK(cp.support().periodic[1]);
    CHECK(!cp.support().periodic[2]);
    cp.refresh_solid_fraction();
    const auto alpha = cp.solid_fraction();
    double deposited = 0;
    for (std::size_t c = 0; c < alpha.size(); ++c) {
      const auto gi = b.fluid->grid_index_of(c);
      const std::size_t i = gi % n, k = gi / (n * n);
      if (k < 2 || i >= 5) CHECK(alpha[c] == 0.0);  // behind the distributor, or past the side wall
      deposited += alpha[c] * dx * dx * dx;
    }
    CHECK(deposited == doctest::Approx(at.size() * std::numbers::pi * d * d * d / 6).epsilon(1e-12));
    CHECK(cp.last_exchange().missed == 0);
    // A coupled step keeps it so.
    cp.step();
    CHECK(cp.last_exchange().volume_deposited == doctest::Approx(cp.last_exchange().volume_particles).epsilon(1e-12));
  }
}
