#include "verify/lbm/common.hpp"

#include <cmath>

#include "coupling/geometry.hpp"

namespace proppant::app::lbm_problems {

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

}  // namespace proppant::app::lbm_problems
