// Power-law plane Poiseuille (problem poiseuille_power_law): body-force driven flow between
// plates against the exact clamped power-law profile (verify/lbm/slot_flow.hpp).
#include "verify/lbm/common.hpp"

#include <algorithm>
#include <cmath>

#include "coupling/units.hpp"
#include "verify/lbm/slot_flow.hpp"

namespace proppant::app::lbm_problems {

namespace {

// Body-force driven plane Poiseuille of a (clamped) power-law fluid. Physical problem (any
// consistent units): gap e = 1, force per mass G = 2, consistency k = 1 so that the wall shear
// rate and wall viscosity are 1. Diffusive scaling dx = 1/N, dt = dx^2 / 6 keeps the lattice
// viscosity field (tau_wall = 1) identical at every N; the Mach number falls as 1/N.
struct PoiseuilleResult { double err; int steps; };

PoiseuilleResult poiseuille(int N, double n, double nu_min, double nu_max, Collision c) {
  const double dx = 1.0 / N, dt = dx * dx / 6.0, G = 2.0, k = 1.0;
  const Units u(dx, dt, 1.0);  // density 1: k and the clamps are kinematic
  lbm::SolverConfig cfg;
  cfg.collision = c;
  cfg.power_law = true;
  cfg.power_law_params = {u.consistency_to_lattice(k, n), n, u.kinematic_viscosity_to_lattice(nu_min),
                          u.kinematic_viscosity_to_lattice(nu_max)};
  const double G_lat = u.acceleration_to_lattice(G);
  cfg.body_force = {G_lat, 0, 0};
  lbm::Solver<double> s(plate_channel(N), cfg);
  const lbm::ClampedPoiseuille exact(cfg.power_law_params, G_lat, N);
  int steps = 0;
  const std::vector<double> prev = run_to_steady(s, N, 400 * N * N, 1e-13, steps);
  double e2 = 0, n2 = 0;
  for (int j = 1; j <= N; ++j) {
    const double ua = exact((j + 0.5) - 0.5 * (N + 2));
    e2 += (prev[j - 1] - ua) * (prev[j - 1] - ua);
    n2 += ua * ua;
  }
  return {std::sqrt(e2 / n2), steps};
}

}  // namespace

std::vector<VerifyRecord> run_poiseuille(const VerifyOptions& o) {
  struct Case { const char* name; double n, nu_min, nu_max; Collision c; };
  // Clamp inactive: the viscosity at every cell centre lies inside [nu_min, nu_max] (wall 1,
  // centre < 4 at N = 32). Clamp active: nu_min = 1.1 clamps the outer 22 % of each half-gap,
  // nu_max = 2 a core of 16 %, so the profile is Newtonian-power-law-Newtonian.
  const std::vector<Case> cases = {
      {"n=1", 1.0, 0.0, 1e30, Collision::BGK},
      {"n=1", 1.0, 0.0, 1e30, Collision::TRT},
      {"n=1", 1.0, 0.0, 1e30, Collision::Regularized},
      {"n=1", 1.0, 0.0, 1e30, Collision::RecursiveRegularized},
      {"n=0.727 clamp inactive", 0.727, 1e-3, 100.0, Collision::BGK},
      {"n=0.727 clamp inactive", 0.727, 1e-3, 100.0, Collision::TRT},
      {"n=0.727 clamp inactive", 0.727, 1e-3, 100.0, Collision::Regularized},
      {"n=0.727 clamp inactive", 0.727, 1e-3, 100.0, Collision::RecursiveRegularized},
      {"n=0.727 clamp active", 0.727, 1.1, 2.0, Collision::BGK},
      {"n=0.727 clamp active", 0.727, 1.1, 2.0, Collision::TRT},
      {"n=0.727 clamp active", 0.727, 1.1, 2.0, Collision::Regularized},
      {"n=0.727 clamp active", 0.727, 1.1, 2.0, Collision::RecursiveRegularized},
  };
  const std::vector<int> Ns = o.quick ? std::vector<int>{4, 8} : std::vector<int>{4, 8, 16, 32};
  std::vector<VerifyRecord> out;
  for (const auto& cs : cases) {
    std::vector<double> errs;
    const std::string base = std::string(cs.name) + " " + op_name(cs.c);
    for (int N : Ns) {
      PoiseuilleResult r;
      const double wall = time_call([&] { r = poiseuille(N, cs.n, cs.nu_min, cs.nu_max, cs.c); });
      errs.push_back(r.err);
      // Bound: second order from 5 % (n = 1) or 15 % (power law) at N = 4; TRT with
      // Lambda = 3/16 is exact for n = 1 and is held to 1e-8 below.
      const double tol = (cs.n == 1.0 ? 0.05 : 0.15) * 16.0 / (N * N);
      out.push_back(rec("poiseuille_power_law", base + " N=" + std::to_string(N), "rel_L2_error_u", r.err,
                        tol, wall, r.err <= tol));
    }
    if (Ns.size() < 3) continue;
    const double p = fit_order(Ns, errs);
    if (cs.n == 1.0 && cs.c == Collision::TRT) {
      out.push_back(rec("poiseuille_power_law", base + " (exact for TRT, Lambda=3/16)", "max_rel_L2_error",
                        *std::max_element(errs.begin(), errs.end()), 1e-8, 0,
                        *std::max_element(errs.begin(), errs.end()) <= 1e-8));
    } else if (cs.n == 1.0) {
      out.push_back(rec("poiseuille_power_law", base + " N=4..32", "|order-2|", std::abs(p - 2), 0.1, 0,
                        std::abs(p - 2) <= 0.1));
    } else {
      out.push_back(rec("poiseuille_power_law", base + " N=4..32 (pass: order >= tol)", "observed_order", p, 1.5, 0,
                        p >= 1.5));
    }
  }
  return out;
}

}  // namespace proppant::app::lbm_problems
