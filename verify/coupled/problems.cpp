// Verification problems of the coupling (coupling/exchange, docs/verification_coupled.md),
// registered for `proppant verify`:
//   settling_sphere   one sphere in a quiescent periodic box, Newtonian and power-law fluid,
//                     against the terminal velocity of the drag law it uses, at the fluid
//                     fraction and viscosity the coupling hands the law; by dx/d and kernel width;
//   packed_bed_ergun  flow through a frozen bed (alpha_s = 0.4) driven by an imposed pressure
//                     gradient: superficial velocity against Ergun's equation;
//   exchange_conservation  momentum given to the fluid against what the particles received,
//                     measured from the LBM populations, and deposited volume;
//   drag_relinearization  error of re-linearizing the drag once per LBM step against every DEM
//                     step (sphere settling from rest, Re ~ 40).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <string>

#include "verify/coupled/common.hpp"
#include "verify/coupled/problems.hpp"
#include "verify/report.hpp"
#include "coupling/drag/drag_laws.hpp"
#include "coupling/exchange/coupler.hpp"
#include "coupling/units.hpp"
#include "dem/system.hpp"
#include "lbm/solver.hpp"

namespace proppant::app {

namespace {

using coupling::exchange::CouplerConfig;
using coupling::exchange::CouplingMode;
using coupling::exchange::DragReaction;
using coupling::exchange::ExchangeScheme;
using coupling::exchange::exchange_scheme_name;
using coupling::exchange::FluidParticleCoupler;
namespace drag = coupling::drag;
using namespace coupled_problems;

struct SettleResult {
  double v = 0, v_law = 0, eps = 1, mu = 0, re = 0, h_cells = 0;
  int steps = 0;
  bool steady = false;
};

// One sphere of diameter d settling in a periodic box (the mean reaction removed: the box has
// no bottom). dx = ratio * d; the LBM step is chosen so that the law's terminal velocity
// (estimated at eps = 1 and the Newtonian or mean viscosity) is 0.03 in lattice units.
SettleResult settle(const drag::DragLawInfo& law, const FluidChoice& fl, double d, double ratio,
                    double kernel_width, bool quick, coupling::exchange::SelfVelocity correction, ExchangeScheme scheme) {
  const double dx = ratio * d;
  const double mu_est = fl.power_law ? 0.01 : fl.mu;
  const double v_est = law_terminal_velocity(law.fn, d, 1.0, mu_est);
  double dt = 0.03 * dx / v_est;
  // Keep tau - 1/2 of the estimate viscosity within [0.02, 0.5] (TRT's accurate range here).
  const double nu_lat = Units(dx, dt, kRhoF).dynamic_viscosity_to_lattice(mu_est);
  if (nu_lat < 0.02 / 3) dt *= (0.02 / 3) / nu_lat;
  if (nu_lat > 0.5 / 3) dt *= (0.5 / 3) / nu_lat;
  // Power law: the quiescent far field sits at the upper clamp; keep its tau at most 2.
  if (fl.power_law) dt = std::min(dt, 0.5 * dx * dx * kRhoF / fl.mu_max);
  const double h_cells = coupling::exchange::half_width_cells(d, dx, kernel_width, 1.0);
  const int n = std::max(quick ? 16 : 24, static_cast<int>(std::ceil(6 * h_cells)) + 4);
  auto b = make_box(n, dx, dt, fl, 4, {0, 0, -kG});
  const double c = 0.5 * n * dx;
  b.dem->add_particle({c, c, c}, {0, 0, 0}, d / 2);
  CouplerConfig cc;
  cc.drag = law.fn;
  cc.kernel_width = kernel_width;
  cc.scheme = scheme;
  cc.remove_mean_reaction = true;
  cc.self_velocity = correction;
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  SettleResult r;
  r.h_cells = h_cells;
  const int max_steps = quick ? 3000 : 8000;
  double prev = 0;
  for (int s = 1; s <= max_steps; ++s) {
    cp.step();
    r.steps = s;
    if (s % 200 == 0) {
      const double v = -b.dem->particles().vel[0].z;
      if (!std::isfinite(v)) break;
      if (std::abs(v - prev) < 2e-5 * std::abs(v)) {
        r.steady = true;
        break;
      }
      prev = v;
    }
  }
  const auto& pf = cp.particle_fluid()[0];
  r.v = -b.dem->particles().vel[0].z;
  r.eps = pf.eps;
  r.mu = pf.mu;
  r.v_law = law_terminal_velocity(law.fn, d, pf.eps, pf.mu);
  r.re = pf.eps * kRhoF * r.v_law * d / pf.mu;
  return r;
}

std::vector<VerifyRecord> settling_sphere(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  const char* P = "settling_sphere";
  using coupling::exchange::SelfVelocity;
  struct Case { const char* fluid; FluidChoice fl; double ratio, kw; SelfVelocity sv; ExchangeScheme scheme = ExchangeScheme::Pair; };
  constexpr auto kNone = SelfVelocity::None, kLattice = SelfVelocity::LatticeResponse;
  constexpr auto kSep = ExchangeScheme::Separable;
  FluidChoice viscous;  viscous.mu = 0.1;
  FluidChoice water_ish; water_ish.mu = 0.01;
  FluidChoice faster;   faster.mu = 0.005;
  FluidChoice thesis;   thesis.power_law = true;
  std::vector<Case> cases;
  if (o.quick) {
    cases = {{"mu=0.01", water_ish, 1.5, 3.0, kLattice, kSep}};
  } else {
    // The lattice-response correction (docs/coupling.md 5.6) on every setting with the default
    // scheme, at three Reynolds numbers; the base setting also without it, with the pair scheme, and with the Gaussian
    // Stokes correction (docs/verification_coupled.md has the uncorrected table of both schemes).
    cases.push_back({"mu=0.1", viscous, 1.5, 3.0, kLattice, kSep});
    cases.push_back({"mu=0.01", water_ish, 1.5, 3.0, kLattice, kSep});
    cases.push_back({"mu=0.005", faster, 1.5, 3.0, kLattice, kSep});
    cases.push_back({"mu=0.01", water_ish, 1.5, 3.0, kLattice, ExchangeScheme::Pair});
    for (double kw : {1.5, 6.0}) cases.push_back({"mu=0.01", water_ish, 1.5, kw, kLattice, kSep});
    cases.push_back({"power_law", thesis, 1.5, 3.0, kLattice, kSep});
    for (double ratio : {4.0, 0.7}) cases.push_back({"mu=0.01", water_ish, ratio, 3.0, kLattice, kSep});
    cases.push_back({"mu=0.01", water_ish, 1.5, 3.0, kNone, kSep});
    cases.push_back({"mu=0.01", water_ish, 1.5, 3.0, SelfVelocity::StokesGaussian, ExchangeScheme::Pair});
  }
  const auto& law = *drag::find_drag_law("gidaspow");
  for (const auto& cs : cases) {
    SettleResult r;
    const double wall = time_call([&] { r = settle(law, cs.fl, 0.65e-3, cs.ratio, cs.kw, o.quick, cs.sv, cs.scheme); });
    const std::string set = std::string(exchange_scheme_name(cs.scheme)) + " " + cs.fluid + " d=0.65mm" + format_value(" dx/d=%.2g", cs.ratio) +
                            format_value(" kernel=%.2gd", cs.kw) + format_value(" (h=%.2g cells)", r.h_cells) +
                            format_value(" Re=%.3g", r.re) + (cs.sv == SelfVelocity::StokesGaussian ? " self_velocity=stokes_gaussian" : cs.sv == SelfVelocity::LatticeResponse ? " self_velocity=lattice_response" : "") +
                            (r.steady ? "" : " NOT STEADY");
    out.push_back(rec(P, set, "rel_err_v_terminal", std::abs(r.v / r.v_law - 1), 0.02, wall));
    out.push_back(info(P, set, "v_over_v_law-1", r.v / r.v_law - 1));
    out.push_back(info(P, set, "eps_at_particle", r.eps));
    if (cs.fl.power_law) out.push_back(info(P, set, "mu_at_particle_Pa_s", r.mu));
    // Long problem: each setting as it finishes, so an interrupted run still tells.
    std::fprintf(stderr, "  %s: %s: v/v_law - 1 = %.4g (%d steps, %.1f s)\n", P, set.c_str(), r.v / r.v_law - 1,
                 r.steps, wall);
  }
  return out;
}

// Frozen bed: one fixed sphere per cell centre, dx = d (pi / (6 alpha))^(1/3), so alpha_s is
// exactly uniform (the bell's weights at unit spacing sum to a constant). Driven by an imposed
// pressure gradient G; Ergun: G = 150 alpha^2 mu U / (eps^3 d^2) + 1.75 alpha rho U^2 / (eps^3 d).
struct BedResult { double U = 0, U_ergun = 0, re = 0; int steps = 0; bool steady = false; };

BedResult packed_bed(double alpha, double mu, double U_target, bool quick, double jitter, ExchangeScheme scheme,
                     double stiffness, DragReaction reaction) {
  const double d = 0.65e-3, eps = 1 - alpha;
  const double dx = d * std::cbrt(std::numbers::pi / (6 * alpha));
  const double A = 150 * alpha * alpha * mu / (eps * eps * eps * d * d);
  const double B = 1.75 * alpha * kRhoF / (eps * eps * eps * d);
  const double G = A * U_target + B * U_target * U_target;
  // The step from the bed's drag stiffness S = beta dt / (eps rho_f), beta = eps^2 G / U: the
  // explicit reaction needs S < 2 (docs/coupling.md 5.4), the implicit one any S.
  const double beta = eps * eps * G / U_target;
  const double dt = stiffness * eps * kRhoF / beta;
  FluidChoice fl;
  fl.mu = mu;
  const int n = quick ? 6 : 8;
  auto b = make_box(n, dx, dt, fl, 1, {0, 0, 0});
  // jitter > 0: each grain displaced uniformly within +-jitter cells per axis (a non-uniform
  // fraction; Ergun is then taken at the mean fraction).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> J(-jitter, jitter);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        b.dem->add_particle({(i + 0.5 + J(rng)) * dx, (j + 0.5 + J(rng)) * dx, (k + 0.5 + J(rng)) * dx}, {0, 0, 0},
                            d / 2, 0, true);
  CouplerConfig cc;
  cc.drag = &drag::gidaspow;
  cc.kernel_width = 3;
  cc.scheme = scheme;
  cc.reaction = reaction;
  cc.imposed_pressure_gradient = {-G, 0, 0};
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  BedResult r;
  r.U_ergun = U_target;
  double prev = 0;
  for (int s = 1; s <= 20000; ++s) {
    cp.step();
    r.steps = s;
    if (s % 50 == 0) {
      double U = 0;
      for (std::size_t c = 0; c < b.fluid->num_fluid_cells(); ++c) U += b.fluid->cell_state(c).u[0];
      U = b.units.velocity_to_si(U / b.fluid->num_fluid_cells());
      r.U = U;
      if (!std::isfinite(U)) break;
      if (std::abs(U - prev) < 1e-7 * std::abs(U)) {
        r.steady = true;
        break;
      }
      prev = U;
    }
  }
  r.re = kRhoF * r.U * d / mu;
  return r;
}

std::vector<VerifyRecord> packed_bed_ergun(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  // S: the bed's drag stiffness beta dt / (eps rho_f); the explicit reaction at S = 0.3, the
  // implicit one at 0.3 and at 30 (where the explicit one diverges).
  struct Case {
    double alpha, mu, U, jitter;
    ExchangeScheme scheme = ExchangeScheme::Pair;
    double S = 0.3;
    DragReaction reaction = DragReaction::Implicit;
  };
  constexpr auto kSep = ExchangeScheme::Separable;
  constexpr auto kExp = DragReaction::Explicit;
  const std::vector<Case> cases =
      o.quick ? std::vector<Case>{{0.4, 0.1, 1e-3, 0}, {0.4, 0.1, 1e-3, 0.3}, {0.4, 0.1, 1e-3, 0.3, kSep},
                                  {0.4, 0.1, 1e-3, 0.3, kSep, 0.3, kExp}, {0.4, 0.1, 1e-3, 0.3, kSep, 30}}
              : std::vector<Case>{{0.4, 0.1, 1e-3, 0},          {0.4, 0.001, 0.05, 0},          {0.5, 0.01, 0.01, 0},
                                  {0.3, 0.01, 0.01, 0},         {0.4, 0.1, 1e-3, 0.3},          {0.4, 0.001, 0.05, 0.3},
                                  {0.4, 0.1, 1e-3, 0, kSep},    {0.4, 0.001, 0.05, 0, kSep},    {0.5, 0.01, 0.01, 0, kSep},
                                  {0.3, 0.01, 0.01, 0, kSep},   {0.4, 0.1, 1e-3, 0.3, kSep},    {0.4, 0.001, 0.05, 0.3, kSep},
                                  {0.4, 0.1, 1e-3, 0.3, kSep, 0.3, kExp}, {0.4, 0.001, 0.05, 0.3, kSep, 0.3, kExp},
                                  {0.4, 0.1, 1e-3, 0.3, kSep, 30}, {0.4, 0.1, 1e-3, 0.3, kSep, 300},
                                  {0.5, 0.01, 0.01, 0, kSep, 30}};
  for (const auto& cs : cases) {
    BedResult r;
    const double wall = time_call([&] { r = packed_bed(cs.alpha, cs.mu, cs.U, o.quick, cs.jitter, cs.scheme, cs.S, cs.reaction); });
    const std::string set = std::string(exchange_scheme_name(cs.scheme)) + " " + format_value("alpha_s=%.2g", cs.alpha) + format_value(" mu=%.3g", cs.mu) + format_value(" Re_s=%.3g", r.re) +
                            format_value(" jitter=%.2g cells", cs.jitter) + " gidaspow" + format_value(" S=%.3g ", cs.S) +
                            (cs.reaction == kExp ? "explicit" : "implicit") + (r.steady ? "" : " NOT STEADY");
    out.push_back(rec("packed_bed_ergun", set, "rel_err_superficial_velocity", std::abs(r.U / r.U_ergun - 1), 0.05, wall));
  }
  return out;
}

std::vector<VerifyRecord> exchange_conservation(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  for (const auto& reaction : coupling::exchange::drag_reactions())
  for (const auto& scheme : coupling::exchange::exchange_schemes()) {
  FluidChoice fl;
  fl.mu = 0.01;
  const double dx = 1e-3, dt = (0.3 / 3) * dx * dx / (fl.mu / kRhoF);
  // No gravity: in a periodic box the weight would accelerate the whole suspension.
  auto b = make_box(10, dx, dt, fl, 8, {0, 0, 0});
  // 64 grains on a 2.5 mm lattice, every fourth 2 mm (larger than a cell), jittered within
  // their sites without touching, random velocities.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(-0.2e-3, 0.2e-3), uv(-0.005, 0.005);
  int count = 0;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 4; ++i, ++count) {
        const double d = count % 4 == 0 ? 2e-3 : 0.65e-3;
        b.dem->add_particle({(i + 0.5) * 2.5e-3 + ux(rng), (j + 0.5) * 2.5e-3 + ux(rng), (k + 0.5) * 2.5e-3 + ux(rng)},
                            {uv(rng), uv(rng), uv(rng)}, d / 2);
      }
  CouplerConfig cc;
  cc.drag = &drag::gidaspow_blend;
  cc.scheme = scheme.scheme;
  cc.reaction = reaction.scheme;
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  const auto momentum = [&] {
    std::array<double, 3> j{0, 0, 0};
    for (std::size_t c = 0; c < b.fluid->num_fluid_cells(); ++c) {
      const auto s = b.fluid->cell_state(c);
      for (int a = 0; a < 3; ++a) j[a] += s.rho * s.u[a] - 0.5 * b.fluid->force(a)[c];
    }
    return j;
  };
  double worst = 0, worst_vol = 0;
  std::array<double, 3> owed{0, 0, 0};  // implicit reaction: the remainder the fluid gets next step
  const int steps = o.quick ? 10 : 50;
  const double mass0 = b.fluid->total_mass();
  const double wall = time_call([&] {
    for (int s = 0; s < steps; ++s) {
      const auto j0 = momentum();
      cp.step();
      const auto j1 = momentum();
      const auto& ex = cp.last_exchange();
      double mag = 0, err = 0;
      for (int a = 0; a < 3; ++a) {
        const double fluid_si = b.units.force_to_si(j1[a] - j0[a]) * b.units.dt();
        mag = std::max(mag, std::abs(ex.to_particles[a]));
        err = std::max(err, std::abs(fluid_si + ex.to_particles[a] + ex.owed_to_fluid[a] - owed[a]));
        owed[a] = ex.owed_to_fluid[a];
      }
      worst = std::max(worst, err / mag);
      worst_vol = std::max(worst_vol, std::abs(ex.volume_deposited / ex.volume_particles - 1));
    }
  });
  const std::string set = std::string(scheme.name) + ", " + std::string(reaction.name) + " reaction: 64 grains (0.65 and 2 mm) on 1 mm cells, periodic, two-way, " +
                          std::to_string(steps) + " steps";
  // The fluid's momentum is summed over 1000 cells; its round-off (~1e-16 of the sum of
  // |rho u|) sets the floor of the measured imbalance.
  out.push_back(rec("exchange_conservation", set, "max_rel_momentum_imbalance", worst, 1e-10, wall));
  out.push_back(rec("exchange_conservation", set, "max_rel_volume_error", worst_vol, 1e-12, 0));
  // The box is closed (periodic): the fluid's mass stays what it was while the grains move and
  // the fluid fraction changes under it.
  out.push_back(rec("exchange_conservation", set, "rel_fluid_mass_change", std::abs(b.fluid->total_mass() / mass0 - 1),
                    1e-12, 0));
  }
  return out;
}

// Sphere settling from rest in water-like fluid (one-way, the fluid at rest: only the drag's
// time integration differs). Reference: re-linearized every DEM step with 8x finer DEM steps.
std::vector<VerifyRecord> drag_relinearization_case(const VerifyOptions& o, double d, double mu, double u_lat) {
  std::vector<VerifyRecord> out;
  FluidChoice fl;
  fl.mu = mu;
  const double dx = 1e-3;
  const double v_t = law_terminal_velocity(&drag::gidaspow, d, 1.0, fl.mu);
  const double dt = u_lat * dx / v_t;
  const double tau_p = kRhoS * d * d / (18 * fl.mu);
  const int lbm_steps = static_cast<int>(std::ceil(5 * tau_p / dt));
  const auto history = [&](int substeps, int every) {
    auto b = make_box(8, dx, dt, fl, substeps, {0, 0, -kG});
    b.dem->add_particle({4e-3, 4e-3, 4e-3}, {0, 0, 0}, d / 2);
    CouplerConfig cc;
    cc.drag = &drag::gidaspow;
    cc.mode = CouplingMode::OneWay;
    cc.relinearize_every = every;
    FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
    std::vector<double> v;
    for (int s = 0; s < lbm_steps; ++s) {
      cp.step();
      v.push_back(-b.dem->particles().vel[0].z);
    }
    return v;
  };
  const int N = o.quick ? 10 : 20;
  std::vector<double> ref, once, each;
  const double wall = time_call([&] {
    ref = history(8 * N, 1);
    once = history(N, 0);
    each = history(N, 1);
  });
  double e_once = 0, e_each = 0;
  for (std::size_t s = 0; s < ref.size(); ++s) {
    e_once = std::max(e_once, std::abs(once[s] - ref[s]) / v_t);
    e_each = std::max(e_each, std::abs(each[s] - ref[s]) / v_t);
  }
  const double re = kRhoF * v_t * d / fl.mu;
  const std::string set = format_value("d=%.2gmm", d * 1e3) + format_value(" Re_t=%.3g", re) + format_value(" tau_p/dt_LBM=%.3g", tau_p / dt) +
                          " N=" + std::to_string(N);
  out.push_back(rec("drag_relinearization", set + " once per LBM step", "max_err_over_v_t", e_once, 0.02, wall));
  out.push_back(rec("drag_relinearization", set + " every DEM step", "max_err_over_v_t", e_each, 0.02, 0));
  // At the end (5 tau_p) both have nearly reached the same terminal velocity.
  out.push_back(rec("drag_relinearization", set + " once per LBM step", "rel_err_at_5tau_p",
                    std::abs(once.back() / ref.back() - 1), 1e-4, 0));
  return out;
}

// 0.65 mm sand in 2 mPa s fluid at lattice speed 0.03 (tau_p ~ 80 LBM steps), and 0.3 mm sand
// in water at the lattice-speed cap 0.1 (tau_p ~ 4 LBM steps), where the slip changes most
// within one LBM step.
std::vector<VerifyRecord> drag_relinearization(const VerifyOptions& o) {
  auto out = drag_relinearization_case(o, 0.65e-3, 0.002, 0.03);
  if (!o.quick) {
    auto more = drag_relinearization_case(o, 0.3e-3, 0.001, 0.1);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

}  // namespace

void add_coupled_verify_problems(std::vector<VerifyProblem>& out) {
  out.push_back({"settling_sphere",
                 "coupled: one sphere in quiescent fluid (Newtonian, power law) vs its drag law's terminal velocity, by dx/d and kernel width",
                 settling_sphere});
  out.push_back({"packed_bed_ergun", "coupled: flow through a frozen bed vs Ergun's pressure drop (5 %)", packed_bed_ergun});
  out.push_back({"exchange_conservation", "coupled: fluid momentum gain = -particle momentum gain, deposited volume",
                 exchange_conservation});
  out.push_back({"hindered_settling",
                 "coupled: periodic suspension, alpha_s 0.05-0.3, settling velocity vs the drag law's own and Richardson-Zaki",
                 coupled_problems::hindered_settling});
  out.push_back({"fluidization",
                 "coupled: bed on a wall with upward flow: pressure drop vs Ergun below u_mf, vs the buoyant weight above",
                 coupled_problems::fluidization});
  out.push_back({"drag_relinearization", "coupled: drag re-linearized once per LBM step vs every DEM step (settling from rest)",
                 drag_relinearization});
}

}  // namespace proppant::app
