// Verification problems of lbm/ (PHYSICS.md section 8, issue 3), registered for `proppant verify`.
// All in lattice units. --quick runs the smallest sizes (what tests/lbm calls); the full run
// does the convergence studies. Every record carries a tolerance that can fail.
#include <algorithm>
#include <cmath>
#include <random>

#include "verify/report.hpp"
#include "coupling/geometry.hpp"
#include "verify/lbm/slot_flow.hpp"
#include "lbm/solver.hpp"

namespace proppant::app {

namespace {

using lbm::Collision;

const char* op_name(Collision c) {
  return c == Collision::BGK ? "bgk" : c == Collision::TRT ? "trt" : c == Collision::Regularized ? "regularized" : "recursive_regularized";
}

std::string fmt(const char* f, double a) {
  char b[64];
  std::snprintf(b, sizeof b, f, a);
  return b;
}

VerifyRecord rec(std::string problem, std::string setting, std::string metric, double v, double tol,
                 double wall, bool passed) {
  return {std::move(problem), std::move(setting), std::move(metric), v, tol, passed, wall};
}

// Channel between plates normal to y: n = {1, N + 2, 1}, walls at j = 0 and N + 1, periodic in
// x and z. Half-way bounce-back puts the walls at y = 1 and y = N + 1 (cell centres at j + 1/2).
lbm::LabelGrid plate_channel(int N) {
  lbm::LabelGrid g({1, N + 2, 1}, 1.0, lbm::kFluid);
  g.periodic = {true, false, true};
  g.at(0, 0, 0) = lbm::kSolid;
  g.at(0, N + 1, 0) = lbm::kSolid;
  return g;
}

// Body-force driven plane Poiseuille of a (clamped) power-law fluid. Physical problem (any
// consistent units): gap e = 1, force per mass G = 2, consistency k = 1 so that the wall shear
// rate and wall viscosity are 1. Diffusive scaling dx = 1/N, dt = dx^2 / 6 keeps the lattice
// viscosity field (tau_wall = 1) identical at every N; the Mach number falls as 1/N.
struct PoiseuilleResult { double err; int steps; };

// Steps the plate channel in chunks of 50 until u_x(y) changes by less than rel times its peak
// (or max_steps); returns u_x at j = 1..N. A non-finite profile stops at once (the error then
// comes out non-finite and the record fails).
std::vector<double> run_to_steady(lbm::Solver<double>& s, int N, int max_steps, double rel, int& steps) {
  std::vector<double> prev(N, 0.0);
  steps = 0;
  while (steps < max_steps) {
    s.run(50);
    steps += 50;
    double change = 0, norm = 0;
    for (int j = 1; j <= N; ++j) {
      const double u = s.cell_state(s.cell_of(s.grid().index(0, j, 0))).u[0];
      change = std::max(change, std::abs(u - prev[j - 1]));
      norm = std::max(norm, std::abs(u));
      prev[j - 1] = u;
    }
    if (!std::isfinite(norm) || change < rel * norm) break;
  }
  return prev;
}

PoiseuilleResult poiseuille(int N, double n, double nu_min, double nu_max, Collision c) {
  const double dx = 1.0 / N, dt = dx * dx / 6.0, G = 2.0, k = 1.0;
  lbm::SolverConfig cfg;
  cfg.collision = c;
  cfg.power_law = true;
  cfg.power_law_params = {k * std::pow(dt, 2 - n) / (dx * dx), n, nu_min * dt / (dx * dx), nu_max * dt / (dx * dx)};
  const double G_lat = G * dt * dt / dx;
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

double fit_order(const std::vector<int>& Ns, const std::vector<double>& err) {
  // Least-squares slope of log(err) against log(1/N).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(Ns.size());
  for (std::size_t i = 0; i < Ns.size(); ++i) {
    const double x = std::log(1.0 / Ns[i]), y = std::log(err[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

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

// Plane Poiseuille under the Smagorinsky closure (lbm/smagorinsky.hpp), in the regime of the
// thesis T where the closure matters: molecular tau_0 - 1/2 = 7.5e-4 at the wall and a peak
// velocity near 0.05 at every N, so the wall eddy viscosity C^2 |S| is of the molecular one's
// order. The closure law itself changes with N (nu_t = (C dx)^2 |S|), so each N is compared with
// its own exact profile (lbm::SmagorinskyPoiseuille); the setting also gives how far that
// profile's peak lies from the closure-free one, i.e. what the closure costs in accuracy.
struct ClosureResult { double err, peak_shift; int steps; };

ClosureResult poiseuille_smagorinsky(int N, double n, double C, Collision c) {
  const double h = 0.5 * N, u_max = 0.05, nu_w = 2.5e-4, gamma_w = 2 * u_max / h;
  lbm::SolverConfig cfg;
  cfg.collision = c;
  cfg.power_law = true;
  cfg.power_law_params = n == 1.0 ? lbm::PowerLawParams{nu_w, 1.0, 0.0, 1e30}
                                  : lbm::PowerLawParams{nu_w * std::pow(gamma_w, 1 - n), n, 1e-6, 1.0};
  cfg.smagorinsky = C;
  const double G = 2 * u_max * (nu_w + C * C * gamma_w) / (h * h);
  cfg.body_force = {G, 0, 0};
  lbm::Solver<double> s(plate_channel(N), cfg);
  const lbm::SmagorinskyPoiseuille exact(cfg.power_law_params, C * C, G, N);
  const lbm::SmagorinskyPoiseuille plain(cfg.power_law_params, 0.0, G, N);
  int steps = 0;
  // The slowest mode decays over about N^2 / (pi^2 nu_w) = 405 N^2 steps; stop when the profile
  // changes by < 1e-12 of its peak in 50 steps (left-over error ~1e-8).
  const std::vector<double> prev = run_to_steady(s, N, 20000 * N * N, 1e-12, steps);
  double e2 = 0, n2 = 0;
  for (int j = 1; j <= N; ++j) {
    const double ua = exact((j + 0.5) - 0.5 * (N + 2));
    e2 += (prev[j - 1] - ua) * (prev[j - 1] - ua);
    n2 += ua * ua;
  }
  return {std::sqrt(e2 / n2), exact(0.0) / plain(0.0) - 1, steps};
}

std::vector<VerifyRecord> run_poiseuille_smagorinsky(const VerifyOptions& o) {
  struct Case { const char* name; double n; Collision c; };
  const std::vector<Case> cases = {{"n=1", 1.0, Collision::BGK}, {"n=1", 1.0, Collision::Regularized},
                                   {"n=1", 1.0, Collision::RecursiveRegularized},
                                   {"n=0.727", 0.727, Collision::Regularized},
                                   {"n=0.727", 0.727, Collision::RecursiveRegularized}};
  const std::vector<int> Ns = o.quick ? std::vector<int>{8} : std::vector<int>{8, 16, 32};
  const double C = 0.1;
  std::vector<VerifyRecord> out;
  for (const auto& cs : cases) {
    std::vector<double> errs;
    const std::string base = std::string(cs.name) + " " + op_name(cs.c) + fmt(" C=%.2g", C);
    for (int N : Ns) {
      ClosureResult r;
      const double wall = time_call([&] { r = poiseuille_smagorinsky(N, cs.n, C, cs.c); });
      errs.push_back(r.err);
      // Bound: 15 % at N = 4 falling as 1/N^2, as the plain power-law Poiseuille's (measured:
      // 1.7 % (n = 1) and 1.9 % (n = 0.727) at N = 8, 2.4x the closure-free n = 1 error).
      const double tol = 0.15 * 16.0 / (N * N);
      out.push_back(rec("poiseuille_smagorinsky",
                        base + " N=" + std::to_string(N) + fmt(" (closure lowers u_max by %.2g%%)", -100 * r.peak_shift),
                        "rel_L2_error_u", r.err, tol, wall, r.err <= tol));
    }
    if (Ns.size() < 3) continue;
    const double p = fit_order(Ns, errs);
    out.push_back(rec("poiseuille_smagorinsky", base + " N=8..32 (pass: order >= tol)", "observed_order", p, 1.8, 0, p >= 1.8));
  }
  return out;
}

// Decaying shear wave u_x = U sin(2 pi y / N) in a periodic box: amplitude ~ exp(-nu k^2 t).
double shear_wave_nu(int N, double tau, Collision c) {
  lbm::LabelGrid g({1, N, 1}, 1.0, lbm::kFluid);
  g.periodic = {true, true, true};
  lbm::SolverConfig cfg;
  cfg.collision = c;
  cfg.tau = tau;
  lbm::Solver<double> s(g, cfg);
  const double kw = 2 * M_PI / N, U = 1e-3;
  s.initialize([&](int, int j, int, double& rho, lbm::Vec3& u) { rho = 1; u = {U * std::sin(kw * (j + 0.0)), 0, 0}; });
  auto amp = [&] {
    double a = 0;
    for (int j = 0; j < N; ++j) a += s.cell_state(s.cell_of(g.index(0, j, 0))).u[0] * std::sin(kw * j);
    return 2 * a / N;
  };
  const double nu = (tau - 0.5) / 3;
  const int t1 = static_cast<int>(0.2 / (nu * kw * kw)) + 2, t2 = static_cast<int>(1.2 / (nu * kw * kw)) + 2;
  s.run(t1);
  const double a1 = amp();
  s.run(t2 - t1);
  const double a2 = amp();
  return std::log(a1 / a2) / (kw * kw * (t2 - t1));
}

std::vector<VerifyRecord> run_shear_wave(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  // The decay rate carries an O(k^2) lattice error: 1 % is required from N = 64 on, with the
  // bound scaled as 1/N^2 below that.
  const std::vector<int> Ns = o.quick ? std::vector<int>{64} : std::vector<int>{16, 32, 64, 128};
  for (Collision c : {Collision::BGK, Collision::TRT, Collision::Regularized, Collision::RecursiveRegularized})
    for (double tau : {0.51, 0.8, 1.5})
      for (int N : Ns) {
        double nu_m = 0;
        const double wall = time_call([&] { nu_m = shear_wave_nu(N, tau, c); });
        const double nu = (tau - 0.5) / 3, err = std::abs(nu_m / nu - 1);
        const double tol = 0.01 * std::max(1.0, 64.0 * 64.0 / (N * N));
        out.push_back(rec("shear_wave_decay", std::string(op_name(c)) + fmt(" tau=%.3g", tau) + " N=" + std::to_string(N),
                          "rel_error_viscosity", err, tol, wall, err <= tol));
      }
  return out;
}

// Closed box (walls all round), random initial velocity, random per-cell force and fluid
// fraction, power law: total mass must stay constant to round-off.
std::vector<VerifyRecord> run_mass(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  const int N = o.quick ? 10 : 24, steps = o.quick ? 200 : 2000;
  for (Collision c : {Collision::BGK, Collision::TRT, Collision::Regularized, Collision::RecursiveRegularized})
    for (bool pl : {false, true}) {
      lbm::LabelGrid g({N, N, N}, 1.0, lbm::kSolid);
      for (int k = 1; k < N - 1; ++k)
        for (int j = 1; j < N - 1; ++j)
          for (int i = 1; i < N - 1; ++i) g.at(i, j, k) = lbm::kFluid;
      lbm::SolverConfig cfg;
      cfg.collision = c;
      cfg.tau = 0.7;
      cfg.power_law = pl;
      cfg.power_law_params = {0.02, 0.727, 1e-3, 0.5};
      cfg.epsilon_field = cfg.force_field = true;
      lbm::Solver<double> s(g, cfg);
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> uni(-1, 1);
      for (auto& e : s.epsilon()) e = 0.8 + 0.2 * std::abs(uni(rng));
      for (int a = 0; a < 3; ++a)
        for (auto& f : s.force(a)) f = 1e-5 * uni(rng);
      s.initialize([&](int, int, int, double& rho, lbm::Vec3& u) {
        rho = 1 + 0.01 * uni(rng);
        u = {0.02 * uni(rng), 0.02 * uni(rng), 0.02 * uni(rng)};
      });
      const double m0 = s.total_mass();
      double drift = 0;
      const double wall = time_call([&] {
        for (int t = 0; t < steps; t += 10) {
          s.run(10);
          drift = std::max(drift, std::abs(s.total_mass() / m0 - 1));
        }
      });
      // Round-off: a few ulps (5e-16) of relative drift per step at most.
      const double tol = 5e-16 * steps;
      out.push_back(rec("mass_conservation", std::string(op_name(c)) + (pl ? " power-law" : " newtonian") +
                        " eps+force N=" + std::to_string(N) + " " + std::to_string(steps) + " steps",
                        "max_rel_mass_drift", drift, tol, wall, drift <= tol));
    }
  return out;
}

// T junction (lattice units, thesis proportions scaled down): plug inlet on the primary, two
// zero-gauge outlets at the wing ends; by symmetry the outflow splits 50/50.
std::vector<VerifyRecord> run_t_split(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  struct Size { int e, L, H, W; };
  const std::vector<Size> sizes = o.quick ? std::vector<Size>{{4, 16, 8, 16}}
                                          : std::vector<Size>{{4, 16, 8, 16}, {8, 50, 25, 50}};
  for (Collision c : {Collision::TRT, Collision::Regularized})
    for (const auto& sz : sizes) {
      const lbm::LabelGrid g = geom::t_fracture(sz.L, sz.H, sz.e, sz.W, 1.0);
      lbm::SolverConfig cfg;
      cfg.collision = c;
      cfg.power_law = true;
      const double u_in = 0.05;
      // Power law with the wall viscosity giving lattice Re = u e / nu ~ 10.
      cfg.power_law_params = {0.02 * std::pow(u_in / sz.e, 0.273), 0.727, 1e-3, 1.0};
      lbm::Solver<double> s(g, cfg);
      s.set_inlet_velocity(0, {u_in, 0, 0});
      double q0 = 0, q1 = 0, qin = 0;
      const int steps = static_cast<int>((o.quick ? 8 : 30) * (sz.L + sz.W) / u_in);
      const double wall = time_call([&] {
        s.run(steps);
        for (int t = 0; t < 100; ++t) {
          s.step();
          q0 += s.outlet_flux(0);
          q1 += s.outlet_flux(1);
          qin -= s.inlet_flux(0);
        }
      });
      const auto d = s.check();
      const double split = std::abs(q0 - q1) / (q0 + q1), balance = std::abs(q0 + q1 - qin) / qin;
      const std::string set = std::string(op_name(c)) + " e=" + std::to_string(sz.e) + " " + std::to_string(steps) + " steps";
      out.push_back(rec("t_junction_split", set, "|Q0-Q1|/(Q0+Q1)", split, 0.005, wall, d.ok && split <= 0.005));
      out.push_back(rec("t_junction_split", set, "|Q0+Q1-Qin|/Qin", balance, 0.01, 0, d.ok && balance <= 0.01));
    }
  return out;
}

}  // namespace

void add_lbm_verify_problems(std::vector<VerifyProblem>& out) {
  out.push_back({"poiseuille_power_law", "power-law plane Poiseuille (n=1, n=0.727 clamp on/off), L2 error and order",
                 run_poiseuille});
  out.push_back({"poiseuille_smagorinsky",
                 "plane Poiseuille with the Smagorinsky closure (C=0.1, tau_0-1/2=7.5e-4): error vs its exact profile",
                 run_poiseuille_smagorinsky});
  out.push_back({"shear_wave_decay", "Newtonian shear-wave decay: measured viscosity within 1%", run_shear_wave});
  out.push_back({"mass_conservation", "closed box with force and epsilon fields: mass to round-off", run_mass});
  out.push_back({"t_junction_split", "T-junction outflow split 50/50 within 0.5% and mass balance", run_t_split});
}

}  // namespace proppant::app
