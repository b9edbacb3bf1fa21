// Regression tests of the stability findings in docs/stability.md ("straight slot"): two small
// wall-bounded channels near tau = 1/2 where one choice diverges and the other does not.
#include <doctest/doctest.h>

#include <cmath>

#include "verify/lbm/slot_flow.hpp"
#include "lbm/solver.hpp"

using namespace proppant::lbm;

namespace {

// Channel of 8 cells between walls at y = 0 and 9, 4 cells periodic in z, 100 cells long in x;
// open: inlet voxels at x = 0 and outlet voxels at x = 101, else periodic in x.
LabelGrid channel(bool open) {
  LabelGrid g({102, 10, 4}, 1.0, kSolid);
  g.periodic = {!open, false, true};
  for (int k = 0; k < 4; ++k)
    for (int j = 1; j <= 8; ++j) {
      for (int i = 1; i <= 100; ++i) g.at(i, j, k) = kFluid;
      g.at(0, j, k) = open ? inlet_label(0) : kFluid;
      g.at(101, j, k) = open ? outlet_label(0) : kFluid;
    }
  return g;
}

// Steps until check() fails (checked every 100 steps), or `steps` if it never does.
std::int64_t steps_survived(Solver<double>& s, std::int64_t steps) {
  for (std::int64_t t = 0; t < steps; t += 100) {
    s.run(100);
    if (!s.check().ok) return t + 100;
  }
  return steps;
}

}  // namespace

TEST_CASE("stability: extrapolation outlet survives the plug-inlet slot where anti-bounce-back diverges (BGK, tau 0.509)") {
  std::int64_t survived[2];
  for (OutletScheme o : {OutletScheme::NonEquilibriumExtrapolation, OutletScheme::AntiBounceBack}) {
    SolverConfig cfg;
    cfg.collision = Collision::BGK;
    cfg.tau = 0.509;
    cfg.outlet = o;
    Solver<double> s(channel(true), cfg);
    s.set_inlet_velocity(0, {0.05, 0, 0});
    s.set_outlet_density(0, 1.0);
    survived[static_cast<int>(o)] = steps_survived(s, 1500);
  }
  CHECK(survived[static_cast<int>(OutletScheme::NonEquilibriumExtrapolation)] == 1500);
  CHECK(survived[static_cast<int>(OutletScheme::AntiBounceBack)] < 1500);
}

TEST_CASE("stability: recursive regularized survives a noisy wall-bounded channel at tau 0.503 where BGK diverges") {
  std::int64_t survived[2];
  int i = 0;
  for (Collision c : {Collision::RecursiveRegularized, Collision::BGK}) {
    SolverConfig cfg;
    cfg.collision = c;
    cfg.tau = 0.503;
    Solver<double> s(channel(false), cfg);
    // Developed Poiseuille flow (mean 0.1), kept by its body force, seeded with a deterministic
    // 1 % velocity perturbation: the walls then feed whatever grows.
    const double u = 0.1, nu = (cfg.tau - 0.5) / 3;
    s.set_body_force({12 * nu * u / 64, 0, 0});
    s.initialize([&](int x, int j, int k, double& rho, Vec3& v) {
      const double y = (j - 0.5) / 8;
      unsigned h = (x * 73856093u) ^ (j * 19349663u) ^ (k * 83492791u);
      h *= 2654435761u;
      const double r = (h % 10000) / 5000.0 - 1;
      rho = 1;
      v = {6 * u * y * (1 - y) + 0.01 * r, 0.007 * r, 0};
    });
    survived[i++] = steps_survived(s, 2000);
  }
  CHECK(survived[0] == 2000);
  CHECK(survived[1] < 2000);
}

namespace {

// The thesis fluid in lattice units at 1 mm voxels and dt for 0.33 m/s -> lattice 0.1
// (cases/case1_planar.toml's lattice with u_lattice_max on the mean): tau - 1/2 = 9.1e-4 at
// mu_min, 2.4e-3 at the slot's wall viscosity.
PowerLawParams thesis_fluid_lattice() {
  const double dx = 1e-3, dt = 0.1 * dx / 0.33, s = dt / (dx * dx), n = 0.727;
  return {0.0122 / 1000 * std::pow(dt, 2 - n) / (dx * dx), n, 0.001 / 1000 * s, 0.6 / 1000 * s};
}

}  // namespace

TEST_CASE("stability: trace relaxation leaves the laminar power-law slot at 8 cells unchanged, and the operator stays within 3 percent L2 of the exact profile") {
  // Periodic slot of 8 cells between walls, body force of the thesis slot's developed pressure
  // gradient (182.7 Pa/m at 0.33 m/s) in lattice units, started from the exact profile. The
  // trace relaxation must not move this trace-free flow at all. The recursive regularized
  // operator with half-way bounce-back is 2.76 % (L2) off the exact profile at this tau
  // (tau_wall - 1/2 = 2.4e-3): the 1 % is NOT met at 8 cells by the operator itself,
  // with or without any stabilizer (docs/stability.md, "Accuracy at 8 cells"). The bound below
  // guards that figure against regressions.
  const PowerLawParams p = thesis_fluid_lattice();
  const double dx = 1e-3, dt = 0.1 * dx / 0.33, G = 182.7 / 1000 * dt * dt / dx;
  LabelGrid g({1, 10, 1}, 1.0, kSolid);
  g.periodic = {true, false, true};
  for (int j = 1; j <= 8; ++j) g.at(0, j, 0) = kFluid;
  const ClampedPoiseuille exact(p, G, 8.0);
  double prof[2][8], err[2];
  for (int b = 0; b < 2; ++b) {
    SolverConfig cfg;
    cfg.collision = Collision::RecursiveRegularized;
    cfg.power_law = true;
    cfg.power_law_params = p;
    cfg.bulk_relaxation = b == 0 ? 0.0 : 1.0;
    cfg.body_force = {G, 0, 0};
    Solver<double> s(g, cfg);
    s.initialize([&](int, int j, int, double& rho, Vec3& u) { rho = 1; u = {exact(j - 4.5), 0, 0}; });
    s.run(40000);
    REQUIRE(s.check().ok);
    double num = 0, den = 0;
    for (int j = 1; j <= 8; ++j) {
      const double ue = exact(j - 4.5);
      prof[b][j - 1] = s.cell_state(s.cell_of(g.index(0, j, 0))).u[0];
      num += (prof[b][j - 1] - ue) * (prof[b][j - 1] - ue);
      den += ue * ue;
    }
    err[b] = std::sqrt(num / den);
  }
  double diff = 0, norm = 0;
  for (int j = 0; j < 8; ++j) {
    diff += (prof[1][j] - prof[0][j]) * (prof[1][j] - prof[0][j]);
    norm += prof[0][j] * prof[0][j];
  }
  INFO("L2 error without / with trace relaxation: " << err[0] << " / " << err[1]);
  CHECK(std::sqrt(diff / norm) < 1e-5);
  CHECK(err[0] < 0.03);
}

namespace {

// A small thesis-like T: primary 50 x 8 cells (x, y) fed through a velocity inlet at x = 0,
// secondary 8 cells wide with two wings of 50 cells ending in pressure outlets, 20 cells tall,
// walls everywhere else (the labelling of geom::t_fracture at 1 mm voxels, shorter and lower).
LabelGrid small_t() {
  const int nl = 50, ne = 8, nw = 50, nh = 20;
  LabelGrid g({nl + ne + 2, ne + 2 * nw + 2, nh + 2}, 1.0, kSolid);
  for (int k = 1; k <= nh; ++k) {
    for (int j = nw + 1; j <= nw + ne; ++j) {
      for (int i = 1; i <= nl; ++i) g.at(i, j, k) = kFluid;
      g.at(0, j, k) = inlet_label(0);
    }
    for (int i = nl + 1; i <= nl + ne; ++i) {
      for (int j = 1; j <= ne + 2 * nw; ++j) g.at(i, j, k) = kFluid;
      g.at(i, 0, k) = outlet_label(0);
      g.at(i, ne + 2 * nw + 1, k) = outlet_label(1);
    }
  }
  return g;
}

}  // namespace

TEST_CASE("stability: trace relaxation keeps the small thesis T alive where recursive regularized alone diverges at the inlet edge") {
  // Thesis fluid and lattice (tau_min - 1/2 = 9.1e-4), plug inlet 0.1 ramped as (1 - cos)/2
  // over 66 steps (0.02 s, the case files' default ramp), extrapolation outlets. Without the
  // trace relaxation the start-up's pressure wave, reflected by the outlets, sets off the
  // inlet-side floor edge (cell (9, 51, 1), step 600); with omega_bulk = 1 it runs 1980 steps
  // (0.6 s).
  std::int64_t survived[2];
  for (int b = 0; b < 2; ++b) {
    SolverConfig cfg;
    cfg.collision = Collision::RecursiveRegularized;
    cfg.power_law = true;
    cfg.power_law_params = thesis_fluid_lattice();
    cfg.outlet = OutletScheme::NonEquilibriumExtrapolation;
    cfg.bulk_relaxation = b == 0 ? 0.0 : 1.0;
    Solver<double> s(small_t(), cfg);
    const std::int64_t steps = 1980, ramp = 66;
    survived[b] = steps;
    for (std::int64_t t = 0; t < steps; ++t) {
      const double f = 0.5 - 0.5 * std::cos(M_PI * std::min(1.0, double(t + 1) / ramp));
      if (t <= ramp) s.set_inlet_velocity(0, {0.1 * f, 0, 0});
      s.step();
      if ((t + 1) % 100 == 0 && !s.check().ok) { survived[b] = t + 1; break; }
    }
  }
  CHECK(survived[0] < 1980);
  CHECK(survived[1] == 1980);
}
