// Regression tests of the stability findings in docs/journal/stability-s1-s3.md ("Session 2"):
// two small wall-bounded channels near tau = 1/2 where one choice diverges and the other does not.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "bench/fluid/duct_reference.hpp"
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

// The thesis slot: periodic, 8 cells between walls, the body force of its developed pressure
// gradient (182.7 Pa/m at 0.33 m/s) in lattice units, started from the exact profile and run
// 40000 steps with `cfg` (its fluid and force set here). The profile and its L2 error against
// the exact one.
struct SlotResult {
  std::array<double, 8> u{};
  double l2 = 0;
};
SlotResult thesis_slot(SolverConfig cfg) {
  const PowerLawParams p = thesis_fluid_lattice();
  const double dx = 1e-3, dt = 0.1 * dx / 0.33, G = 182.7 / 1000 * dt * dt / dx;
  LabelGrid g({1, 10, 1}, 1.0, kSolid);
  g.periodic = {true, false, true};
  for (int j = 1; j <= 8; ++j) g.at(0, j, 0) = kFluid;
  const ClampedPoiseuille exact(p, G, 8.0);
  cfg.power_law = true;
  cfg.power_law_params = p;
  cfg.body_force = {G, 0, 0};
  Solver<double> s(g, cfg);
  s.initialize([&](int, int j, int, double& rho, Vec3& u) { rho = 1; u = {exact(j - 4.5), 0, 0}; });
  s.run(40000);
  REQUIRE(s.check().ok);
  SlotResult r;
  double num = 0, den = 0;
  for (int j = 1; j <= 8; ++j) {
    const double ue = exact(j - 4.5);
    r.u[j - 1] = s.cell_state(s.cell_of(g.index(0, j, 0))).u[0];
    num += (r.u[j - 1] - ue) * (r.u[j - 1] - ue);
    den += ue * ue;
  }
  r.l2 = std::sqrt(num / den);
  return r;
}

// Relative L2 distance between two profiles.
double profile_distance(const SlotResult& a, const SlotResult& b) {
  double diff = 0, norm = 0;
  for (int j = 0; j < 8; ++j) {
    diff += (b.u[j] - a.u[j]) * (b.u[j] - a.u[j]);
    norm += a.u[j] * a.u[j];
  }
  return std::sqrt(diff / norm);
}

}  // namespace

TEST_CASE("stability: trace relaxation leaves the laminar power-law slot at 8 cells unchanged, and the operator stays within 3 percent L2 of the exact profile") {
  // Periodic slot of 8 cells between walls, body force of the thesis slot's developed pressure
  // gradient (182.7 Pa/m at 0.33 m/s) in lattice units, started from the exact profile. The
  // trace relaxation must not move this trace-free flow at all. The recursive regularized
  // operator with half-way bounce-back is 2.76 % (L2) off the exact profile at this tau
  // (tau_wall - 1/2 = 2.4e-3): the 1 % is NOT met at 8 cells by the operator itself,
  // with or without any stabilizer (docs/stability.md, "What is not right"). The bound below
  // guards that figure against regressions.
  SolverConfig cfg;
  cfg.collision = Collision::RecursiveRegularized;
  cfg.bulk_relaxation = 0.0;
  const SlotResult off = thesis_slot(cfg);
  cfg.bulk_relaxation = 1.0;
  const SlotResult on = thesis_slot(cfg);
  INFO("L2 error without / with trace relaxation: " << off.l2 << " / " << on.l2);
  CHECK(profile_distance(off, on) < 1e-5);
  CHECK(off.l2 < 0.03);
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
      const double f = 0.5 - 0.5 * std::cos(std::numbers::pi * std::min(1.0, double(t + 1) / ramp));
      if (t <= ramp) s.set_inlet_velocity(0, {0.1 * f, 0, 0});
      s.step();
      if ((t + 1) % 100 == 0 && !s.check().ok) { survived[b] = t + 1; break; }
    }
  }
  CHECK(survived[0] < 1980);
  CHECK(survived[1] == 1980);
}

TEST_CASE("stability: the QR closure keeps the small thesis T alive with the central-moment operator, which diverges without it") {
  // The scene of the test above, central moment with the trace relaxation. Without a closure it
  // diverges at step 800 at the inlet-side floor edge (13, 51, 1); with the QR closure at
  // C = 0.1 (lbm/qr_closure.hpp) it runs the 1980 steps (0.6 s).
  std::int64_t survived[2];
  for (int b = 0; b < 2; ++b) {
    SolverConfig cfg;
    cfg.collision = Collision::CentralMoment;
    cfg.power_law = true;
    cfg.power_law_params = thesis_fluid_lattice();
    cfg.outlet = OutletScheme::NonEquilibriumExtrapolation;
    cfg.bulk_relaxation = 1.0;
    cfg.qr = b == 0 ? 0.0 : 0.1;
    Solver<double> s(small_t(), cfg);
    const std::int64_t steps = 1980, ramp = 66;
    survived[b] = steps;
    for (std::int64_t t = 0; t < steps; ++t) {
      const double f = 0.5 - 0.5 * std::cos(std::numbers::pi * std::min(1.0, double(t + 1) / ramp));
      if (t <= ramp) s.set_inlet_velocity(0, {0.1 * f, 0, 0});
      s.step();
      if ((t + 1) % 100 == 0 && !s.check().ok) { survived[b] = t + 1; break; }
    }
  }
  INFO("steps survived without / with the QR closure: " << survived[0] << " / " << survived[1]);
  CHECK(survived[0] < 1980);
  CHECK(survived[1] == 1980);
}

namespace {

// Periodic duct of the thesis slot at 1 mm voxels: 8 cells across the aperture (y), 30 cells
// from floor to ceiling (z, H = 0.03 m), 1 cell along the flow (x, periodic), walls on the four
// sides; body force of the developed gradient of the finite-difference duct referee
// (bench/fluid/duct_reference.hpp) for 0.33 m/s, started from the referee's profile and run
// 20 000 steps (the mean then moves by < 1e-3 per 1e4 steps). Returns the mean velocity, the
// relative L2 difference to the referee over the cross-section, the largest cross-flow speed
// and the largest difference of u_x between mirror cells across the aperture, in m/s.
struct DuctResult {
  double mean, ref_mean, l2, cross, asym;
};

DuctResult thesis_duct(Collision c) {
  const int ne = 8, nh = 30, m = 5;  // referee at 5 x 5 sub-cells per cell: its centres hit ours
  const auto ref = proppant::bench::duct_reference(0.008, 0.03, 0.33, ne * m);
  const double dx = 1e-3, dt = 0.1 * dx / 0.33, to_si = dx / dt;
  LabelGrid g({1, ne + 2, nh + 2}, dx, kSolid);
  g.periodic = {true, false, false};
  for (int k = 1; k <= nh; ++k)
    for (int j = 1; j <= ne; ++j) g.at(0, j, k) = kFluid;
  auto uref = [&](int j, int k) { return ref.at((j - 1) * m + m / 2, (k - 1) * m + m / 2); };
  SolverConfig cfg;
  cfg.collision = c;
  cfg.power_law = true;
  cfg.power_law_params = thesis_fluid_lattice();
  cfg.bulk_relaxation = 1.0;
  cfg.body_force = {ref.G / 1000 * dt * dt / dx, 0, 0};
  Solver<double> s(g, cfg);
  s.initialize([&](int, int j, int k, double& rho, Vec3& u) { rho = 1; u = {uref(j, k) / to_si, 0, 0}; });
  s.run(20000);
  DuctResult r{0, 0, 0, 0, 0};
  if (!s.check().ok) { r.mean = r.l2 = r.cross = r.asym = 1e30; return r; }
  double num = 0, den = 0;
  for (int k = 1; k <= nh; ++k)
    for (int j = 1; j <= ne; ++j) {
      const auto st = s.cell_state(s.cell_of(g.index(0, j, k)));
      const double u = st.u[0] * to_si, ue = uref(j, k);
      const double um = s.cell_state(s.cell_of(g.index(0, ne + 1 - j, k))).u[0] * to_si;
      r.mean += u;
      r.ref_mean += ue;
      num += (u - ue) * (u - ue);
      den += ue * ue;
      r.cross = std::max(r.cross, std::hypot(st.u[1], st.u[2]) * to_si);
      r.asym = std::max(r.asym, std::abs(u - um));
    }
  r.mean /= ne * nh;
  r.ref_mean /= ne * nh;
  r.l2 = std::sqrt(num / den);
  return r;
}

}  // namespace

TEST_CASE("stability: central moment keeps the thesis duct at 8 cells symmetric and within 3.5 percent of the developed-duct referee, where recursive regularized loses its symmetry") {
  // tau - 1/2 = 2.4e-3 at the walls, trace relaxation on. The D3Q19 second-order equilibrium
  // (and the regularized operators built on it) carries a spurious -rho u_x^2 / 6 in the fourth
  // moment M_yyzz; in a duct it drives a cross-flow at the edges, and the symmetric state is
  // unstable (docs/lbm-central-moment.md). Measured after these 20 000 steps: central moment
  // -2.7 % in flow, 2.7 % L2 (the half-way bounce-back wall error near tau = 1/2; the 2-D slot
  // shows the same), cross-flow 1.9e-4 m/s, mirror difference at round-off; recursive
  // regularized -16 %, L2 25 %, cross-flow 0.025 m/s, mirror difference 0.13 m/s.
  const DuctResult cm = thesis_duct(Collision::CentralMoment);
  INFO("central moment: mean " << cm.mean << " m/s (referee " << cm.ref_mean << "), L2 " << cm.l2 << ", cross-flow "
                               << cm.cross << " m/s, mirror difference " << cm.asym << " m/s");
  CHECK(std::abs(cm.mean / cm.ref_mean - 1) < 0.035);
  CHECK(cm.l2 < 0.03);
  CHECK(cm.cross < 1e-3);
  CHECK(cm.asym < 1e-6);
  const DuctResult rr = thesis_duct(Collision::RecursiveRegularized);
  INFO("recursive regularized: mean " << rr.mean << " m/s, L2 " << rr.l2 << ", cross-flow " << rr.cross
                                      << " m/s, mirror difference " << rr.asym << " m/s");
  CHECK(rr.mean / rr.ref_mean - 1 < -0.10);
  CHECK(rr.asym > 1e-2);
}

TEST_CASE("stability: central moment leaves the laminar power-law slot at 8 cells within 3 percent L2 of the exact profile, with the trace relaxation on") {
  // The slot of the test above (no floor or ceiling). The central-moment operator changes only
  // the third and fourth moments, which a unidirectional u_x(y) does not excite: the profile is
  // that of the regularized operators, 2.75 % (L2) off the exact one from the half-way
  // bounce-back wall error at tau_wall - 1/2 = 2.4e-3. The 1 % is NOT met.
  SolverConfig cfg;
  cfg.collision = Collision::CentralMoment;
  cfg.bulk_relaxation = 1.0;
  const SlotResult r = thesis_slot(cfg);
  INFO("L2 error: " << r.l2);
  CHECK(r.l2 < 0.03);
}

TEST_CASE("stability: the QR closure moves the laminar power-law slot at 8 cells by less than 1 percent L2, to within 3.5 percent of the exact profile") {
  // The slot of the test above with lattice.qr = 0.1. In the continuum the closure is zero in
  // simple shear; on the lattice Pi^neq of the steady slot has small normal components, which
  // enter det(dev Pi) linearly, so a little eddy viscosity is left near the walls: measured
  // 3.42 % L2 against the exact profile (2.75 % without the closure), flow -3.66 % (-2.92 %).
  SolverConfig cfg;
  cfg.collision = Collision::CentralMoment;
  cfg.bulk_relaxation = 1.0;
  const SlotResult off = thesis_slot(cfg);
  cfg.qr = 0.1;
  const SlotResult on = thesis_slot(cfg);
  const double moved = profile_distance(off, on);
  INFO("L2 error without / with the QR closure: " << off.l2 << " / " << on.l2 << ", difference " << moved);
  CHECK(moved < 0.01);
  CHECK(on.l2 < 0.035);
  CHECK(on.l2 > off.l2);  // the lattice residue is real: if this fails, the figures above are stale
}
