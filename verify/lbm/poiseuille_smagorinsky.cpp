#include "verify/lbm/common.hpp"

#include <cmath>

#include "verify/lbm/slot_flow.hpp"

namespace proppant::app::lbm_problems {

namespace {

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

}  // namespace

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
    const std::string base = std::string(cs.name) + " " + op_name(cs.c) + format_value(" C=%.2g", C);
    for (int N : Ns) {
      ClosureResult r;
      const double wall = time_call([&] { r = poiseuille_smagorinsky(N, cs.n, C, cs.c); });
      errs.push_back(r.err);
      // Bound: 15 % at N = 4 falling as 1/N^2, as the plain power-law Poiseuille's (measured:
      // 1.7 % (n = 1) and 1.9 % (n = 0.727) at N = 8, 2.4x the closure-free n = 1 error).
      const double tol = 0.15 * 16.0 / (N * N);
      out.push_back(rec("poiseuille_smagorinsky",
                        base + " N=" + std::to_string(N) + format_value(" (closure lowers u_max by %.2g%%)", -100 * r.peak_shift),
                        "rel_L2_error_u", r.err, tol, wall, r.err <= tol));
    }
    if (Ns.size() < 3) continue;
    const double p = fit_order(Ns, errs);
    out.push_back(rec("poiseuille_smagorinsky", base + " N=8..32 (pass: order >= tol)", "observed_order", p, 1.8, 0, p >= 1.8));
  }
  return out;
}

}  // namespace proppant::app::lbm_problems
