#pragma once
// Shared pieces of the coupled verification problems (one problem per file in verify/coupled/,
// registered in problems.cpp): records, the periodic box of fluid with a DEM and no walls, the
// drag law's own terminal velocity. SI throughout; lattice units only inside the solvers.
#include <memory>
#include <string>

#include "coupling/drag/drag_laws.hpp"
#include "coupling/units.hpp"
#include "dem/system.hpp"
#include "lbm/solver.hpp"
#include "verify/report.hpp"

namespace proppant::app::coupled_problems {

constexpr double kRhoS = 2660, kRhoF = 1000, kG = 9.81;

VerifyRecord rec(std::string problem, std::string setting, std::string metric, double value, double tol, double wall);
// A record that reports a figure and cannot fail (metric prefixed "info:").
VerifyRecord info(std::string problem, std::string setting, std::string metric, double value);

struct FluidChoice {
  bool power_law = false;
  double mu = 0.01;                   // Newtonian viscosity, Pa s
  double k = 0.0122, n = 0.727;       // power law (the thesis fluid)
  double mu_min = 1e-3, mu_max = 0.6;
};

// A box of n^3 cells of size dx, periodic on every axis for the fluid, fluid at rest, TRT with
// the epsilon and force fields; a DEM with the given material (thesis sand by default) and no
// walls, dt_DEM = dt / substeps.
struct PeriodicBox {
  Units units{1, 1, 1};
  std::unique_ptr<lbm::Solver<double>> fluid;
  std::unique_ptr<dem::DemSystem> dem;
};
PeriodicBox make_box(int n, double dx, double dt, const FluidChoice& fl, int substeps, dem::Vec3 g);
PeriodicBox make_box(std::array<int, 3> n, double dx, double dt, const FluidChoice& fl, int substeps, dem::Vec3 g,
                     const dem::Material& grain, dem::WallSet walls);

// Terminal velocity of the drag law, c(w) w = W, by bisection on the slip w; W defaults to the
// buoyant weight (rho_s - rho_f) V g of one grain.
double law_terminal_velocity(coupling::drag::DragLaw law, double d, double eps, double mu, double W = -1);

}  // namespace proppant::app::coupled_problems
