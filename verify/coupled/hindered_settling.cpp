// hindered_settling: a periodic suspension of equal grains settling two-way at solid fractions
// alpha_s = 0.05 ... 0.3 (docs/verification_coupled.md, "hindered_settling").
//
// Box balance (the box has no bottom): the suspension's weight is carried by a mean pressure
// gradient in excess of the fluid's hydrostatic one, dp/dz = -alpha_s (rho_s - rho_f) g, imposed
// through CouplerConfig::imposed_pressure_gradient (the fluid gets the body force -dp/dz, each
// grain -V dp/dz, docs/coupling.md 5.2). With alpha_s = N V / V_box exactly, the external forces
// on the box (weight, buoyancy and the mean gradient on grains and fluid) sum to zero, so the
// total momentum of fluid and grains stays zero and no mean reaction is removed. At steady state
// each grain's drag then carries eps (rho_s - rho_f) V g (model A, docs/coupling.md 1).
//
// Measured: the settling velocity of the suspension in the frame of zero volume flux,
//   u_s = eps (<u_f> - <v>) . e_z(-1),  <v> the mean grain velocity, <u_f> = sum_c U_c / sum_c eps_c
// the volume-averaged interstitial fluid velocity (U the superficial velocity of the cells),
// eps = 1 - alpha_s; time-averaged over the second half of the run.
// References: (a) the drag law's own prediction, u_s = eps w with c(w, eps) w = eps (rho_s -
// rho_f) V g at the box's eps; (b) Richardson-Zaki, u_s = u_t eps^n with u_t the law's terminal
// velocity of a single grain (eps = 1) and n from Garside & Al-Dibouni (1977) at Re_t.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "coupling/exchange/coupler.hpp"
#include "coupling/units.hpp"
#include "dem/timestep.hpp"
#include "verify/coupled/common.hpp"
#include "verify/coupled/problems.hpp"

namespace proppant::app::coupled_problems {

namespace {

using coupling::exchange::CouplerConfig;
using coupling::exchange::ExchangeScheme;
using coupling::exchange::FluidParticleCoupler;
namespace drag = coupling::drag;
constexpr const char* kHinderedSettling = "hindered_settling";

// Grains of sand density with a soft Young's modulus: in a suspension the contacts are rare
// and brief, and the thesis sand's (2.5e7 Pa) would need ~100 DEM steps per LBM step here; the
// drag, which this problem verifies, does not depend on it.
dem::Material suspension_grain() {
  dem::Material m = dem::thesis_sand();
  m.name = "soft sand";
  m.youngs = 2.5e4;
  m.rolling_friction = 0;
  return m;
}

struct Positions {
  std::vector<dem::Vec3> x;
};

// Random sequential placement of n grains of diameter d in a periodic cube of side L, centres at
// least `gap` d apart (minimum image), with a bin grid for the overlap test.
std::vector<dem::Vec3> place_random(std::size_t n, double d, double L, double gap, unsigned seed) {
  const double s = gap * d;
  const int nb = std::max(1, static_cast<int>(std::floor(L / s)));
  const double bs = L / nb;
  std::vector<std::vector<std::size_t>> bins(static_cast<std::size_t>(nb) * nb * nb);
  std::vector<dem::Vec3> x;
  x.reserve(n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(0, L);
  const auto bin = [&](double v) { return std::min(nb - 1, static_cast<int>(v / bs)); };
  std::size_t attempts = 0;
  while (x.size() < n) {
    if (++attempts > 200 * n + 100000) throw std::runtime_error("hindered_settling: random placement did not fit the grains");
    const dem::Vec3 p{U(rng), U(rng), U(rng)};
    const int bi = bin(p.x), bj = bin(p.y), bk = bin(p.z);
    bool ok = true;
    for (int dk = -1; dk <= 1 && ok; ++dk)
      for (int dj = -1; dj <= 1 && ok; ++dj)
        for (int di = -1; di <= 1 && ok; ++di) {
          const int i = (bi + di + nb) % nb, j = (bj + dj + nb) % nb, k = (bk + dk + nb) % nb;
          for (auto q : bins[(static_cast<std::size_t>(k) * nb + j) * nb + i]) {
            double r2 = 0;
            for (int a = 0; a < 3; ++a) {
              double dd = (a == 0 ? p.x - x[q].x : a == 1 ? p.y - x[q].y : p.z - x[q].z);
              dd -= L * std::round(dd / L);
              r2 += dd * dd;
            }
            if (r2 < s * s) { ok = false; break; }
          }
        }
    if (!ok) continue;
    bins[(static_cast<std::size_t>(bk) * nb + bj) * nb + bi].push_back(x.size());
    x.push_back(p);
  }
  return x;
}

}  // namespace

// Garside & Al-Dibouni (1977): (5.1 - n) / (n - 2.7) = 0.1 Re_t^0.9.
double richardson_zaki_exponent(double re_t) {
  const double a = 0.1 * std::pow(re_t, 0.9);
  return (5.1 + 2.7 * a) / (1 + a);
}

struct HinderedResult {
  double alpha = 0, u_s = 0, u_s_law = 0, u_t = 0, re_t = 0, n_rz = 0, n_law = 0, u_s_rz = 0;
  double fluct = 0;  // standard deviation of the sampled u_s over its mean
  std::size_t grains = 0;
  int steps = 0, substeps = 0;
};

HinderedResult hindered_run(const drag::DragLawInfo& law, double mu, double alpha_target, int n_cells, int steps,
                            ExchangeScheme scheme, coupling::exchange::SelfVelocity sv) {
  const double d = 0.65e-3, ratio = 1.5, dx = ratio * d, L = n_cells * dx;
  const double V = std::numbers::pi * d * d * d / 6, drho = kRhoS - kRhoF;
  HinderedResult r;
  r.u_t = law_terminal_velocity(law.fn, d, 1.0, mu);
  r.re_t = kRhoF * r.u_t * d / mu;
  r.n_rz = richardson_zaki_exponent(r.re_t);
  // The LBM step: the single grain's terminal velocity 0.03 in lattice units, tau - 1/2 kept in
  // [0.02, 0.5] as in settling_sphere.
  double dt = 0.03 * dx / r.u_t;
  const double nu_lat = Units(dx, dt, kRhoF).dynamic_viscosity_to_lattice(mu);
  if (nu_lat < 0.02 / 3) dt *= (0.02 / 3) / nu_lat;
  if (nu_lat > 0.5 / 3) dt *= (0.5 / 3) / nu_lat;
  const dem::Material grain = suspension_grain();
  const dem::MaterialTable table({grain}, dem::thesis_wall());
  const double dt_dem = dem::auto_timestep(table, d / 2, 0.1).dt;
  r.substeps = std::max(1, static_cast<int>(std::ceil(dt / dt_dem)));
  FluidChoice fl;
  fl.mu = mu;
  auto b = make_box({n_cells, n_cells, n_cells}, dx, dt, fl, r.substeps, {0, 0, -kG}, grain, dem::WallSet{});
  const auto n = static_cast<std::size_t>(std::lround(alpha_target * L * L * L / V));
  for (const auto& p : place_random(n, d, L, 1.02, 17)) b.dem->add_particle(p, {0, 0, 0}, d / 2);
  r.grains = n;
  r.alpha = n * V / (L * L * L);
  const double eps = 1 - r.alpha;
  CouplerConfig cc;
  cc.drag = law.fn;
  cc.scheme = scheme;
  cc.self_velocity = sv;
  cc.imposed_pressure_gradient = {0, 0, -r.alpha * drho * kG};
  FluidParticleCoupler<double> cp(*b.fluid, *b.dem, b.units, cc);
  // The law's own prediction: slip w with c(w, eps) w = eps (rho_s - rho_f) V g.
  const double w_law = law_terminal_velocity(law.fn, d, eps, mu, eps * drho * V * kG);
  r.u_s_law = eps * w_law;
  r.u_s_rz = r.u_t * std::pow(eps, r.n_rz);
  r.n_law = std::log(r.u_s_law / r.u_t) / std::log(eps);
  const auto fluid_eps = b.fluid->epsilon();
  double sum = 0, sum2 = 0;
  int samples = 0;
  for (int s = 1; s <= steps; ++s) {
    cp.step();
    r.steps = s;
    if (s > steps / 2 && s % 10 == 0) {
      double U = 0, E = 0;
      for (std::size_t c = 0; c < b.fluid->num_fluid_cells(); ++c) {
        U += b.fluid->cell_state(c).u[2];
        E += fluid_eps[c];
      }
      const double uf = b.units.velocity_to_si(U / E);
      double v = 0;
      const auto& pd = b.dem->particles();
      for (std::size_t i = 0; i < pd.size(); ++i) v += pd.vel[i].z;
      v /= static_cast<double>(pd.size());
      const double us = eps * (uf - v);
      if (!std::isfinite(us)) { sum = NAN; break; }
      sum += us;
      sum2 += us * us;
      ++samples;
    }
  }
  r.u_s = samples ? sum / samples : NAN;
  r.fluct = samples ? std::sqrt(std::max(0.0, sum2 / samples - r.u_s * r.u_s)) / std::abs(r.u_s) : NAN;
  return r;
}

std::vector<VerifyRecord> hindered_settling(const VerifyOptions& o) {
  std::vector<VerifyRecord> out;
  using coupling::exchange::SelfVelocity;
  struct Case { const char* law; double mu, alpha; SelfVelocity sv = SelfVelocity::None; };
  std::vector<Case> cases;
  if (o.quick) {
    cases = {{"di_felice", 0.01, 0.1}};
  } else {
    for (const char* l : {"di_felice", "gidaspow"})
      for (double a : {0.05, 0.1, 0.2, 0.3}) cases.push_back({l, 0.01, a});
    // With the lattice-response self-velocity correction (docs/coupling.md 5.6).
    for (double a : {0.1, 0.3}) cases.push_back({"di_felice", 0.01, a, SelfVelocity::LatticeResponse});
  }
  const int n_cells = 12;
  const int steps = o.quick ? 1200 : 2000;
  for (const auto& cs : cases) {
    const auto& law = *drag::find_drag_law(cs.law);
    HinderedResult r;
    const double wall = time_call([&] { r = hindered_run(law, cs.mu, cs.alpha, n_cells, steps, ExchangeScheme::Separable, cs.sv); });
    const std::string set = std::string(cs.law) + format_value(" mu=%.3g", cs.mu) + format_value(" alpha_s=%.3g", r.alpha) +
                            " grains=" + std::to_string(r.grains) + format_value(" Re_t=%.3g", r.re_t) +
                            " box=" + std::to_string(n_cells) + "^3 cells dx/d=1.5 kernel=3d" +
                            (cs.sv == SelfVelocity::LatticeResponse ? " self_velocity=lattice_response" : "");
    out.push_back(rec(kHinderedSettling, set, "rel_err_vs_law", std::abs(r.u_s / r.u_s_law - 1), 0.05, wall));
    out.push_back(rec(kHinderedSettling, set, "rel_err_vs_richardson_zaki", std::abs(r.u_s / r.u_s_rz - 1), 0.10, 0));
    out.push_back(info(kHinderedSettling, set, "u_s_over_u_t", r.u_s / r.u_t));
    out.push_back(info(kHinderedSettling, set, "law_u_s_over_u_t", r.u_s_law / r.u_t));
    out.push_back(info(kHinderedSettling, set, "rz_u_s_over_u_t", r.u_s_rz / r.u_t));
    out.push_back(info(kHinderedSettling, set, "n_garside_al_dibouni", r.n_rz));
    out.push_back(info(kHinderedSettling, set, "n_of_law", r.n_law));
    out.push_back(info(kHinderedSettling, set, "sample_std_over_mean", r.fluct));
    std::fprintf(stderr, "  %s: %s: u_s/u_t = %.4f, law %.4f, RZ %.4f (n=%.3f, law n=%.3f), %d substeps, %.1f s\n",
                 kHinderedSettling, set.c_str(), r.u_s / r.u_t, r.u_s_law / r.u_t, r.u_s_rz / r.u_t, r.n_rz, r.n_law,
                 r.substeps, wall);
  }
  return out;
}

}  // namespace proppant::app::coupled_problems
