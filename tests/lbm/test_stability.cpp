// Regression tests of the stability findings in docs/stability.md ("straight slot"): two small
// wall-bounded channels near tau = 1/2 where one choice diverges and the other does not.
#include <doctest/doctest.h>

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
