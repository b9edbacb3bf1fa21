#include "verify/lbm/common.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace proppant::app::lbm_problems {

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

}  // namespace proppant::app::lbm_problems
