// The solver on small grids: periodic faces, Guo forcing, bounce-back, inlet/outlet, the AA
// pattern's two parities, field output and the divergence guard.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "lbm/d3q19.hpp"
#include "lbm/solver.hpp"

using namespace proppant::lbm;

namespace {
LabelGrid periodic_box(int n) {
  LabelGrid g({n, n, n}, 1.0, kFluid);
  g.periodic = {true, true, true};
  return g;
}
LabelGrid closed_box(int n) {
  LabelGrid g({n, n, n}, 1.0, kSolid);
  for (int k = 1; k < n - 1; ++k)
    for (int j = 1; j < n - 1; ++j)
      for (int i = 1; i < n - 1; ++i) g.at(i, j, k) = kFluid;
  return g;
}
// A channel of n_across cells between walls at y = 0 and n_across + 1, periodic in z, nx voxels
// long: inlet at x = 0, outlet at x = nx - 1.
LabelGrid channel(int nx, int n_across) {
  LabelGrid g({nx, n_across + 2, 1}, 1.0, kSolid);
  g.periodic = {false, false, true};
  for (int j = 1; j <= n_across; ++j) {
    for (int i = 1; i < nx - 1; ++i) g.at(i, j, 0) = kFluid;
    g.at(0, j, 0) = inlet_label(0);
    g.at(nx - 1, j, 0) = outlet_label(0);
  }
  return g;
}
// The developed (parabolic) channel profile of mean u_mean in row j, vanishing on the half-way
// walls y = 0.5 and n_across + 0.5.
double channel_profile(int j, int n_across, double u_mean) {
  const double y = (j - 0.5) / n_across;
  return 6 * u_mean * y * (1 - y);
}
// The developed channel flow of `channel` at mean velocity 0.05, fed with its own parabola
// through the inlet, extrapolation outlet at density 1, run for `steps` from the developed state.
std::unique_ptr<Solver<double>> developed_channel_flow(const LabelGrid& g, int n_across, Collision c, double tau,
                                                       int steps) {
  auto profile = [n_across](int j) { return channel_profile(j, n_across, 0.05); };
  SolverConfig cfg;
  cfg.collision = c;
  cfg.outlet = OutletScheme::NonEquilibriumExtrapolation;
  cfg.tau = tau;
  auto s = std::make_unique<Solver<double>>(g, cfg);
  s->set_inlet_profile(0, [&](int, int j, int) { return Vec3{profile(j), 0, 0}; });
  s->set_outlet_density(0, 1.0);
  s->initialize([&](int, int j, int, double& rho, Vec3& u) { rho = 1.0; u = {profile(j), 0, 0}; });
  s->run(steps);
  return s;
}
}  // namespace

TEST_CASE("solver: constant Guo force in a periodic box accelerates uniformly, every operator") {
  for (Collision c : {Collision::BGK, Collision::TRT, Collision::Regularized}) {
    SolverConfig cfg;
    cfg.collision = c;
    cfg.tau = 0.7;
    cfg.body_force = {1e-5, -2e-5, 3e-5};
    Solver<double> s(periodic_box(5), cfg);
    s.run(7);
    // sum f c grows by F per step; u = (sum f c + F/2) / rho  ->  u = F (t + 1/2).
    for (std::size_t x = 0; x < s.num_fluid_cells(); x += 13) {
      const auto st = s.cell_state(x);
      CHECK(st.rho == doctest::Approx(1.0).epsilon(1e-13));
      for (int a = 0; a < 3; ++a) CHECK(st.u[a] == doctest::Approx(cfg.body_force[a] * 7.5).epsilon(1e-10));
    }
  }
}

TEST_CASE("solver: per-cell force field equals the constant force it repeats (float too)") {
  SolverConfig a;
  a.body_force = {2e-5, 0, 0};
  SolverConfig b;
  b.force_field = true;
  Solver<float> sa(periodic_box(4), a);
  Solver<float> sb(periodic_box(4), b);
  for (auto& f : sb.force(0)) f = 2e-5;
  sa.run(5);
  sb.run(5);
  CHECK(sb.cell_state(3).u[0] == doctest::Approx(sa.cell_state(3).u[0]).epsilon(1e-6));
  CHECK(sa.cell_state(3).u[0] == doctest::Approx(2e-5 * 5.5).epsilon(1e-4));
}

TEST_CASE("solver: an implicit friction damps a uniform flow by the Crank-Nicolson factor for any K and the force field returns what it applied") {
  // j' = j (1 - K/2) / (1 + K/2) per step (docs/lbm.md "Forcing: implicit linear friction"):
  // bounded for K far above the explicit limit 2.
  for (double K : {0.5, 4.0, 100.0}) {
    CAPTURE(K);
    SolverConfig cfg;
    cfg.tau = 0.8;
    cfg.force_field = true;
    Solver<double> s(periodic_box(4), cfg);
    const double u0 = 0.01;
    s.initialize_uniform(1.0, {u0, 0, 0});
    for (auto& k : s.friction()) k = K;
    const double r = (1 - K / 2) / (1 + K / 2);
    double j = u0;
    for (int step = 0; step < 2; ++step) {  // both parities
      const double u = j / (1 + K / 2);     // the velocity the collision used
      // The explicit part F' = 0 for every step: the last step left its applied force there.
      for (int a = 0; a < 3; ++a)
        for (auto& f : s.force(a)) f = 0;
      s.step();
      j *= r;
      for (std::size_t x = 0; x < s.num_fluid_cells(); x += 7) {
        const auto st = s.cell_state(x);
        CHECK(st.rho == doctest::Approx(1.0).epsilon(1e-14));
        CHECK(s.force(0)[x] == doctest::Approx(-K * u).epsilon(1e-12));
        CHECK(st.rho * st.u[0] - 0.5 * s.force(0)[x] == doctest::Approx(j).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("solver: add_momentum changes a cell's momentum by dj and leaves its mass, on both parities") {
  SolverConfig cfg;
  cfg.tau = 0.8;
  Solver<double> s(periodic_box(4), cfg);
  for (int step = 0; step < 2; ++step) {
    s.step();
    const std::size_t x = 5;
    const auto a = s.cell_state(x);
    s.add_momentum(x, {1e-4, -2e-4, 3e-4});
    const auto b = s.cell_state(x);
    CHECK(b.rho == doctest::Approx(a.rho).epsilon(1e-15));
    CHECK(b.rho * b.u[0] - a.rho * a.u[0] == doctest::Approx(1e-4).epsilon(1e-10));
    CHECK(b.rho * b.u[1] - a.rho * a.u[1] == doctest::Approx(-2e-4).epsilon(1e-10));
    CHECK(b.rho * b.u[2] - a.rho * a.u[2] == doctest::Approx(3e-4).epsilon(1e-10));
  }
}

TEST_CASE("solver: a periodic uniform flow stays uniform (no spurious boundary)") {
  SolverConfig cfg;
  Solver<double> s(periodic_box(6), cfg);
  s.initialize_uniform(1.0, {0.05, 0.02, -0.01});
  s.run(11);
  for (std::size_t x = 0; x < s.num_fluid_cells(); ++x) {
    const auto st = s.cell_state(x);
    CHECK(st.u[0] == doctest::Approx(0.05).epsilon(1e-12));
    CHECK(st.u[2] == doctest::Approx(-0.01).epsilon(1e-12));
  }
}

TEST_CASE("solver: half-way bounce-back walls keep a closed box at rest and stop a flow") {
  SolverConfig cfg;
  cfg.collision = Collision::TRT;
  Solver<double> s(closed_box(8), cfg);
  const auto& g = s.graph();
  // A cell next to the x- wall reads direction +x (q = 1) from its own slot.
  const std::size_t x = s.cell_of(s.grid().index(1, 3, 3));
  CHECK(g.addr[(1 - 1) * g.n_pad + x] == 1 * g.n_pad + x);
  s.initialize_uniform(1.0, {0.03, 0, 0});
  const double m0 = s.total_mass();
  s.run(400);
  CHECK(s.total_mass() == doctest::Approx(m0).epsilon(1e-13));
  double umax = 0;
  for (std::size_t c = 0; c < s.num_fluid_cells(); ++c) umax = std::max(umax, std::abs(s.cell_state(c).u[0]));
  CHECK(umax < 3e-3);
}

TEST_CASE("solver: even and odd steps give the same physics (flow along x equals flow along y)") {
  // Body-force channel flow along x between walls normal to y, and the rotated problem.
  auto run = [](bool along_x, int steps) {
    LabelGrid g(along_x ? std::array<int, 3>{1, 8, 1} : std::array<int, 3>{8, 1, 1}, 1.0, kFluid);
    g.periodic = {!along_x, along_x, true};
    g.periodic[along_x ? 1 : 0] = false;
    if (along_x) { g.at(0, 0, 0) = kSolid; g.at(0, 7, 0) = kSolid; }
    else { g.at(0, 0, 0) = kSolid; g.at(7, 0, 0) = kSolid; }
    g.periodic[along_x ? 0 : 1] = true;
    SolverConfig cfg;
    cfg.collision = Collision::BGK;
    cfg.tau = 0.9;
    cfg.body_force = along_x ? Vec3{1e-5, 0, 0} : Vec3{0, 1e-5, 0};
    Solver<double> s(g, cfg);
    s.run(steps);
    return s.cell_state(s.cell_of(along_x ? g.index(0, 2, 0) : g.index(2, 0, 0))).u[along_x ? 0 : 1];
  };
  for (int steps : {37, 38}) CHECK(run(true, steps) == doctest::Approx(run(false, steps)).epsilon(1e-13));
  // Odd and even step counts straddle the same smooth history.
  CHECK(run(true, 38) > run(true, 37));
}

TEST_CASE("solver: velocity inlet and pressure outlet carry the prescribed mass flux") {
  // Channel x in [1, 30], walls at y = 0 and 5, periodic z; inlet voxels at x = 0, outlet at 31.
  LabelGrid g({32, 6, 1}, 1.0, kSolid);
  g.periodic = {false, false, true};
  for (int j = 1; j < 5; ++j) {
    for (int i = 1; i < 31; ++i) g.at(i, j, 0) = kFluid;
    g.at(0, j, 0) = inlet_label(0);
    g.at(31, j, 0) = outlet_label(0);
  }
  for (Collision c : {Collision::BGK, Collision::TRT, Collision::Regularized, Collision::RecursiveRegularized})
  for (OutletScheme outlet : {OutletScheme::NonEquilibriumExtrapolation, OutletScheme::AntiBounceBack}) {
    CAPTURE(static_cast<int>(c));
    CAPTURE(static_cast<int>(outlet));
    SolverConfig cfg;
    cfg.collision = c;
    cfg.outlet = outlet;
    cfg.tau = 0.8;
    Solver<double> s(g, cfg);
    REQUIRE(s.num_inlets() == 1);
    REQUIRE(s.num_outlets() == 1);
    s.set_inlet_velocity(0, {0.02, 0, 0});
    s.set_outlet_density(0, 1.0);
    s.run(6000);
    // Mass in per step = rho0 u per inlet face, less u/6 at each of the two cells whose
    // diagonal inlet link would start in the wall voxel (a half-way link there is a wall).
    const double q_in = 0.02 * (4 - 2.0 / 6);
    CHECK(-s.inlet_flux(0) == doctest::Approx(q_in).epsilon(1e-12));
    CHECK(s.outlet_flux(0) == doctest::Approx(q_in).epsilon(1e-6));
    // Upstream the density is higher (pressure drop). Anti-bounce-back imposes the outlet density
    // at the half-way face, so the last cell holds it to 2e-3 (the bound this test always had);
    // extrapolation imposes it at the outlet voxel's centre, one cell further, so the last cell
    // sits above it by about one cell's pressure drop (mean drop (rho_in - r30) / 29; measured
    // 1.07-1.08 of it here, 4 cells across; the developed-channel test below checks the line to
    // 0.2 of a cell's drop).
    const double r30 = s.cell_state(s.cell_of(g.index(30, 2, 0))).rho;
    const double rho_in = s.cell_state(s.cell_of(g.index(1, 2, 0))).rho;
    CHECK(rho_in > r30);
    if (outlet == OutletScheme::AntiBounceBack) CHECK(std::abs(r30 - 1.0) < 2e-3);
    else CHECK(std::abs(r30 - 1.0) < 1.2 * (rho_in - r30) / 29);
    CHECK(s.check().ok);
  }
}

TEST_CASE("solver: the extrapolation outlet continues a developed channel's linear pressure to its last cell, in every row") {
  // Channel of 8 cells across (walls at y = 0 and 9), periodic z, 60 cells long, fed with the
  // developed (parabolic) profile, so the flow and its pressure gradient are the same all along.
  // The pressure a row's last cell should hold is the straight line fitted through that row's
  // cells 20-45 (away from both patches), extended to cell 60. Measured (BGK, tau 0.8): 0.03 of
  // a cell's pressure drop at worst; copying each cell's own state into its diagonal links
  // instead (lbm/solver.cpp build_extrapolation_sources) gave 4.6 cells' drop.
  const int nx = 62, n_across = 8;
  const LabelGrid g = channel(nx, n_across);
  for (Collision c : {Collision::BGK, Collision::RecursiveRegularized}) {
    CAPTURE(static_cast<int>(c));
    const auto solver = developed_channel_flow(g, n_across, c, 0.8, 20000);
    const Solver<double>& s = *solver;
    REQUIRE(s.check().ok);
    double worst = 0, drop_per_cell = 0;
    for (int j = 1; j <= n_across; ++j) {
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      int n = 0;
      for (int i = 20; i <= 45; ++i, ++n) {
        const double r = s.cell_state(s.cell_of(g.index(i, j, 0))).rho;
        sx += i; sy += r; sxx += double(i) * i; sxy += i * r;
      }
      const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), icpt = (sy - slope * sx) / n;
      const double last = s.cell_state(s.cell_of(g.index(nx - 2, j, 0))).rho;
      worst = std::max(worst, std::abs(last - (icpt + slope * (nx - 2))));
      drop_per_cell = std::max(drop_per_cell, -slope);
    }
    CAPTURE(worst);
    CAPTURE(drop_per_cell);
    CHECK(drop_per_cell > 0);
    CHECK(worst < 0.2 * drop_per_cell);
  }
}

TEST_CASE("solver: a developed inlet profile enters a channel undisturbed: the first cells hold the profile at a level pressure") {
  // The developed channel above at tau = 0.52 (where a non-equilibrium is barely damped), fed
  // with its own parabola. A diagonal inlet link takes the velocity where it crosses the inlet
  // face, half-way between its two columns (lbm/solver.cpp set_inlet_profile); taking the side
  // column's alone fed the cells next to the walls too much and the centre too little, and the
  // first cells' pressure then rang across the channel by 19-131 cells' drop (BGK; 6-29 recursive
  // regularized) and their velocity was 5-13 % of the peak off the profile; now at most 3.3 and
  // 1.3 cells' drop and 2 % (the channel's own error at this tau).
  const int nx = 42, n_across = 8;
  const LabelGrid g = channel(nx, n_across);
  auto profile = [&](int j) { return channel_profile(j, n_across, 0.05); };
  for (Collision c : {Collision::BGK, Collision::RecursiveRegularized}) {
    CAPTURE(static_cast<int>(c));
    const auto solver = developed_channel_flow(g, n_across, c, 0.52, 20000);
    const Solver<double>& s = *solver;
    REQUIRE(s.check().ok);
    auto rho = [&](int i, int j) { return s.cell_state(s.cell_of(g.index(i, j, 0))).rho; };
    const double drop_per_cell = (rho(10, 4) - rho(30, 4)) / 20;
    REQUIRE(drop_per_cell > 0);
    for (int i = 1; i <= 3; ++i) {
      double lo = 1e9, hi = -1e9, worst_u = 0;
      for (int j = 1; j <= n_across; ++j) {
        lo = std::min(lo, rho(i, j));
        hi = std::max(hi, rho(i, j));
        const double u = s.cell_state(s.cell_of(g.index(i, j, 0))).u[0];
        worst_u = std::max(worst_u, std::abs(u - profile(j)) / profile(n_across / 2));
      }
      CAPTURE(i);
      CAPTURE((hi - lo) / drop_per_cell);
      CAPTURE(worst_u);
      CHECK(hi - lo < 5 * drop_per_cell);
      CHECK(worst_u < 0.03);
    }
  }
}

TEST_CASE("solver: inlet profile per voxel, grid fields and writable epsilon") {
  LabelGrid g({6, 5, 1}, 1.0, kSolid);
  g.periodic = {false, false, true};
  for (int j = 1; j < 4; ++j) {
    for (int i = 1; i < 5; ++i) g.at(i, j, 0) = kFluid;
    g.at(0, j, 0) = inlet_label(0);
    g.at(5, j, 0) = outlet_label(0);
  }
  SolverConfig cfg;
  cfg.epsilon_field = true;
  Solver<double> s(g, cfg);
  CHECK(s.inlet_voxels(0).size() == 3);
  s.set_inlet_profile(0, [](int, int j, int) { return Vec3{0.01 * j, 0, 0}; });
  REQUIRE(s.epsilon().size() == s.num_fluid_cells());
  for (auto& e : s.epsilon()) e = 0.9;
  s.initialize_uniform();
  s.run(3);
  const GridFields f = s.grid_fields();
  CHECK(f.velocity.size() == 3 * g.size());
  CHECK(f.label[g.index(0, 1, 0)] == inlet_label(0));
  CHECK(f.epsilon[g.index(2, 2, 0)] == doctest::Approx(0.9));
  CHECK(f.density[g.index(0, 0, 0)] == 0.0);
  CHECK(f.viscosity[g.index(2, 2, 0)] == doctest::Approx((0.8 - 0.5) / 3));
  // The inlet flux is the sum over inlet links of 6 w_q c_q . u_link. A diagonal link's u_link is
  // the mean of its two columns'; with walls at both sides of the patch the diagonals pair up, so
  // the sum is the same as with each link taking its own voxel's velocity.
  double expect = 0;
  for (const auto& lk : s.graph().links)
    if (!lk.outlet) expect += 6 * kW[lk.q] * kC[lk.q][0] * 0.01 * ((lk.voxel / g.n[0]) % g.n[1]);
  CHECK(expect > 0.04);
  CHECK(-s.inlet_flux(0) == doctest::Approx(expect).epsilon(1e-12));
}

TEST_CASE("solver: divergence guard names the cell, step, tau and reason") {
  SolverConfig cfg;
  cfg.collision = Collision::BGK;
  cfg.tau = 0.6;
  Solver<double> s(closed_box(7), cfg);
  s.initialize([](int i, int j, int k, double& rho, Vec3& u) {
    rho = (i == 3 && j == 2 && k == 4) ? 50.0 : 1.0;
    u = {0, 0, 0};
  });
  Diagnosis d = s.check();
  CHECK_FALSE(d.ok);
  CHECK(d.step == 0);
  CHECK(d.reason == "density out of bounds");
  CHECK(d.ijk == std::array<int, 3>{3, 2, 4});
  CHECK(d.rho == doctest::Approx(50.0));
  CHECK(d.tau == doctest::Approx(0.6));
  CHECK(d.message().find("diverged") != std::string::npos);
  s.initialize([](int i, int j, int k, double& rho, Vec3& u) {
    rho = 1.0;
    u = {(i == 2 && j == 5 && k == 1) ? NAN : 0.0, 0, 0};
  });
  d = s.check();
  CHECK_FALSE(d.ok);
  CHECK(d.reason == "NaN/Inf");
  CHECK(d.ijk == std::array<int, 3>{2, 5, 1});
  s.initialize_uniform(1.0, {0.9, 0, 0});
  d = s.check();
  CHECK_FALSE(d.ok);
  CHECK(d.reason == "Mach above limit");
  CHECK(d.mach == doctest::Approx(0.9 * std::sqrt(3.0)).epsilon(1e-12));
}

TEST_CASE("solver: power-law viscosity follows the local shear rate") {
  // Shear flow u_x(y) in a periodic box; viscosity must be k gamma^(n-1) where unclamped.
  LabelGrid g({1, 32, 1}, 1.0, kFluid);
  g.periodic = {true, true, true};
  SolverConfig cfg;
  cfg.collision = Collision::TRT;
  cfg.power_law = true;
  cfg.power_law_params = {0.02, 0.6, 1e-3, 0.5};
  Solver<double> s(g, cfg);
  s.initialize([](int, int j, int, double& rho, Vec3& u) { rho = 1; u = {0.01 * std::sin(2 * std::numbers::pi * j / 32), 0, 0}; });
  s.run(20);
  int checked = 0;
  for (int j = 0; j < 32; ++j) {
    const auto st = s.cell_state(s.cell_of(g.index(0, j, 0)));
    const double nu = std::clamp(0.02 * std::pow(st.shear_rate, -0.4), 1e-3, 0.5);
    CHECK(st.nu == doctest::Approx(nu).epsilon(1e-8));
    checked += st.shear_rate > 1e-4;
  }
  CHECK(checked > 16);
}

TEST_CASE("solver: bytes_estimate, what proppant check plans with, bounds the memory the solver holds, short by the mixed blocks it does not have") {
  // A periodic box, a walled slot with an inlet and an outlet, and a T of thin segments across
  // both axes, with and without the per-cell fields: the estimate counts every block as mixed
  // (72 B per cell of address copies); without that allowance the rest is within 3 percent.
  LabelGrid box = periodic_box(32);
  LabelGrid slot({64, 10, 34}, 1.0, kSolid);
  for (int k = 1; k < 33; ++k)
    for (int j = 1; j < 9; ++j) {
      for (int i = 1; i < 63; ++i) slot.at(i, j, k) = kFluid;
      slot.at(0, j, k) = inlet_label(0);
      slot.at(63, j, k) = outlet_label(0);
    }
  LabelGrid tee({50, 50, 10}, 1.0, kSolid);
  for (int k = 1; k < 9; ++k) {
    for (int i = 1; i < 49; ++i)
      for (int j = 21; j < 29; ++j) tee.at(i, j, k) = kFluid;
    for (int j = 1; j < 49; ++j)
      for (int i = 41; i < 49; ++i) tee.at(i, j, k) = kFluid;
    for (int j = 21; j < 29; ++j) tee.at(0, j, k) = inlet_label(0);
    for (int i = 41; i < 49; ++i) tee.at(i, 0, k) = outlet_label(0), tee.at(i, 49, k) = outlet_label(1);
  }
  for (const LabelGrid* g : {&box, &slot, &tee})
    for (bool fields : {false, true}) {
      SolverConfig cfg;
      cfg.tau = 0.8;
      cfg.power_law = fields;
      cfg.power_law_params = {0.05, 0.727, 1e-3, 0.5};
      cfg.epsilon_field = cfg.force_field = fields;
      Solver<double> s(*g, cfg);
      const double cells = static_cast<double>(s.num_fluid_cells());
      const double estimate = Solver<double>::bytes_estimate(s.num_fluid_cells(), g->size(), fields, fields, fields);
      const double held = static_cast<double>(s.bytes());
      const double not_mixed = (1 - s.mixed_block_fraction()) * 72 * cells;  // allowance the graph did not use
      CAPTURE(cells);
      CAPTURE(fields);
      CAPTURE(s.mixed_block_fraction());
      CHECK(held <= estimate);
      CHECK(held >= estimate - not_mixed);
      CHECK(held <= 1.03 * (estimate - not_mixed));
    }
}
