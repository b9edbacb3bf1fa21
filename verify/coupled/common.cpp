// Shared pieces of the coupled verification problems (common.hpp).
#include "verify/coupled/common.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace proppant::app::coupled_problems {

VerifyRecord rec(std::string problem, std::string setting, std::string metric, double value, double tol, double wall) {
  return {std::move(problem), std::move(setting), std::move(metric), value, tol, std::isfinite(value) && value <= tol, wall};
}

VerifyRecord info(std::string problem, std::string setting, std::string metric, double value) {
  return {std::move(problem), std::move(setting), "info:" + metric, value, NAN, true, 0};
}

PeriodicBox make_box(std::array<int, 3> n, double dx, double dt, const FluidChoice& fl, int substeps, dem::Vec3 g,
                     const dem::Material& grain, dem::WallSet walls) {
  PeriodicBox b;
  b.units = Units(dx, dt, kRhoF);
  lbm::LabelGrid grid({n[0], n[1], n[2]}, dx, lbm::kFluid);
  grid.periodic = {true, true, true};
  lbm::SolverConfig sc;
  sc.collision = lbm::Collision::TRT;
  sc.epsilon_field = true;
  sc.force_field = true;
  if (fl.power_law) {
    sc.power_law = true;
    sc.power_law_params = {b.units.consistency_to_lattice(fl.k, fl.n), fl.n,
                           b.units.dynamic_viscosity_to_lattice(fl.mu_min),
                           b.units.dynamic_viscosity_to_lattice(fl.mu_max)};
  } else {
    sc.tau = b.units.tau_of_viscosity(fl.mu);
  }
  b.fluid = std::make_unique<lbm::Solver<double>>(grid, sc);
  dem::DemConfig dc;
  dc.gravity = g;
  dc.dt = dt / substeps;
  dc.threads = 1;
  b.dem = std::make_unique<dem::DemSystem>(dem::MaterialTable({grain}, dem::thesis_wall()), std::move(walls), dc);
  return b;
}

PeriodicBox make_box(int n, double dx, double dt, const FluidChoice& fl, int substeps, dem::Vec3 g) {
  return make_box({n, n, n}, dx, dt, fl, substeps, g, dem::thesis_sand(), dem::WallSet{});
}

double law_terminal_velocity(coupling::drag::DragLaw law, double d, double eps, double mu, double W) {
  if (W < 0) W = (kRhoS - kRhoF) * std::numbers::pi * d * d * d / 6 * kG;
  double lo = 0, hi = 10;
  for (int it = 0; it < 200; ++it) {
    const double w = 0.5 * (lo + hi);
    coupling::drag::DragInput in{d, w, eps, mu, kRhoF};
    (law(in) * w > W ? hi : lo) = w;
  }
  return 0.5 * (lo + hi);
}

}  // namespace proppant::app::coupled_problems
